// Oracle: the engine's next physical event equals a brute-force search.
//
// Over many random states (few to a few tens of particles in a small periodic base l = 3-4 d,
// gravity, a floor with Gamma = A omega^2 / g = 90 at a random phase; and the box scene, a
// periodic cube of side 3-4 d without gravity), the engine's next event, found with
// Engine::step() while skipping cell crossings and stale pair events, must equal a brute-force
// search over all pairs and all periodic images (9 lateral, 27 in the cube), and over the floor
// for every particle. The brute force shares no code with the engine: it uses no cells, no lazy
// states, no heap, the textbook quadratic in long double for pairs, and for the floor a dense
// time grid (1e-3) with bisection, including bisection on f' to find the dips between grid
// points, so a grazing contact is not stepped over either; far from the floor it jumps over
// stretches where f(0) - |f'(0)| t - M t^2 / 2 > 0, M = g + A omega^2 (no root possible).
//
// Tolerance: times agree to 1e-9 (absolute; times are O(1)) plus the conditioning of the event:
// a position error of ~1e-13 d moves a contact by 1e-13 / v_n, and the engine ends its floor
// search once the gap is below 1e-12 d (floor.h), which moves it by up to 1e-12 / |f'|.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "brute_force.h"
#include "core/floor.h"
#include "engine_test_util.h"

namespace {

using namespace enginetest;
using enginetest::Found;
using enginetest::LD;

struct Scene {
  EngineConfig cfg;
  bool box = false;
};

// Earliest entering contact of two spheres under linear relative motion, over all images.
// Images: every shift k L with |k| <= K, K large enough that no image farther out can come
// within d before `horizon` (fast pairs travel several box lengths in a small box).
Found brute_pair(const Scene& s, const Vec3& ri, const Vec3& vi, const Vec3& rj, const Vec3& vj,
                 LD horizon) {
  const LD L[3] = {s.cfg.box.x, s.cfg.box.y, s.cfg.box.z};
  LD dr0[3] = {LD(ri.x) - rj.x, LD(ri.y) - rj.y, LD(ri.z) - rj.z};
  const LD dv[3] = {LD(vi.x) - vj.x, LD(vi.y) - vj.y, LD(vi.z) - vj.z};
  const int axes_periodic = s.box ? 3 : 2;
  for (int a = 0; a < axes_periodic; ++a) dr0[a] -= L[a] * std::round(dr0[a] / L[a]);
  const LD sigma = s.cfg.d;
  Found best;
  int K[3] = {0, 0, 0};
  for (int a = 0; a < axes_periodic; ++a)
    K[a] = 1 + static_cast<int>(std::ceil((std::abs(dv[a]) * horizon + sigma) / L[a]));
  for (int kx = -K[0]; kx <= K[0]; ++kx)
    for (int ky = -K[1]; ky <= K[1]; ++ky)
      for (int kz = -K[2]; kz <= K[2]; ++kz) {
        const LD dr[3] = {dr0[0] + kx * L[0], dr0[1] + ky * L[1], dr0[2] + kz * L[2]};
        const LD a = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
        const LD b = dr[0] * dv[0] + dr[1] * dv[1] + dr[2] * dv[2];
        const LD c = dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2] - sigma * sigma;
        if (b >= 0 || a == 0) continue;
        const LD disc = b * b - a * c;
        if (disc < 0) continue;
        LD t = (-b - std::sqrt(disc)) / a;
        if (c <= 0) t = 0;  // overlapping by round-off and approaching: now
        if (t < best.t) best = {std::max(t, LD(0)), std::sqrt(disc) / sigma};
      }
  return best;
}

struct Identity {
  int i = -1, j = -1;  // j = -1: the floor
  bool operator==(const Identity& o) const {
    return (i == o.i && j == o.j) || (j >= 0 && i == o.j && j == o.i);
  }
};

std::string describe(const Identity& id) {
  std::ostringstream s;
  if (id.j < 0)
    s << "floor(" << id.i << ")";
  else
    s << "pair(" << id.i << "," << id.j << ")";
  return s.str();
}

