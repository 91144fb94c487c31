#include "core/engine.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <type_traits>

#include "core/geometry.h"
#include "core/number_text.h"
#include "core/profile_sampler.h"
#include "core/rng.h"

namespace core {

const char* event_kind_name(EventKind kind) {
  // In the order of the enumerators.
  static constexpr const char* kNames[] = {"none", "pair", "cell", "floor"};
  static_assert(std::size(kNames) == static_cast<std::size_t>(EventKind::floor) + 1);
  return kNames[static_cast<std::size_t>(kind)];
}

namespace {
GridConfig grid_config(const EngineConfig& c, int n_particles) {
  GridConfig g;
  g.box = c.box;
  g.periodic_z = c.periodic_z;
  g.d = c.d;
  // The lowest layer starts at the floor's lowest point and is tall enough that only its
  // particles can reach the floor (a centre touching the floor is at most 2A + d/2 above that
  // point); the top layer is open-ended. A floor at rest (A = 0: the thermal floor's plane)
  // starts the grid at z = 0, and its layers of height >= d hold the touching centres at d/2.
  g.z0 = -c.floor_A;
  g.z_top = c.z_top;
  g.min_height = 2 * c.floor_A + c.d / 2;
  g.max_cells = 2L * n_particles;
  return g;
}
}  // namespace

Engine::Engine(const EngineConfig& config, const std::vector<Particle>& particles) : cfg_(config) {
  const int N = static_cast<int>(particles.size());
  sigma2_ = cfg_.d * cfg_.d;
  if (cfg_.has_floor && cfg_.floor_kind == FloorKind::thermal) {
    if (!(cfg_.floor_T > 0) || cfg_.floor_A != 0 || cfg_.floor_omega != 0)
      throw std::invalid_argument("engine: a thermal floor needs floor_T > 0 and no drive");
    floor_ = Floor::at_rest(cfg_.d / 2, cfg_.g);
  } else if (cfg_.has_floor) {
    floor_ = Floor(cfg_.floor_A, cfg_.floor_omega, cfg_.floor_phase, cfg_.d / 2, cfg_.g,
                   cfg_.flat_floor);
  }
  if (cfg_.pairs) grid_ = CellGrid(grid_config(cfg_, N));
  grid_.reset_slots(N);
  cand_.slot.resize(static_cast<std::size_t>(27 * grid_.capacity() + 64));
  cand_.code.resize(cand_.slot.size());
  cand_.resize_results();
  s_.assign(N, SlotState{});
  // Only what the scene needs: floor contact times with a floor, collision times with the TC
  // model.
  t_cell_.assign(N, kNever);
  if (cfg_.has_floor) t_floor_.assign(N, kNever);
  if (cfg_.t_c > 0) t_last_.assign(N, 0.0);
  image_.resize(N);
  id_.resize(N);
  slot_.resize(N);
  axis_.assign(N, 0);
  truncated_.assign(N, 0);
  side_.assign(N, 0);
  pairs_.assign(static_cast<std::size_t>(N) * kPairEntries, PairEntry{});
  for (int k = 0; k < N; ++k) {
    const auto& p = particles[k];
    s_[k].x = p.r.x;
    s_[k].y = p.r.y;
    s_[k].z = p.r.z;
    s_[k].vx = p.v.x;
    s_[k].vy = p.v.y;
    s_[k].vz = p.v.z;
    s_[k].t = p.t;
    if (cfg_.t_c > 0) t_last_[k] = p.t_last;
    s_[k].counter = p.counter;
    image_[k] = p.image;
    id_[k] = slot_[k] = k;
  }
  queue_.reset(N + 1);
}

void Engine::set_accumulators(const Accumulators& a) {
  dissipated_ = a.dissipated;
  floor_work_ = a.floor_work;
  virial_ = a.virial;
  counts_ = a.counts;
}

// ---------------------------------------------------------------------------------------------
// State.

Vec3 Engine::position_of_slot(int k, double t) const {
  const double tau = t - s_[k].t;
  Vec3 r{s_[k].x + tau * s_[k].vx, s_[k].y + tau * s_[k].vy, s_[k].z + tau * s_[k].vz};
  r.z -= 0.5 * cfg_.g * tau * tau;
  return r;
}

Vec3 Engine::position_at(int id, double t) const {
  return position_of_slot(slot_[id], t);
}

Vec3 Engine::velocity_at(int id, double t) const {
  const int k = slot_[id];
  return {s_[k].vx, s_[k].vy, s_[k].vz - cfg_.g * (t - s_[k].t)};
}

Particle Engine::particle(int id) const {
  const int k = slot_[id];
  Particle p;
  p.r = position(k);
  p.v = velocity(k);
  p.t = s_[k].t;
  if (cfg_.t_c > 0) p.t_last = t_last_[k];
  p.counter = s_[k].counter;
  p.cell = s_[k].cell;
  p.image = image_[k];
  return p;
}

std::vector<Particle> Engine::particles() const {
  std::vector<Particle> p(size());
  for (int id = 0; id < size(); ++id) p[id] = particle(id);
  return p;
}

void Engine::advance(int k, double t) {
  const double tau = t - s_[k].t;
  if (tau == 0) return;
  s_[k].x += tau * s_[k].vx;
  s_[k].y += tau * s_[k].vy;
  s_[k].z += tau * s_[k].vz - 0.5 * cfg_.g * tau * tau;
  s_[k].vz -= cfg_.g * tau;
  s_[k].t = t;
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

template <class F>
void Engine::for_each_neighbour(int k, F&& f) const {
  grid_.for_each_searched_cell(s_[k].cell, -1, 0, [&](int c, int code) {
    grid_.for_each_member(c, [&](int j) {
      if (j != k) f(j, grid_.image_shift(code));
    });
  });
}

// ---------------------------------------------------------------------------------------------
// The schedule of one particle: the earliest of its crossing, floor contact and first pair entry.

double Engine::next_time(int k) const {
  return std::min({floor_time(k), pairs_[k * kPairEntries].t, t_cell_[k]});
}

EventKind Engine::next_kind(int k) const {
  const double tp = pairs_[k * kPairEntries].t;
  const double tf = floor_time(k);
  if (tf <= tp && tf <= t_cell_[k] && tf < kNever) return EventKind::floor;
  if (tp <= t_cell_[k] && tp < kNever) return EventKind::pair;
  if (t_cell_[k] < kNever) return EventKind::cell;
  return EventKind::none;
}

Event Engine::event(int id) const {
  const int k = slot_[id];
  Event e;
  e.kind = next_kind(k);
  e.t = next_time(k);
  if (e.kind == EventKind::pair) {
    e.partner = id_[pairs_[k * kPairEntries].partner];
    e.partner_counter = pairs_[k * kPairEntries].counter;
  } else if (e.kind == EventKind::cell) {
    e.axis = axis_[k];
    e.side = side_[k];
  }
  return e;
}

int Engine::top() const {
  const int k = queue_.top();
  return k == size() ? size() : id_[k];
}

// Pair entries later than this are not kept. The list holds the earliest collisions of all
// candidates tested since the last full prediction, in order; once it has been full, a
// candidate found later than its last entry may have been dropped, so nothing later than that
// entry can be added (not even after stale entries were removed from its front, which leaves
// a shorter list that is still the true beginning of the sequence). Else the bound is the
// floor contact (after it the velocity changes and everything is predicted anew) or the limit.
double Engine::pair_bound(int k) const {
  const PairEntry* list = &pairs_[k * kPairEntries];
  const double base = std::min(floor_time(k), t_limit_);
  if (truncated_[k])
    for (int e = kPairEntries - 1; e >= 0; --e)
      if (list[e].partner >= 0) return std::min(base, list[e].t);
  return std::min(base, list[kPairEntries - 1].t);
}

namespace {
// A candidate's position and velocity, or those of a few candidates in lanes (GCC vector type).
template <class T>
struct Motion {
  T x, y, z, vx, vy, vz;
};

// The position and velocity of slot a (at now) relative to candidate b (stored tau before now;
// its image shifted by s), b advanced to now in free fall under g; written once for any lane
// type, so that every lane computes what scalar code would, operation for operation.
template <bool Gravity, class A, class B, class T>
inline Motion<T> relative_motion(const A& a, const B& b, T tau, T sx, T sy, T sz, double g) {
  Motion<T> r;
  r.z = (a.z - sz) - (b.z + tau * b.vz);
  r.vz = a.vz - b.vz;
  if constexpr (Gravity) {
    r.z += 0.5 * g * tau * tau;  // b's free fall since its stored time
    r.vz += g * tau;
  }
  r.x = (a.x - sx) - (b.x + tau * b.vx);
  r.y = (a.y - sy) - (b.y + tau * b.vy);
  r.vx = a.vx - b.vx;
  r.vy = a.vy - b.vy;
  return r;
}
}  // namespace

// The first pass, kLanes candidates at a time in GCC vector types: relative_motion() in every
// lane (no fused operations), so that the outcome is that of the scalar code on any target. On
// x86-64 it is compiled twice, for AVX2 (4 lanes in one register) and for the baseline (SSE2, 2 x 2
// lanes), and the loader picks the one the CPU runs.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ENGINE_LANE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ENGINE_LANE_CLONES
#endif

namespace {
using LaneVec = double __attribute__((vector_size(4 * sizeof(double))));
// Four rows of 4 doubles (one candidate each) to four columns (one quantity each): whole-row
// loads and shuffles cost fewer instructions than filling lanes one double at a time, and the
// values are moved, not computed, so the lanes hold what scalar loads would.
inline void transpose4(const LaneVec (&a)[4], LaneVec& c0, LaneVec& c1, LaneVec& c2, LaneVec& c3) {
  using M = long long __attribute__((vector_size(4 * sizeof(long long))));
  const LaneVec t0 = __builtin_shuffle(a[0], a[1], M{0, 4, 2, 6});  // a0[0] a1[0] a0[2] a1[2]
  const LaneVec t1 = __builtin_shuffle(a[0], a[1], M{1, 5, 3, 7});  // a0[1] a1[1] a0[3] a1[3]
  const LaneVec t2 = __builtin_shuffle(a[2], a[3], M{0, 4, 2, 6});
  const LaneVec t3 = __builtin_shuffle(a[2], a[3], M{1, 5, 3, 7});
  c0 = __builtin_shuffle(t0, t2, M{0, 1, 4, 5});
  c1 = __builtin_shuffle(t1, t3, M{0, 1, 4, 5});
  c2 = __builtin_shuffle(t0, t2, M{2, 3, 6, 7});
  c3 = __builtin_shuffle(t1, t3, M{2, 3, 6, 7});
}
// (By reference: a vector returned by value would change the ABI between the clones.)
inline void load4(LaneVec& v, const double* p) {
  std::memcpy(&v, p, sizeof v);
}
}  // namespace

template <bool Gravity, bool Shifted>
ENGINE_LANE_CLONES int Engine::Lanes::pass(const Probe& p, const SlotState* __restrict st,
                                           const int* __restrict slot,
                                           const std::uint8_t* __restrict code,
                                           const double* __restrict shift4, int n, Passed out) {
  using V = Vec;
  static_assert(std::is_same_v<V, LaneVec>);
  static_assert(offsetof(SlotState, vy) == 4 * sizeof(double));  // rows: x y z vx | vy vz t -
  const SlotState& a = p.a;
  int np = 0;
  for (int m = 0; m < n; m += kLanes) {
    V lo[kLanes], hi[kLanes], sh[kLanes];
#pragma GCC unroll 4
    for (int l = 0; l < kLanes; ++l) {
      const SlotState& b = st[slot[m + l]];
      load4(lo[l], &b.x);
      load4(hi[l], &b.vy);
      if constexpr (Shifted) load4(sh[l], shift4 + 4 * code[m + l]);
    }
    V bx, by, bz, bvx, bvy, bvz, tb, rest, sx{}, sy{}, sz{};
    transpose4(lo, bx, by, bz, bvx);
    transpose4(hi, bvy, bvz, tb, rest);
    if constexpr (Shifted) transpose4(sh, sx, sy, sz, rest);
    const Motion<V> b{bx, by, bz, bvx, bvy, bvz};
    const auto r = relative_motion<Gravity>(a, b, V(p.now - tb), sx, sy, sz, p.g);
    const V bb = r.x * r.vx + r.y * r.vy + r.z * r.vz;
    const V c = r.x * r.x + r.y * r.y + r.z * r.z - p.sigma2;
    const V v2 = r.vx * r.vx + r.vy * r.vy + r.vz * r.vz;
    const auto ok = (bb < 0) & (c < -2 * bb * p.horizon) & (bb * bb - v2 * c > 0);
#pragma GCC unroll 4
    for (int l = 0; l < kLanes; ++l) {
      out.m[np] = m + l;
      out.b[np] = bb[l];
      out.c[np] = c[l];
      out.v2[np] = v2[l];
      np += static_cast<int>(ok[l] & 1);
    }
  }
  return np;
}

// ---------------------------------------------------------------------------------------------
// Prediction.

void Engine::predict_crossing(int k) {
  t_cell_[k] = kNever;
  if (!cfg_.pairs) return;
  const auto c = grid_.coords(s_[k].cell);
  const Vec3 r = position(k), v = velocity(k);
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = grid_.lower_face(axis, c[axis]), hi = grid_.upper_face(axis, c[axis]);
    const double x = component(r, axis), vel = component(v, axis);
    int side = 0;
    const double dt = axis == 2 && cfg_.g > 0 ? parabolic_exit_time(x, vel, cfg_.g, lo, hi, side)
                                              : linear_exit_time(x, vel, lo, hi, side);
    if (now_ + dt < t_cell_[k]) {
      t_cell_[k] = now_ + dt;
      axis_[k] = static_cast<std::int8_t>(axis);
      side_[k] = static_cast<std::int8_t>(side);
    }
  }
  if (t_cell_[k] >= t_limit_) t_cell_[k] = kNever;
}

// The floor contact is searched up to the next crossing only: a particle that leaves the
// bottom layer cannot touch the floor before it returns, and every crossing searches again.
void Engine::predict_floor(int k) {
  if (!cfg_.has_floor) return;
  t_floor_[k] = kNever;
  if (cfg_.pairs && !grid_.bottom_layer(s_[k].cell)) return;
  const double bound = std::min(t_cell_[k], t_limit_);
  const double tf = floor_.contact_time(now_, s_[k].z, s_[k].vz, bound);
  if (tf < bound) t_floor_[k] = tf;
}

// A cell beyond its block (never in a valid state below the open top layer): its slots one
// by one, with room made for 26 more full blocks.
void Engine::take_cell_slow(int c, std::uint8_t code) {
  const int cap = grid_.capacity();
  const std::size_t need = static_cast<std::size_t>(cand_.n + std::max(grid_.count(c), cap));
  if (need + kLanes > cand_.slot.size()) {
    cand_.slot.resize(need + kLanes + 27 * static_cast<std::size_t>(cap));
    cand_.code.resize(cand_.slot.size());
    cand_.resize_results();
  }
  int m = cand_.n;
  grid_.for_each_member(c, [&](int j) {
    cand_.slot[m] = j;
    cand_.code[m++] = code;
  });
  cand_.n = m;
}

// Candidates: the slots of the 27-cell stencil of `cell`, or (face_axis >= 0) of the 9 cells
// that became adjacent after a move along face_axis by face_side, each with the code of its
// cell's image shift (CellGrid::image_shift; written only when some cell is shifted). A
// cell's block is copied whole, so there is no branch per member, and its first records are
// prefetched, so that the search finds them in the cache. Interior cells (no periodic wrap, no
// missing layer: the usual case) take fixed offsets and need no shifts. The count and the
// destination stay in locals: a member would be reloaded after every copy (it may alias).
void Engine::gather(int cell, int face_axis, int face_side) {
  int n = 0;
  int* slots = cand_.slot.data();
  std::uint8_t* codes = cand_.code.data();
  const int* counts = grid_.counts();
  const int* blocks = grid_.member_blocks();
  const SlotState* st = s_.data();
  const bool blocks_of_8 = grid_.capacity() == 8;
  const auto take = [&](int c, std::uint8_t code, bool write_code) {
    const int count = counts[c];
    if (blocks_of_8 && count <= 8) [[likely]] {
      const int* block = blocks + 8 * static_cast<std::ptrdiff_t>(c);
      std::memcpy(slots + n, block, 8 * sizeof(int));
      if (write_code) std::memset(codes + n, code, 8);
      __builtin_prefetch(st + block[0]);  // a stale entry is still a valid slot
      __builtin_prefetch(st + block[1]);
      n += count;
      return;
    }
    cand_.n = n;
    take_cell_slow(c, code);
    n = cand_.n;
    slots = cand_.slot.data();
    codes = cand_.code.data();
  };
  cand_.shifted = !grid_.interior(cell);
  if (!cand_.shifted) {
    if (face_axis < 0) {
      // The 9 rows of 3 cells lie far apart in memory at large N: ask for all their counts and
      // blocks before the first copy waits on one.
      for (int q = 0; q < 27; q += 3) {
        const int row = cell + grid_.stencil_offset(q);
        __builtin_prefetch(counts + row);
        __builtin_prefetch(blocks + 8 * static_cast<std::ptrdiff_t>(row));
        __builtin_prefetch(blocks + 8 * static_cast<std::ptrdiff_t>(row) + 16);
      }
      for (int q = 0; q < 27; ++q) take(cell + grid_.stencil_offset(q), 0, false);
    } else
      for (int q = 0; q < 9; ++q) take(cell + grid_.face_offset(face_axis, face_side, q), 0, false);
  } else {
    grid_.for_each_searched_cell(cell, face_axis, face_side, [&](int c, int code) {
      take(c, static_cast<std::uint8_t>(code), true);
    });
  }
  cand_.n = n;
}

// The first pass of search_candidates: the candidates that may touch slot k within the
// horizon go to cand_.pass with their b = dr.dv, c = |dr|^2 - d^2 and v2 = |dv|^2, with no
// branch per candidate: approaching (b < 0), near enough to touch within the horizon, and on a
// path that meets (the discriminant of pair_contact_time_of); j == k (b = 0) never passes.
template <bool Gravity, bool Shifted>
int Engine::first_pass(int k, double horizon) {
  const int n = cand_.n;
  for (int m = n; m < n + kLanes - 1; ++m) {  // pad with k itself, unshifted: it never passes
    cand_.slot[m] = k;
    cand_.code[m] = CellGrid::kNoShift;
  }
  const Lanes::Probe probe{s_[k], now_, cfg_.g, sigma2_, horizon};
  return Lanes::pass<Gravity, Shifted>(
      probe, s_.data(), cand_.slot.data(), cand_.code.data(), grid_.image_shifts4(), n,
      {cand_.pass.data(), cand_.b.data(), cand_.c.data(), cand_.v2.data()});
}

// Keeps the kPairEntries earliest collisions of slot k with the gathered candidates in its
// sorted list. First pass: the cheap rejection (first_pass). Second pass: the contact times of
// the rest from the first pass's invariants, against the bound that tightens as the list fills.
template <bool Gravity, bool Shifted>
void Engine::search_candidates(int k) {
  work_.pair_tests += cand_.n;
  double bound = pair_bound(k);
  const double horizon = bound - now_;
  const int np = first_pass<Gravity, Shifted>(k, horizon);
  work_.roots += np;
  PairEntry* list = &pairs_[k * kPairEntries];
  for (int q = 0; q < np; ++q) {
    const double dt = pair_contact_time_of(cand_.b[q], cand_.c[q], cand_.v2[q], bound - now_);
    if (!(now_ + dt < bound)) continue;
    // Insert in the sorted list; an equal time keeps the earlier entry first.
    const int j = cand_.slot[cand_.pass[q]];
    const PairEntry e{now_ + dt, j, s_[j].counter};
    int at = kPairEntries - 1;
    while (at > 0 && e.t < list[at - 1].t) {
      list[at] = list[at - 1];
      --at;
    }
    list[at] = e;
    if (list[kPairEntries - 1].partner >= 0) truncated_[k] = 1;
    bound = pair_bound(k);
  }
}

void Engine::search(int k) {
  const bool sh = cand_.shifted;
  if (cfg_.g != 0)
    sh ? search_candidates<true, true>(k) : search_candidates<true, false>(k);
  else
    sh ? search_candidates<false, true>(k) : search_candidates<false, false>(k);
}

void Engine::predict(int k) {
  ++work_.predictions;
  predict_crossing(k);
  predict_floor(k);
  PairEntry* list = &pairs_[k * kPairEntries];
  for (int e = 0; e < kPairEntries; ++e) list[e] = PairEntry{};
  truncated_[k] = 0;
  if (cfg_.pairs) {
    gather(s_[k].cell, -1, 0);
    search(k);
  }
  schedule(k);
}

// ---------------------------------------------------------------------------------------------
// Processing.

void Engine::process(int k) {
  now_ = next_time(k);
  switch (next_kind(k)) {
    case EventKind::pair:
      process_pair(k);
      return;
    case EventKind::cell:
      process_cell(k);
      return;
    case EventKind::floor:
      // One branch per floor event on a constant of the run (always predicted); the
      // vibrating floor's path is its own function, unchanged.
      if (cfg_.floor_kind == FloorKind::thermal)
        process_thermal_floor(k);
      else
        process_floor(k);
      return;
    case EventKind::none:
      throw std::logic_error("engine: a particle without event reached the top of the queue");
  }
}

void Engine::process_pair(int k) {
  PairEntry* list = &pairs_[k * kPairEntries];
  const int j = list[0].partner;
  if (s_[j].counter != list[0].counter) {
    // The partner moved on: the next entry (if still valid) is the earliest of the rest.
    ++counts_.stale;
    int keep = 0;
    for (int e = 1; e < kPairEntries; ++e)
      if (list[e].partner >= 0 && s_[list[e].partner].counter == list[e].counter)
        list[keep++] = list[e];
    for (int e = keep; e < kPairEntries; ++e) list[e] = PairEntry{};
    if (keep == 0) {
      advance(k, now_);
      predict(k);
    } else {
      schedule(k);
    }
    return;
  }
  advance(k, now_);
  advance(j, now_);
  const Vec3 dr = separation(position(k), position(j));
  const double dist = norm(dr);
  const Vec3 n = (1 / dist) * dr;
  const bool elastic =
      cfg_.t_c > 0 && (now_ - t_last_[k] < cfg_.t_c || now_ - t_last_[j] < cfg_.t_c);
  Vec3 va = velocity(k), vb = velocity(j);
  double dv1n = 0;
  dissipated_.add(collide_pair(va, vb, n, elastic ? 1.0 : cfg_.r, cfg_.mass, dv1n));
  s_[k].vx = va.x, s_[k].vy = va.y, s_[k].vz = va.z;
  s_[j].vx = vb.x, s_[j].vy = vb.y, s_[j].vz = vb.z;
  virial_.add(cfg_.mass * dv1n * dist);
  if (sampler_) sampler_->add_collision(s_[k].z, s_[j].z, cfg_.mass * dv1n * n.z);
  if (cfg_.t_c > 0) t_last_[k] = t_last_[j] = now_;
  ++s_[k].counter;
  ++s_[j].counter;
  ++counts_.pair;
  if (elastic && cfg_.r < 1) ++counts_.elastic_tc;
  if (validate_) {
    check_slot(k);
    check_slot(j);
  }
  predict(k);
  predict(j);
}

void Engine::process_cell(int k) {
  advance(k, now_);
  const int axis = axis_[k], side = side_[k];
  double shift = 0;
  const int to = grid_.neighbour(s_[k].cell, axis, side, shift);
  if (axis == 0) s_[k].x += shift;
  if (axis == 1) s_[k].y += shift;
  if (axis == 2) s_[k].z += shift;
  if (shift != 0) image_[k][axis] += side;  // a wrap: the particle left through face `side`
  grid_.remove(k, s_[k].cell);
  grid_.insert(k, to);
  s_[k].cell = to;
  ++counts_.cell;
  predict_crossing(k);
  predict_floor(k);
  ++work_.face_searches;
  gather(to, axis, side);
  search(k);
  schedule(k);
}

void Engine::process_floor(int k) {
  advance(k, now_);
  const bool elastic = cfg_.t_c > 0 && now_ - t_last_[k] < cfg_.t_c;
  const double vz = s_[k].vz;
  const double vz_new = floor_.bounce(now_, vz, elastic ? 1.0 : cfg_.r_wall);
  floor_work_.add(0.5 * cfg_.mass * (vz_new * vz_new - vz * vz));
  s_[k].vz = vz_new;
  if (cfg_.t_c > 0) t_last_[k] = now_;
  ++s_[k].counter;
  ++counts_.floor;
  if (elastic && cfg_.r_wall < 1) ++counts_.elastic_tc;
  if (validate_) check_slot(k);
  predict(k);
}

// The thermal floor: full accommodation. The particle leaves with a velocity drawn from the
// flux-weighted Maxwellian of T_w, m^2 v_z exp(-m v^2 / 2kT) / (2 pi (kT)^2) for v_z > 0:
// v_x, v_y normal with variance T_w (Box-Muller) and v_z Rayleigh of scale sqrt(T_w), whatever
// it arrived with (r_wall plays no part). The draw is keyed by (seed, id, counter before the
// contact): see the comment at the top of engine.h. The floor's work is the whole change of the
// kinetic energy, all three components.
void Engine::process_thermal_floor(int k) {
  advance(k, now_);
  KeyedRng rng(cfg_.seed, RngStream::floor, static_cast<std::uint64_t>(id_[k]), s_[k].counter);
  const double sd = std::sqrt(cfg_.floor_T);
  const double rho = sd * std::sqrt(-2 * std::log(rng.uniform()));
  const double phi = 2 * std::numbers::pi * rng.uniform();
  const double vx = rho * std::cos(phi), vy = rho * std::sin(phi);
  const double vz = sd * std::sqrt(-2 * std::log(rng.uniform()));
  const double before = s_[k].vx * s_[k].vx + s_[k].vy * s_[k].vy + s_[k].vz * s_[k].vz;
  floor_work_.add(0.5 * cfg_.mass * (vx * vx + vy * vy + vz * vz - before));
  s_[k].vx = vx, s_[k].vy = vy, s_[k].vz = vz;
  if (cfg_.t_c > 0) t_last_[k] = now_;  // a collision like any other for the TC model
  ++s_[k].counter;
  ++counts_.floor;
  if (validate_) check_slot(k);
  predict(k);
}

void Engine::run_until(double t_sys) {
  const int system_slot = size();
  queue_.update(system_slot, t_sys);
  for (int k = queue_.top(); k != system_slot; k = queue_.top()) process(k);
  now_ = t_sys;
}

int Engine::step() {
  const int k = queue_.top();
  if (k == size() || queue_.top_time() == kNever) return -1;
  const int id = id_[k];
  process(k);
  return id;
}

// ---------------------------------------------------------------------------------------------
// Ticks.

void Engine::synchronise(double t) {
  for (int k = 0; k < size(); ++k) advance(k, t);
  now_ = t;
}

void Engine::rebase(double shift, double t_epoch) {
  // Without pairs (ball scene) no cell crossing ever wraps x and y, so they would grow without
  // bound and lose precision (5e-8 after 1e5 time units, tests/core/engine/test_long_runs.cpp):
  // reduce them into [0, L) here. fmod is exact and the reduction is idempotent, so a restored
  // checkpoint (re-based by 0) keeps its state bit for bit.
  // The whole periods removed go to the particle's image, so the unwrapped position is kept.
  const auto reduce = [](double& x, double L, std::int32_t& image) {
    const double before = x;
    x = std::fmod(x, L);
    if (x < 0) x += L;
    if (x >= L) x -= L;
    image += static_cast<std::int32_t>(std::lround((before - x) / L));
  };
  for (int k = 0; k < size(); ++k) {
    s_[k].t -= shift;
    if (cfg_.t_c > 0) t_last_[k] -= shift;
    if (!cfg_.pairs && cfg_.box.x > 0 && cfg_.box.y > 0) {
      reduce(s_[k].x, cfg_.box.x, image_[k][0]);
      reduce(s_[k].y, cfg_.box.y, image_[k][1]);
    }
  }
  now_ -= shift;
  if (cfg_.has_floor) floor_.set_epoch(t_epoch);
}

namespace {
template <class T>
void permute(std::vector<T>& a, const std::vector<int>& from) {
  std::vector<T> out(a.size());
  for (std::size_t s = 0; s < a.size(); ++s) out[s] = a[from[s]];
  a.swap(out);
}
}  // namespace

// Slots sorted by (cell, particle id): a counting sort over the ids in increasing order.
void Engine::sort_slots() {
  const int N = size();
  std::vector<int> start(grid_.cells() + 1, 0);
  for (int k = 0; k < N; ++k) ++start[s_[k].cell + 1];
  for (int c = 0; c < grid_.cells(); ++c) start[c + 1] += start[c];
  std::vector<int> from(N);
  for (int id = 0; id < N; ++id) from[start[s_[slot_[id]].cell]++] = slot_[id];
  permute(s_, from);
  if (cfg_.t_c > 0) permute(t_last_, from);
  permute(image_, from);
  permute(id_, from);
  for (int k = 0; k < N; ++k) slot_[id_[k]] = k;
}

void Engine::predict_all(double t_limit) {
  t_limit_ = t_limit;
  const int N = size();
  for (int k = 0; k < N; ++k) advance(k, now_);
  if (cfg_.pairs) {
    for (int k = 0; k < N; ++k) s_[k].cell = grid_.cell_of(position(k));
    sort_slots();
    grid_.clear();
    // Insert in reverse so that each cell lists its slots in increasing order.
    for (int k = N - 1; k >= 0; --k) grid_.insert(k, s_[k].cell);
  }
  for (int k = 0; k < N; ++k) predict(k);
  std::vector<double> times(N + 1);
  for (int k = 0; k < N; ++k) times[k] = next_time(k);
  times[N] = queue_.time(N);
  queue_.rebuild(times);
}

double Engine::bytes_per_particle() const {
  if (size() == 0) return 0;
  const auto vec = [](const auto& v) { return static_cast<double>(v.capacity() * sizeof(v[0])); };
  const double total =
      vec(s_) + vec(t_last_) + vec(image_) + vec(id_) + vec(slot_) + vec(t_cell_) + vec(t_floor_) +
      vec(axis_) + vec(side_) + vec(pairs_) + vec(truncated_) + static_cast<double>(grid_.bytes()) +
      static_cast<double>(cand_.slot.capacity() * (2 * sizeof(int) + 1 + 3 * sizeof(double))) +
      static_cast<double>(queue_.bytes());
  return total / size();
}

// ---------------------------------------------------------------------------------------------
// Validation.

void Engine::check_slot(int k) const {
  const auto ri = position_of_slot(k, now_);
  const double tol = 1e-10 * cfg_.d;
  if (cfg_.has_floor && ri.z - 0.5 * cfg_.d - floor_.surface(now_) < -tol) {
    throw std::logic_error("validation: particle " + std::to_string(id_[k]) +
                           " below the floor at t = " + number_text(now_) + " (gap " +
                           number_text(ri.z - 0.5 * cfg_.d - floor_.surface(now_)) + ")");
  }
  if (!cfg_.pairs) return;
  for_each_neighbour(k, [&](int j, const Vec3&) {
    const double dist = norm(separation(ri, position_of_slot(j, now_)));
    if (dist < cfg_.d - tol) {
      throw std::logic_error("validation: particles " + std::to_string(id_[k]) + " and " +
                             std::to_string(id_[j]) + " overlap by " + number_text(cfg_.d - dist) +
                             " at t = " + number_text(now_));
    }
  });
}

std::string Engine::validate_all(double t) const {
  const double tol = 1e-10 * cfg_.d;
  for (int id = 0; id < size(); ++id) {
    const int k = slot_[id];
    const auto ri = position_of_slot(k, t);
    if (cfg_.has_floor && ri.z - 0.5 * cfg_.d - floor_.surface(t) < -tol)
      return "particle " + std::to_string(id) + " below the floor";
    if (!cfg_.pairs) continue;
    int partner = -1;
    for_each_neighbour(k, [&](int j, const Vec3&) {
      if (id_[j] > id && (partner < 0 || id_[j] < partner) &&
          norm(separation(ri, position_of_slot(j, t))) < cfg_.d - tol)
        partner = id_[j];
    });
    if (partner >= 0)
      return "particles " + std::to_string(id) + " and " + std::to_string(partner) + " overlap";
  }
  return "";
}

}  // namespace core
