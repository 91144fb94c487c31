#include "core/engine.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/geometry.h"
#include "core/profile_sampler.h"

namespace core {

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::none:
      return "none";
    case EventKind::pair:
      return "pair";
    case EventKind::cell:
      return "cell";
    case EventKind::floor:
      return "floor";
  }
  return "unknown";
}

namespace {
// Number of cells of width >= min_width that fit in length.
int cells_along(double length, double min_width) {
  int n = std::max(1, static_cast<int>(std::floor(length / min_width)));
  while (n > 1 && length / n < min_width) --n;
  return n;
}
}  // namespace

Engine::Engine(const EngineConfig& config, std::vector<Particle> particles)
    : cfg_(config), p_(std::move(particles)) {
  const int N = size();
  sigma2_ = cfg_.d * cfg_.d;
  if (cfg_.has_floor)
    floor_ = Floor(cfg_.floor_A, cfg_.floor_omega, cfg_.floor_phase, cfg_.d / 2, cfg_.g,
                   cfg_.flat_floor);
  if (cfg_.pairs) {
    n_[0] = cells_along(cfg_.box.x, cfg_.d);
    n_[1] = cells_along(cfg_.box.y, cfg_.d);
    w_[0] = cfg_.box.x / n_[0];
    w_[1] = cfg_.box.y / n_[1];
    if (cfg_.periodic_z) {
      n_[2] = cells_along(cfg_.box.z, cfg_.d);
      w_[2] = cfg_.box.z / n_[2];
    } else {
      // The lowest layer starts at the floor's lowest point and is tall enough that only its
      // particles can reach the floor (a centre touching the floor is at most 2A + d/2 above
      // that point); the top layer is open-ended.
      z0_ = -cfg_.floor_A;
      const double height = cfg_.z_top - z0_;
      n_[2] = cells_along(height, std::max(cfg_.d, 2 * cfg_.floor_A + cfg_.d / 2));
      w_[2] = height / n_[2];
    }
    if (n_[0] < 3 || n_[1] < 3 || (cfg_.periodic_z && n_[2] < 3))
      throw std::invalid_argument("the periodic box must be at least 3 diameters wide");
  }
  head_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], -1);
  next_.assign(N, -1);
  prev_.assign(N, -1);
  ev_.assign(N, Event{});
  queue_.reset(N + 1);
}

void Engine::set_accumulators(const Accumulators& a) {
  dissipated_ = a.dissipated;
  floor_work_ = a.floor_work;
  virial_ = a.virial;
  counts_ = a.counts;
}

Vec3 Engine::position_at(int i, double t) const {
  const auto& a = p_[i];
  const double tau = t - a.t;
  Vec3 r = a.r + tau * a.v;
  r.z -= 0.5 * cfg_.g * tau * tau;
  return r;
}

Vec3 Engine::velocity_at(int i, double t) const {
  Vec3 v = p_[i].v;
  v.z -= cfg_.g * (t - p_[i].t);
  return v;
}

void Engine::advance(int i, double t) {
  auto& a = p_[i];
  const double tau = t - a.t;
  if (tau == 0) return;
  a.r.x += tau * a.v.x;
  a.r.y += tau * a.v.y;
  a.r.z += tau * a.v.z - 0.5 * cfg_.g * tau * tau;
  a.v.z -= cfg_.g * tau;
  a.t = t;
}

Vec3 Engine::separation(const Vec3& a, const Vec3& b) const {
  Vec3 dr = a - b;
  const auto wrap = [](double& x, double L) {
    if (x > 0.5 * L)
      x -= L;
    else if (x < -0.5 * L)
      x += L;
  };
  wrap(dr.x, cfg_.box.x);
  wrap(dr.y, cfg_.box.y);
  if (cfg_.periodic_z) wrap(dr.z, cfg_.box.z);
  return dr;
}