// Random non-overlapping state with some particles near the floor and some near contact.
std::vector<Particle> random_state(const Scene& s, int N, core::Rng& rng) {
  const auto& c = s.cfg;
  const double R = c.d / 2;
  const core::Floor floor(c.floor_A, c.floor_omega, c.floor_phase, R, c.g);
  const double zmax = s.box ? c.box.z : 5.0;
  const auto overlaps = [&](const std::vector<Particle>& p, const Vec3& r) {
    for (const auto& q : p) {
      Vec3 dr = r - q.r;
      dr.x -= c.box.x * std::round(dr.x / c.box.x);
      dr.y -= c.box.y * std::round(dr.y / c.box.y);
      if (s.box) dr.z -= c.box.z * std::round(dr.z / c.box.z);
      if (core::norm(dr) <= c.d * (1 + 1e-12)) return true;
    }
    return false;
  };
  const auto inside = [&](const Vec3& r) {
    if (s.box) return true;
    return r.z - R - floor.z(0) > 0 && r.z < zmax;
  };
  std::vector<Particle> p;
  for (int attempts = 0; static_cast<int>(p.size()) < N && attempts < 100000; ++attempts) {
    Vec3 r;
    const double u = rng.uniform();
    if (u < 0.3 && !p.empty()) {  // near contact with an earlier particle
      const auto& q = p[static_cast<std::size_t>(rng.uniform() * static_cast<double>(p.size()))];
      Vec3 n{rng.normal(), rng.normal(), rng.normal()};
      n = (1 / core::norm(n)) * n;
      r = q.r + (c.d * (1 + std::pow(10.0, -9 + 6 * rng.uniform()))) * n;
    } else if (u < 0.55 && !s.box) {  // just above the floor
      r = {c.box.x * rng.uniform(), c.box.y * rng.uniform(),
           R + floor.z(0) + std::pow(10.0, -8 + 6 * rng.uniform())};
    } else {
      r = {
          c.box.x * rng.uniform(), c.box.y * rng.uniform(),
          s.box ? c.box.z * rng.uniform() : R + c.floor_A + (zmax - R - c.floor_A) * rng.uniform()};
    }
    r.x -= c.box.x * std::floor(r.x / c.box.x);
    r.y -= c.box.y * std::floor(r.y / c.box.y);
    if (s.box) r.z -= c.box.z * std::floor(r.z / c.box.z);
    if (!inside(r) || overlaps(p, r)) continue;
    p.push_back(make_particle(r, {rng.normal(), rng.normal(), rng.normal()}));
  }
  return p;
}

struct OracleStats {
  long events = 0, pair = 0, floor = 0, skipped = 0;
};

