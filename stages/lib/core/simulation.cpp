#include "core/simulation.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/initial_state.h"
#include "core/number_text.h"
#include "core/serialize.h"

namespace core {

namespace {

// Version 03/02: particles and snapshots carry their periodic images.
constexpr std::uint64_t kCheckpointMagic = 0x33304B43504C4752ULL;  // "RGLPCK03"
constexpr std::uint64_t kFinalMagic = 0x32305346504C4752ULL;       // "RGLPFS02"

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
      c.floor_kind = s.floor.kind;
      c.floor_T = s.floor.T;
      c.seed = p.run.seed;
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

// The whole periods wrap(x, L) removes from x.
std::int32_t wraps(double x, double L) {
  return L <= 0 ? 0 : static_cast<std::int32_t>(std::lround((x - wrap(x, L)) / L));
}

}  // namespace

Simulation::Simulation(const RunParams& params, std::string run_json, bool validate,
                       const StartProfile* start)
    : Simulation(params, std::move(run_json), initial_state(params, start), validate) {}

Simulation::Simulation(const RunParams& params, std::string run_json, std::vector<Particle> initial,
                       bool validate)
    : prm_(params), validate_(validate) {
  const auto& r = prm_.run;
  dt_tick_ = r.dt_tick;
  eq_ticks_ = ticks_in(r.t_eq, dt_tick_, "run.t_eq");
  end_ticks_ = eq_ticks_ + ticks_in(r.t_meas, dt_tick_, "run.t_meas");
  block_ticks_ = std::max(1L, ticks_in(r.dt_block, dt_tick_, "run.dt_block"));
  n_ts_ = static_cast<long>(std::floor((r.t_eq + r.t_meas) / r.dt_ts + 1e-9)) + 1;
  n_prof_ = prm_.scene == Scene::leidenfrost ? std::lround(r.t_meas / r.dt_prof) : 0;

  if (initial.size() != static_cast<std::size_t>(prm_.system.N))
    throw std::invalid_argument("the initial state holds " + std::to_string(initial.size()) +
                                " particles, not system.N = " + std::to_string(prm_.system.N));
  engine_ = std::make_unique<Engine>(engine_config(prm_), initial);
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
  take_snapshot(0);  // the initial state: the first frame of the run's timeline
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

// The state at t with each particle's periodic image: the engine's count of wraps plus the
// wrap synced_state applies, so that position + image * box is the unwrapped position.
void Simulation::take_snapshot(double t) {
  const double local = engine_->now();
  synced_state(local);
  const auto& box = engine_->config().box;
  std::vector<std::int32_t> image(pos_.size());
  for (int i = 0; i < engine_->size(); ++i) {
    const Vec3 r = engine_->position_at(i, local);
    const auto& n = engine_->image(i);
    const std::size_t k = 3 * static_cast<std::size_t>(i);
    image[k] = n[0] + wraps(r.x, box.x);
    image[k + 1] = n[1] + wraps(r.y, box.y);
    image[k + 2] = engine_->config().periodic_z ? n[2] + wraps(r.z, box.z) : 0;
  }
  record_.snapshots.push_back({t, engine_->counts().total(), pos_, vel_, std::move(image)});
}

bool Simulation::run(const Hooks& hooks) {
  const auto& r = prm_.run;
  const double inf = std::numeric_limits<double>::infinity();
  while (!finished_) {
    const double epoch = static_cast<double>(tick_) * dt_tick_;
    const double t_tick = static_cast<double>(tick_ + 1) * dt_tick_;
    const double t_ts = k_ts_ < n_ts_ ? static_cast<double>(k_ts_) * r.dt_ts : inf;
    const double t_prof =
        k_prof_ < n_prof_ ? r.t_eq + (static_cast<double>(k_prof_) + 0.5) * r.dt_prof : inf;
    // A snapshot due at the tick itself is taken by tick(), as the final state is: a run that
    // ends at this tick and one that goes on then record the same state.
    const double k_snap_time = static_cast<double>(k_snap_) * r.dt_snap;
    const double t_snap =
        r.dt_snap > 0 && k_snap_time < t_tick - 1e-9 * dt_tick_ ? k_snap_time : inf;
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
  const bool snapshot_due = snapshot_at(k_snap_, t);
  if (snapshot_due || tick_ == end_ticks_) take_snapshot(t);
  if (snapshot_due) ++k_snap_;
  if (tick_ == end_ticks_) {
    fill_record_attributes();
    new_epoch(t);  // the state a longer run has after this tick: its final checkpoint
    finished_ = true;
    return;
  }
  new_epoch(t);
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

void Simulation::new_epoch(double t) {
  engine_->synchronise(dt_tick_);
  engine_->rebase(dt_tick_, t);
  engine_->predict_all(dt_tick_);
}

bool Simulation::snapshot_at(long k, double t) const {
  const double dt = prm_.run.dt_snap;
  return dt > 0 && std::abs(static_cast<double>(k) * dt - t) <= 1e-9 * dt_tick_;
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
// predicted anew from them), the engine's sums and counts, the schedule (state_fields) and the
// record so far (record_fields). These are the one list of its fields, in order, for both
// writing and reading. A final state holds the state fields only: its record is the RUN.h5.
template <class Archive>
void Simulation::state_fields(Archive& ar, std::vector<Particle>& particles,
                              Engine::Accumulators& acc) {
  ar(tick_, k_ts_, k_prof_, k_snap_, block_start_tick_, e0_, box_virial0_, box_pairs0_);
  ar(box_.duration, box_.virial, box_.pairs, box_.kinetic);
  ar(particles, acc);
}

template <class Archive>
void Simulation::record_fields(Archive& ar) {
  auto& s = record_.series;
  ar(s.time, s.z_cm, s.kinetic_energy, s.potential_energy, s.dissipated_energy, s.floor_work,
     s.floor_z, s.step);
  auto n_snap = static_cast<std::uint64_t>(record_.snapshots.size());
  ar(n_snap);
  if constexpr (Archive::reading) record_.snapshots.assign(n_snap, {});
  for (auto& snap : record_.snapshots)
    ar(snap.time, snap.step, snap.position, snap.velocity, snap.image);
  auto& p = record_.profiles;
  ar(p.z_lo, p.dz, p.n_slabs, p.block_t0, p.block_duration, p.block_samples, p.volume, p.volume_v,
     p.volume_v2, p.centre_mass, p.kinetic_flux, p.collision_flux, p.samples_above_top);
}

std::vector<char> Simulation::write_state(std::uint64_t magic, bool with_record) const {
  ByteWriter w;
  w.put(magic);
  w.put(record_.run_json);
  auto particles = engine_->particles();
  auto acc = engine_->accumulators();
  // Writing reads the fields only; the templates take them as non-const to serve both ways.
  auto* self = const_cast<Simulation*>(this);
  self->state_fields(w, particles, acc);
  if (with_record) self->record_fields(w);
  return std::move(w.bytes());
}

std::vector<char> Simulation::checkpoint() const {
  return write_state(kCheckpointMagic, true);
}

std::vector<char> Simulation::final_state() const {
  if (!finished_) throw std::logic_error("final_state() before the run has finished");
  return write_state(kFinalMagic, false);
}

void Simulation::restore(const std::vector<char>& bytes) {
  read_state(bytes, kCheckpointMagic, record_.run_json);
}

void Simulation::extend(const std::vector<char>& final_state, const RunRecord& done_record,
                        const RunParams& done) {
  const long done_end = ticks_in(done.run.t_eq, dt_tick_, "run.t_eq") +
                        ticks_in(done.run.t_meas, dt_tick_, "run.t_meas");
  if (done_end >= end_ticks_ || done.run.t_eq != prm_.run.t_eq)
    throw std::invalid_argument("the done run is not a shorter window of this one");
  // A partial last block was closed at the end: the longer run sums that block to its full length.
  if (sampler_ && (done_end - eq_ticks_) % block_ticks_ != 0)
    throw std::invalid_argument(
        "its run.t_meas = " + number_text(done.run.t_meas, 12) +
        " is not a multiple of run.dt_block = " + number_text(prm_.run.dt_block, 12) +
        ": its last profile block is partial and cannot be continued");
  read_state(final_state, kFinalMagic, done_record.run_json);
  record_.series = done_record.series;
  record_.snapshots = done_record.snapshots;
  record_.profiles = done_record.profiles;
  // The state and the record must be of the same end: the schedule's counts and the events.
  const auto& last = record_.snapshots;
  if (tick_ != done_end || static_cast<long>(record_.series.time.size()) != k_ts_ || last.empty() ||
      last.back().step != engine_->counts().total())
    throw std::runtime_error("not the final state of the run that ended at t = " +
                             number_text(done_record.t_end, 12));
  // The final state is a snapshot of the longer run only where one of its snapshots is due.
  if (!snapshot_at(k_snap_ - 1, time())) record_.snapshots.pop_back();
}

// The state written by write_state(magic, ...) of the run whose RUN.json is `run_json`, into
// this simulation: the particles right after a tick, at local time 0, events predicted anew.
void Simulation::read_state(const std::vector<char>& bytes, std::uint64_t magic,
                            const std::string& run_json) {
  const char* what = magic == kFinalMagic ? "final state" : "checkpoint";
  ByteReader rd(bytes);
  std::uint64_t got = 0;
  rd.get(got);
  if (got != magic) throw std::runtime_error(std::string("not a ") + what + " of this program");
  std::string json;
  rd.get(json);
  if (json != run_json) throw std::runtime_error(std::string(what) + " of a different RUN.json");
  std::vector<Particle> particles;
  Engine::Accumulators acc;
  state_fields(rd, particles, acc);
  if (magic == kCheckpointMagic) record_fields(rd);
  if (particles.size() != static_cast<std::size_t>(prm_.system.N))
    throw std::runtime_error(std::string(what) + " holds the wrong number of particles");
  if (!rd.done()) throw std::runtime_error(std::string(what) + " has trailing data");

  engine_ = std::make_unique<Engine>(engine_config(prm_), particles);
  engine_->set_validation(validate_);
  engine_->set_accumulators(acc);
  engine_->rebase(0, static_cast<double>(tick_) * dt_tick_);
  if (tick_ >= eq_ticks_ && sampler_) engine_->set_sampler(sampler_.get());
  engine_->predict_all(dt_tick_);
}

}  // namespace core