int Engine::cell_of(const Vec3& r) const {
  const auto index = [](double x, double lo, double w, int n) {
    const int c = static_cast<int>(std::floor((x - lo) / w));
    return std::clamp(c, 0, n - 1);
  };
  const int cx = index(r.x, 0, w_[0], n_[0]);
  const int cy = index(r.y, 0, w_[1], n_[1]);
  const int cz = index(r.z, cfg_.periodic_z ? 0 : z0_, w_[2], n_[2]);
  return (cz * n_[1] + cy) * n_[0] + cx;
}

void Engine::insert_cell(int i, int cell) {
  p_[i].cell = cell;
  prev_[i] = -1;
  next_[i] = head_[cell];
  if (head_[cell] >= 0) prev_[head_[cell]] = i;
  head_[cell] = i;
}

void Engine::remove_cell(int i) {
  if (prev_[i] >= 0)
    next_[prev_[i]] = next_[i];
  else
    head_[p_[i].cell] = next_[i];
  if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
}

// f(j, wrap): wrap[a] = +1 when the neighbouring cell is reached across the upper periodic
// face along axis a (j's image sits one box length up), -1 across the lower face, else 0.
template <class F>
void Engine::for_each_neighbour(int i, F&& f) const {
  const int c = p_[i].cell;
  const int cx = c % n_[0], cy = (c / n_[0]) % n_[1], cz = c / (n_[0] * n_[1]);
  const auto wrapped = [](int k, int n) { return k < 0 ? -1 : (k >= n ? 1 : 0); };
  int wrap[3] = {0, 0, 0};
  for (int dz = -1; dz <= 1; ++dz) {
    int z = cz + dz;
    if (cfg_.periodic_z) {
      wrap[2] = wrapped(z, n_[2]);
      z = (z + n_[2]) % n_[2];
    } else if (z < 0 || z >= n_[2]) {
      continue;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      wrap[1] = wrapped(cy + dy, n_[1]);
      const int y = (cy + dy + n_[1]) % n_[1];
      for (int dx = -1; dx <= 1; ++dx) {
        wrap[0] = wrapped(cx + dx, n_[0]);
        const int x = (cx + dx + n_[0]) % n_[0];
        for (int j = head_[(z * n_[1] + y) * n_[0] + x]; j >= 0; j = next_[j])
          if (j != i) f(j, wrap);
      }
    }
  }
}

void Engine::predict(int i) {
  const auto& a = p_[i];  // already at now_
  Event best;
  best.t = t_limit_;
  if (cfg_.pairs) {
    // Cell crossings.
    const int c = a.cell;
    const int cell_index[3] = {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])};
    for (int axis = 0; axis < 3; ++axis) {
      const int k = cell_index[axis];
      const double x = component(a.r, axis), v = component(a.v, axis);
      int side = 0;
      double dt;
      if (axis < 2 || cfg_.periodic_z) {
        dt = linear_exit_time(x, v, k * w_[axis], (k + 1) * w_[axis], side);
      } else {
        const double lo = k == 0 ? -kNever : z0_ + k * w_[2];
        const double hi = k == n_[2] - 1 ? kNever : z0_ + (k + 1) * w_[2];
        dt = cfg_.g > 0 ? parabolic_exit_time(x, v, cfg_.g, lo, hi, side)
                        : linear_exit_time(x, v, lo, hi, side);
      }
      if (now_ + dt < best.t) {
        best = {now_ + dt,
                -1,
                0,
                EventKind::cell,
                static_cast<std::int8_t>(axis),
                static_cast<std::int8_t>(side)};
      }
    }
    // Pair collisions with the particles of the 27 neighbouring cells. The image of j is the
    // one in the neighbouring cell, not the minimum image: with 3 cells along an axis
    // (3 d <= L < 4 d) the two differ, and the minimum image now need not be the image that
    // collides before either particle leaves its cell (found by tests/engine/test_oracle.cpp:
    // collisions across the periodic faces were missed in boxes of 3 cells). With 4 or more
    // cells the two images coincide and this is the same arithmetic as separation().
    for_each_neighbour(i, [&](int j, const int* wrap) {
      const auto& b = p_[j];
      const double tau = now_ - b.t;
      Vec3 rb = b.r + tau * b.v;
      rb.z -= 0.5 * cfg_.g * tau * tau;
      Vec3 vb = b.v;
      vb.z -= cfg_.g * tau;
      Vec3 dr = a.r - rb;
      for (int axis = 0; axis < 3; ++axis)
        if (wrap[axis] != 0) component(dr, axis) -= wrap[axis] * component(cfg_.box, axis);
      const double dt = pair_contact_time_before(dr, a.v - vb, sigma2_, best.t - now_);
      if (now_ + dt < best.t) best = {now_ + dt, j, b.counter, EventKind::pair, 0, 0};
    });
  }
  if (cfg_.has_floor && (!cfg_.pairs || a.cell < n_[0] * n_[1])) {
    const double tf = floor_.contact_time(now_, a.r.z, a.v.z, best.t);
    if (tf < best.t) best = {tf, -1, 0, EventKind::floor, 0, 0};
  }
  if (best.kind == EventKind::none) best.t = kNever;
  ev_[i] = best;
  queue_.update(i, best.t);
}