// Compares `events` consecutive physical events of one random state with the brute force.
void check_state(const Scene& s, std::uint64_t seed, int N, int events, OracleStats& stats) {
  core::Rng rng(seed, core::RngStream::test);
  auto particles = random_state(s, N, rng);
  ASSERT_EQ(static_cast<int>(particles.size()), N) << "could not place the particles";
  Engine e(s.cfg, particles);
  e.predict_all(core::kNever);
  e.schedule_caller(1e300);
  for (int k = 0; k < events; ++k) {
    const double t0 = e.now();
    std::vector<Vec3> r(N), v(N);
    for (int i = 0; i < N; ++i) {
      r[i] = e.position_at(i, t0);
      v[i] = e.velocity_at(i, t0);
    }
    // The engine's next physical event.
    int slot = -1;
    core::Event ev;
    for (int guard = 0;; ++guard) {
      ASSERT_LT(guard, 1000000) << "no physical event";
      slot = e.top();
      ASSERT_LT(slot, N) << "the caller's slot came first";
      ev = e.event(slot);
      const bool stale =
          ev.kind == core::EventKind::pair && e.particle(ev.partner).counter != ev.partner_counter;
      if (ev.kind == core::EventKind::cell || stale) {
        ++stats.skipped;
        ASSERT_EQ(e.step(), slot);
        continue;
      }
      break;
    }
    ASSERT_TRUE(ev.kind == core::EventKind::pair || ev.kind == core::EventKind::floor)
        << "seed " << seed << ": event kind " << core::event_kind_name(ev.kind);
    const Identity engine_id{slot, ev.kind == core::EventKind::pair ? ev.partner : -1};
    const LD t_engine = LD(ev.t) - t0;

    // Brute force: all pairs, then the floor for every particle up to the best time so far.
    Found best;
    Identity best_id;
    std::vector<Found> floor_found(N);
    Found engine_found;
    for (int i = 0; i < N && s.cfg.pairs; ++i)
      for (int j = i + 1; j < N; ++j) {
        const Found f = brute_pair(s, r[i], v[i], r[j], v[j], t_engine + 1e-6L);
        if (Identity{i, j} == engine_id) engine_found = f;
        if (f.t < best.t) {
          best = f;
          best_id = {i, j};
        }
      }
    if (s.cfg.has_floor) {
      for (int i = 0; i < N; ++i) {
        const LD horizon = std::min(best.t, t_engine + 1e-6L);
        const Found f = brute_floor(s.cfg, t0, r[i], v[i], horizon);
        if (Identity{i, -1} == engine_id) engine_found = f;
        if (f.t < best.t) {
          best = f;
          best_id = {i, -1};
        }
      }
    }
    const auto tol = [&](const Found& f) {
      return 1e-9L + (best_id.j < 0 ? 2e-12L : 1e-13L) / f.speed;
    };
    ASSERT_TRUE(std::isfinite(static_cast<double>(best.t)))
        << "seed " << seed << " event " << k << ": brute force found no event, engine "
        << describe(engine_id) << " at +" << static_cast<double>(t_engine);
    if (std::abs(t_engine - best.t) > tol(best)) {
      for (int i = 0; i < N; ++i)
        std::printf("  %d: r = (%.17g, %.17g, %.17g) v = (%.17g, %.17g, %.17g)\n", i, r[i].x,
                    r[i].y, r[i].z, v[i].x, v[i].y, v[i].z);
      std::printf("  engine's pair by brute force: +%.17g\n", static_cast<double>(engine_found.t));
    }
    ASSERT_LE(std::abs(t_engine - best.t), tol(best))
        << "seed " << seed << " event " << k << " (t0 = " << t0 << "): engine "
        << describe(engine_id) << " at +" << static_cast<double>(t_engine) << ", brute force "
        << describe(best_id) << " at +" << static_cast<double>(best.t);
    ASSERT_LE(std::abs(engine_found.t - best.t), tol(best))
        << "seed " << seed << " event " << k << ": engine " << describe(engine_id)
        << ", brute force " << describe(best_id) << " (the engine's pair at +"
        << static_cast<double>(engine_found.t) << ", the best at +" << static_cast<double>(best.t)
        << ")";
    ++stats.events;
    ++(engine_id.j < 0 ? stats.floor : stats.pair);
    ASSERT_EQ(e.step(), slot);
  }
}

TEST(Oracle, LeidenfrostNextEventEqualsBruteForce) {
  OracleStats stats;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    core::Rng rng(seed, core::RngStream::placement);
    const double l = 3 + 1.2 * rng.uniform();  // 3 or 4 cells per side
    const int N = 3 + static_cast<int>(rng.uniform() * 22);
    // Gamma = A omega^2 / g = 0.1 * 30^2 = 90 (the paper's value); random phase.
    Scene s{floor_config(l, 0.1, 30, 2 * M_PI * rng.uniform()), false};
    SCOPED_TRACE("seed " + std::to_string(seed) + ", l = " + std::to_string(l) +
                 ", N = " + std::to_string(N));
    check_state(s, seed, N, 60, stats);
    if (HasFatalFailure()) return;
  }
  std::printf("oracle leidenfrost: %ld events compared (%ld pair, %ld floor), %ld skipped\n",
              stats.events, stats.pair, stats.floor, stats.skipped);
  EXPECT_GT(stats.floor, 300);
  EXPECT_GT(stats.pair, 300);
}

