#include "core/simulation.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/initial_state.h"
#include "core/serialize.h"

namespace core {

namespace {

constexpr std::uint64_t kCheckpointMagic = 0x32304B43504C4752ULL;  // "RGLPCK02"

// n such that x = n * unit within 1e-9 relative; throws otherwise.
long ticks_in(double x, double unit, const char* what) {
  const double n = x / unit;
  const long k = std::lround(n);
  if (std::abs(n - static_cast<double>(k)) > 1e-9 * std::max(1.0, n))
    throw std::invalid_argument(std::string(what) + " must be a multiple of run.dt_tick");
  return k;
}

EngineConfig engine_config(const RunParams& p) {
  const auto& s = p.system;
  EngineConfig c;
  c.d = s.d;
  c.mass = s.d * s.d * s.d;
  c.r = s.r;
  c.r_wall = s.r_wall;
  c.t_c = s.t_c;
  c.g = s.g;
  switch (p.scene) {
    case Scene::box:
      c.box = {s.L, s.L, s.L};
      c.periodic_z = true;
      c.g = 0;
      break;
    case Scene::leidenfrost:
    case Scene::ball:
      c.box = {s.l, s.l, 0};
      c.has_floor = true;
      c.floor_A = s.floor.A;
      c.floor_omega = s.floor.omega;
      c.floor_phase = s.floor.phase;
      c.flat_floor = s.floor.flat;
      c.pairs = p.scene == Scene::leidenfrost;
      c.z_top = p.run.z_top;
      break;
  }
  return c;
}

double wrap(double x, double L) {
  if (L <= 0) return x;
  x = std::fmod(x, L);
  return x < 0 ? x + L : x;
}

}  // namespace

Simulation::Simulation(const RunParams& params, std::string run_json, bool validate,
                       const StartProfile* start)
    : prm_(params), validate_(validate) {
  const auto& r = prm_.run;
  dt_tick_ = r.dt_tick;
  eq_ticks_ = ticks_in(r.t_eq, dt_tick_, "run.t_eq");
  end_ticks_ = eq_ticks_ + ticks_in(r.t_meas, dt_tick_, "run.t_meas");
  block_ticks_ = std::max(1L, ticks_in(r.dt_block, dt_tick_, "run.dt_block"));
  n_ts_ = static_cast<long>(std::floor((r.t_eq + r.t_meas) / r.dt_ts + 1e-9)) + 1;
  n_prof_ = prm_.scene == Scene::leidenfrost ? std::lround(r.t_meas / r.dt_prof) : 0;

  engine_ = std::make_unique<Engine>(engine_config(prm_), initial_state(prm_, start));
  engine_->set_validation(validate_);
  if (prm_.scene == Scene::leidenfrost)
    sampler_ = std::make_unique<ProfileSampler>(prm_.system.d, engine_->config().mass, r.dz,
                                                ProfileSampler::z_lo_for(prm_.system.floor.A, r.dz),
                                                r.z_top);

  record_.run_json = std::move(run_json);
  record_.seed = r.seed;
  record_.scene = scene_name(prm_.scene);
  record_.d = prm_.system.d;
  record_.l = prm_.system.l;
  record_.L = prm_.system.L;
  record_.z_top = r.z_top;
  record_.mass = engine_->config().mass;
  record_.g = engine_->config().g;
  record_.N = prm_.system.N;
  record_.t_eq = r.t_eq;
  record_.t_meas = r.t_meas;
  pos_.resize(3 * static_cast<std::size_t>(prm_.system.N));
  vel_.resize(pos_.size());

  e0_ = kinetic(0) + potential(0);
  engine_->predict_all(dt_tick_);
  if (eq_ticks_ == 0) attach_measurement();
}

void Simulation::attach_measurement() {
  if (sampler_) engine_->set_sampler(sampler_.get());
  block_start_tick_ = tick_;
  box_virial0_ = engine_->virial();
  box_pairs0_ = engine_->counts().pair;
}

double Simulation::kinetic(double t_local) const {
  double k = 0;
  for (int i = 0; i < engine_->size(); ++i) k += norm2(engine_->velocity_at(i, t_local));
  return 0.5 * engine_->config().mass * k;
}

double Simulation::potential(double t_local) const {
  if (engine_->config().g == 0) return 0;
  double u = 0;
  for (int i = 0; i < engine_->size(); ++i) u += engine_->position_at(i, t_local).z;
  return engine_->config().mass * engine_->config().g * u;
}

void Simulation::synced_state(double t_local) {
  const auto& c = engine_->config();
  for (int i = 0; i < engine_->size(); ++i) {
    const Vec3 r = engine_->position_at(i, t_local), v = engine_->velocity_at(i, t_local);
    const std::size_t k = 3 * static_cast<std::size_t>(i);
    pos_[k] = wrap(r.x, c.box.x);
    pos_[k + 1] = wrap(r.y, c.box.y);
    pos_[k + 2] = c.periodic_z ? wrap(r.z, c.box.z) : r.z;
    vel_[k] = v.x;
    vel_[k + 1] = v.y;
    vel_[k + 2] = v.z;
  }
}

void Simulation::sample_series(double t) {
  const double local = engine_->now();
  auto& s = record_.series;
  double zsum = 0;
  for (int i = 0; i < engine_->size(); ++i) zsum += engine_->position_at(i, local).z;
  s.time.push_back(t);
  s.step.push_back(engine_->counts().total());
  s.z_cm.push_back(zsum / engine_->size());
  s.kinetic_energy.push_back(kinetic(local));
  s.potential_energy.push_back(engine_->config().mass * engine_->config().g * zsum);
  s.dissipated_energy.push_back(engine_->dissipated());
  s.floor_work.push_back(engine_->floor_work());
  s.floor_z.push_back(engine_->config().has_floor ? engine_->floor().z(local) : 0.0);
}

void Simulation::sample_profile(double) {
  synced_state(engine_->now());
  sampler_->add_sample(pos_, vel_);
}

void Simulation::take_snapshot(double t) {
  synced_state(engine_->now());
  record_.snapshots.push_back({t, engine_->counts().total(), pos_, vel_});
}

bool Simulation::run(const Hooks& hooks) {
  const auto& r = prm_.run;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_end = r.t_eq + r.t_meas;
  while (!finished_) {
    const double epoch = static_cast<double>(tick_) * dt_tick_;
    const double t_tick = static_cast<double>(tick_ + 1) * dt_tick_;
    const double t_ts = k_ts_ < n_ts_ ? static_cast<double>(k_ts_) * r.dt_ts : inf;
    const double t_prof =
        k_prof_ < n_prof_ ? r.t_eq + (static_cast<double>(k_prof_) + 0.5) * r.dt_prof : inf;
    const double t_snap = r.dt_snap > 0 && static_cast<double>(k_snap_) * r.dt_snap < t_end - 1e-9
                              ? static_cast<double>(k_snap_) * r.dt_snap
                              : inf;
    const double t_sample = std::min({t_ts, t_prof, t_snap});
    // Samples due at the tick (within round-off of k * dt) are taken before it.
    if (t_sample <= t_tick + 1e-9 * r.dt_ts) {
      engine_->run_until(std::min(t_sample, t_tick) - epoch);
      if (t_sample == t_ts) {
        sample_series(t_ts);
        ++k_ts_;
      } else if (t_sample == t_prof) {
        sample_profile(t_prof);
        ++k_prof_;
      } else {
        take_snapshot(t_snap);
        ++k_snap_;
      }
      continue;
    }
    engine_->run_until(t_tick - epoch);
    bool stop = false;
    tick(hooks, stop);
    if (stop) return false;
  }
  return true;
}

void Simulation::tick(const Hooks& hooks, bool& stop) {
  ++tick_;
  const double t = static_cast<double>(tick_) * dt_tick_;
  bool block_closed = false;
  if (tick_ > eq_ticks_ && prm_.scene == Scene::box) {
    box_.duration.push_back(dt_tick_);
    box_.virial.push_back(engine_->virial() - box_virial0_);
    box_.pairs.push_back(static_cast<double>(engine_->counts().pair - box_pairs0_));
    box_.kinetic.push_back(kinetic(engine_->now()));
    box_virial0_ = engine_->virial();
    box_pairs0_ = engine_->counts().pair;
  }
  if (sampler_ && tick_ > eq_ticks_ &&
      ((tick_ - eq_ticks_) % block_ticks_ == 0 || tick_ == end_ticks_)) {
    sampler_->close_block(static_cast<double>(block_start_tick_) * dt_tick_,
                          static_cast<double>(tick_ - block_start_tick_) * dt_tick_,
                          record_.profiles);
    block_start_tick_ = tick_;
    block_closed = true;
  }
  if (tick_ == eq_ticks_) attach_measurement();
  if (tick_ == end_ticks_) {
    take_snapshot(t);
    fill_record_attributes();
    finished_ = true;
    return;
  }
  engine_->synchronise(dt_tick_);
  engine_->rebase(dt_tick_, t);
  engine_->predict_all(dt_tick_);
  if (validate_) {
    const auto err = engine_->validate_all(0);
    if (!err.empty()) throw std::logic_error("validation at t = " + std::to_string(t) + ": " + err);
  }
  if (hooks.progress)
    hooks.progress({t, prm_.run.t_eq + prm_.run.t_meas, engine_->counts().total()});
  if ((tick_ <= eq_ticks_ || block_closed) && hooks.checkpoint_due && hooks.checkpoint_due()) {
    hooks.write_checkpoint(checkpoint());
    if (hooks.stop_requested && hooks.stop_requested()) stop = true;
  }
}

double Simulation::energy_balance_error() const {
  const double local = engine_->now();
  const double e = kinetic(local) + potential(local);
  const double w = engine_->floor_work(), d = engine_->dissipated();
  const double scale = std::max({std::abs(w) + std::abs(d), std::abs(e0_), 1e-300});
  return std::abs(e - e0_ - (w - d)) / scale;
}

void Simulation::fill_record_attributes() {
  const auto& c = engine_->counts();
  record_.events = {{"pair", c.pair},   {"floor", c.floor},           {"cell", c.cell},
                    {"stale", c.stale}, {"elastic_tc", c.elastic_tc}, {"total", c.total()}};
  record_.t_end = static_cast<double>(tick_) * dt_tick_;
  record_.energy_balance_rel_err = energy_balance_error();
}

// A checkpoint is taken right after a tick: the particles at local time 0 (events are
// predicted anew from them), the engine's sums and counts, the schedule and the record so
// far. This is the one list of its fields, in order, for both writing and reading.
template <class Archive>
void Simulation::checkpoint_fields(Archive& ar, std::vector<Particle>& particles,
                                   Engine::Accumulators& acc) {
  ar(tick_, k_ts_, k_prof_, k_snap_, block_start_tick_, e0_, box_virial0_, box_pairs0_);
  ar(box_.duration, box_.virial, box_.pairs, box_.kinetic);
  ar(particles, acc);
  auto& s = record_.series;
  ar(s.time, s.z_cm, s.kinetic_energy, s.potential_energy, s.dissipated_energy, s.floor_work,
     s.floor_z, s.step);
  auto n_snap = static_cast<std::uint64_t>(record_.snapshots.size());
  ar(n_snap);
  if constexpr (Archive::reading) record_.snapshots.assign(n_snap, {});
  for (auto& snap : record_.snapshots) ar(snap.time, snap.step, snap.position, snap.velocity);
  auto& p = record_.profiles;
  ar(p.z_lo, p.dz, p.n_slabs, p.block_t0, p.block_duration, p.block_samples, p.volume, p.volume_v,
     p.volume_v2, p.centre_mass, p.kinetic_flux, p.collision_flux, p.samples_above_top);
}

std::vector<char> Simulation::checkpoint() const {
  ByteWriter w;
  w.put(kCheckpointMagic);
  w.put(record_.run_json);
  auto particles = engine_->particles();
  auto acc = engine_->accumulators();
  // Writing reads the fields only; the template takes them as non-const to serve both ways.
  const_cast<Simulation*>(this)->checkpoint_fields(w, particles, acc);
  return std::move(w.bytes());
}

void Simulation::restore(const std::vector<char>& bytes) {
  ByteReader rd(bytes);
  std::uint64_t magic = 0;
  rd.get(magic);
  if (magic != kCheckpointMagic) throw std::runtime_error("not a checkpoint of this program");
  std::string json;
  rd.get(json);
  if (json != record_.run_json) throw std::runtime_error("checkpoint of a different RUN.json");
  std::vector<Particle> particles;
  Engine::Accumulators acc;
  checkpoint_fields(rd, particles, acc);
  if (particles.size() != static_cast<std::size_t>(prm_.system.N))
    throw std::runtime_error("checkpoint holds the wrong number of particles");
  if (!rd.done()) throw std::runtime_error("checkpoint has trailing data");

  // The state right after a tick: particles at local time 0, events predicted anew.
  engine_ = std::make_unique<Engine>(engine_config(prm_), particles);
  engine_->set_validation(validate_);
  engine_->set_accumulators(acc);
  engine_->rebase(0, static_cast<double>(tick_) * dt_tick_);
  if (tick_ >= eq_ticks_ && sampler_) engine_->set_sampler(sampler_.get());
  engine_->predict_all(dt_tick_);
}

}  // namespace core