void Engine::move_cell(int i, int axis, int side) {
  auto& a = p_[i];
  const int c = a.cell;
  int k[3] = {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])};
  k[axis] += side;
  const bool periodic = axis < 2 || cfg_.periodic_z;
  if (periodic && k[axis] == n_[axis]) {
    k[axis] = 0;
    component(a.r, axis) -= component(cfg_.box, axis);
  } else if (periodic && k[axis] < 0) {
    k[axis] = n_[axis] - 1;
    component(a.r, axis) += component(cfg_.box, axis);
  }
  remove_cell(i);
  insert_cell(i, (k[2] * n_[1] + k[1]) * n_[0] + k[0]);
}

void Engine::process(int i) {
  const Event e = ev_[i];
  now_ = e.t;
  switch (e.kind) {
    case EventKind::pair: {
      const int j = e.partner;
      if (p_[j].counter != e.partner_counter) {  // the partner moved on: predict again
        ++counts_.stale;
        advance(i, now_);
        predict(i);
        return;
      }
      advance(i, now_);
      advance(j, now_);
      auto& a = p_[i];
      auto& b = p_[j];
      const Vec3 dr = separation(a.r, b.r);
      const double dist = norm(dr);
      const Vec3 n = (1 / dist) * dr;
      const bool elastic = now_ - a.t_last < cfg_.t_c || now_ - b.t_last < cfg_.t_c;
      double dv1n = 0;
      dissipated_.add(collide_pair(a.v, b.v, n, elastic ? 1.0 : cfg_.r, cfg_.mass, dv1n));
      virial_.add(cfg_.mass * dv1n * dist);
      if (sampler_) sampler_->add_collision(a.r.z, b.r.z, cfg_.mass * dv1n * n.z);
      a.t_last = b.t_last = now_;
      ++a.counter;
      ++b.counter;
      ++counts_.pair;
      if (elastic && cfg_.r < 1) ++counts_.elastic_tc;
      if (validate_) {
        check_particle(i);
        check_particle(j);
      }
      predict(i);
      predict(j);
      return;
    }
    case EventKind::cell:
      advance(i, now_);
      move_cell(i, e.axis, e.side);
      ++counts_.cell;
      predict(i);
      return;
    case EventKind::floor: {
      advance(i, now_);
      auto& a = p_[i];
      const double vw = floor_.v(now_);
      const bool elastic = now_ - a.t_last < cfg_.t_c;
      const double rw = elastic ? 1.0 : cfg_.r_wall;
      const double vz = a.v.z;
      double vz_new = vw - rw * (vz - vw);
      // Flat floor: where the real floor would recede faster than the sphere falls, the rule
      // above sends it down through the plane; it is reflected as by a floor at rest instead.
      if (floor_.flat() && vz_new <= 0) vz_new = -rw * vz;
      floor_work_.add(0.5 * cfg_.mass * (vz_new * vz_new - vz * vz));
      a.v.z = vz_new;
      a.t_last = now_;
      ++a.counter;
      ++counts_.floor;
      if (elastic && cfg_.r_wall < 1) ++counts_.elastic_tc;
      if (validate_) check_particle(i);
      predict(i);
      return;
    }
    case EventKind::none:
      throw std::logic_error("engine: a particle without event reached the top of the queue");
  }
}