TEST(Oracle, BoxNextEventEqualsBruteForce) {
  OracleStats stats;
  for (std::uint64_t seed = 101; seed <= 160; ++seed) {
    core::Rng rng(seed, core::RngStream::placement);
    const double L = 3 + 1.2 * rng.uniform();
    const int N = 3 + static_cast<int>(rng.uniform() * (L < 3.5 ? 10 : 17));
    Scene s{box_config(L, 0.8), true};
    SCOPED_TRACE("seed " + std::to_string(seed) + ", L = " + std::to_string(L) +
                 ", N = " + std::to_string(N));
    check_state(s, seed, N, 60, stats);
    if (HasFatalFailure()) return;
  }
  std::printf("oracle box: %ld events compared, %ld skipped\n", stats.events, stats.skipped);
  EXPECT_GT(stats.pair, 1000);
}

// Long event sequences in larger states, so that the engine's bookkeeping between full
// predictions is exercised: pair entries kept across cell crossings (only the new face
// searched), stale entries dropped from the front of a list that had been full, interior and
// edge cells. 5-6 cells per side, tens of particles, thousands of events per state.
TEST(Oracle, LongSequencesEqualBruteForce) {
  OracleStats stats;
  const int events = kSanitized ? 300 : 1000;
  for (std::uint64_t seed = 301; seed <= 306; ++seed) {
    core::Rng rng(seed, core::RngStream::placement);
    const bool box = seed % 2 == 1;
    const double L = 5 + 1.5 * rng.uniform();
    const int N = box ? 40 : 30;
    Scene s = box ? Scene{box_config(L, 0.8), true}
                  : Scene{floor_config(L, 0.1, 30, 2 * M_PI * rng.uniform()), false};
    SCOPED_TRACE("seed " + std::to_string(seed) + ", L = " + std::to_string(L) +
                 (box ? ", box" : ", floor"));
    check_state(s, seed, N, events, stats);
    if (HasFatalFailure()) return;
  }
  std::printf("oracle long sequences: %ld events compared (%ld pair, %ld floor), %ld skipped\n",
              stats.events, stats.pair, stats.floor, stats.skipped);
  EXPECT_GT(stats.pair, 3 * events);  // most events are pair collisions
}

// The ball scene (no pairs): the floor search alone against the brute force.
TEST(Oracle, BallFloorOnlyEqualsBruteForce) {
  OracleStats stats;
  for (std::uint64_t seed = 201; seed <= 230; ++seed) {
    core::Rng rng(seed, core::RngStream::placement);
    auto cfg = floor_config(4, 0.1, 30, 2 * M_PI * rng.uniform(), 0.9, 0.5 + 0.5 * rng.uniform());
    cfg.pairs = false;
    Scene s{cfg, false};
    check_state(s, seed, 5, 60, stats);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(stats.pair, 0);
  EXPECT_GT(stats.floor, 1000);
}

}  // namespace

namespace {

// The scenes of the beyond study against the brute force: a thermal floor (a plane at rest at
// z = 0 that re-emits each particle from the wall Maxwellian: the brute force's floor search
// with A = 0 shares nothing with the engine's plane root) and a wide base (l = 10 d, many
// cells per side, more particles).
TEST(Oracle, ThermalFloorAndWideBaseEqualBruteForce) {
  OracleStats stats;
  const int events = kSanitized ? 300 : 1000;
  for (std::uint64_t seed = 401; seed <= 404; ++seed) {
    const bool wide = seed % 2 == 0;
    const double l = wide ? 10 : 4.5;
    auto cfg = floor_config(l, 0, 0, 0);
    cfg.floor_kind = core::FloorKind::thermal;
    cfg.floor_T = 2;
    cfg.seed = seed;
    Scene s{cfg, false};
    SCOPED_TRACE("seed " + std::to_string(seed) + ", l = " + std::to_string(l));
    check_state(s, seed, wide ? 80 : 20, events, stats);
    if (HasFatalFailure()) return;
  }
  std::printf("oracle thermal floor: %ld events compared (%ld pair, %ld floor), %ld skipped\n",
              stats.events, stats.pair, stats.floor, stats.skipped);
  EXPECT_GT(stats.floor, events / 10);  // 4 states of `events` each: both kinds well sampled
  EXPECT_GT(stats.pair, 2 * events);
}

}  // namespace