void Engine::run_until(double t_sys) {
  const int system_slot = size();
  queue_.update(system_slot, t_sys);
  for (int i = queue_.top(); i != system_slot; i = queue_.top()) process(i);
  now_ = t_sys;
}

int Engine::step() {
  const int i = queue_.top();
  if (i == size() || queue_.top_time() == kNever) return -1;
  process(i);
  return i;
}

void Engine::synchronise(double t) {
  for (int i = 0; i < size(); ++i) advance(i, t);
  now_ = t;
}

void Engine::rebase(double shift, double t_epoch) {
  // Without pairs (ball scene) no cell crossing ever wraps x and y, so they would grow without
  // bound and lose precision (5e-8 after 1e5 time units, tests/engine/test_long_runs.cpp):
  // reduce them into [0, L) here. fmod is exact and the reduction is idempotent, so a restored
  // checkpoint (re-based by 0) keeps its state bit for bit.
  const auto reduce = [](double& x, double L) {
    x = std::fmod(x, L);
    if (x < 0) x += L;
    if (x >= L) x -= L;
  };
  for (auto& a : p_) {
    a.t -= shift;
    a.t_last -= shift;
    if (!cfg_.pairs && cfg_.box.x > 0 && cfg_.box.y > 0) {
      reduce(a.r.x, cfg_.box.x);
      reduce(a.r.y, cfg_.box.y);
    }
  }
  now_ -= shift;
  if (cfg_.has_floor) floor_.set_epoch(t_epoch);
}

void Engine::predict_all(double t_limit) {
  t_limit_ = t_limit;
  std::fill(head_.begin(), head_.end(), -1);
  // Insert in reverse so that each cell lists its particles in increasing index order.
  if (cfg_.pairs)
    for (int i = size() - 1; i >= 0; --i) insert_cell(i, cell_of(position_at(i, p_[i].t)));
  for (int i = 0; i < size(); ++i) {
    advance(i, now_);
    predict(i);
  }
  std::vector<double> times(size() + 1);
  for (int i = 0; i < size(); ++i) times[i] = ev_[i].t;
  times[size()] = queue_.time(size());
  queue_.rebuild(times);
}

void Engine::check_particle(int i) const {
  const auto ri = position_at(i, now_);
  const double tol = 1e-10 * cfg_.d;
  if (cfg_.has_floor && ri.z - 0.5 * cfg_.d - floor_.surface(now_) < -tol) {
    std::ostringstream s;
    s.precision(17);
    s << "validation: particle " << i << " below the floor at t = " << now_ << " (gap "
      << ri.z - 0.5 * cfg_.d - floor_.surface(now_) << ")";
    throw std::logic_error(s.str());
  }
  if (!cfg_.pairs) return;
  for_each_neighbour(i, [&](int j, const int*) {
    const double dist = norm(separation(ri, position_at(j, now_)));
    if (dist < cfg_.d - tol) {
      std::ostringstream s;
      s.precision(17);
      s << "validation: particles " << i << " and " << j << " overlap by " << cfg_.d - dist
        << " at t = " << now_;
      throw std::logic_error(s.str());
    }
  });
}

std::string Engine::validate_all(double t) const {
  const double tol = 1e-10 * cfg_.d;
  for (int i = 0; i < size(); ++i) {
    const auto ri = position_at(i, t);
    if (cfg_.has_floor && ri.z - 0.5 * cfg_.d - floor_.surface(t) < -tol)
      return "particle " + std::to_string(i) + " below the floor";
    if (!cfg_.pairs) continue;
    std::string err;
    for_each_neighbour(i, [&](int j, const int*) {
      if (j > i && norm(separation(ri, position_at(j, t))) < cfg_.d - tol)
        err = "particles " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
    });
    if (!err.empty()) return err;
  }
  return "";
}

}  // namespace core
