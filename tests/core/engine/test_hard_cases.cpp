// The numerical hard cases of docs/PHYSICS.md section 7, one test each (several for the floor).
#include <gtest/gtest.h>
#include <quadmath.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "brute_force.h"
#include "core/floor.h"
#include "core/rng.h"
#include "core/simulation.h"
#include "engine_test_util.h"
#include "run_params_util.h"

namespace {

using namespace enginetest;

constexpr double kR = 0.5;  // radius of the d = 1 spheres

// ---------------------------------------------------------------------------------------------
// 1. The floor catching a particle again shortly after a collision (Gamma = 90).
//
// Right after a floor contact the gap is 0 and opens at the relative speed u; near the floor's
// lowest point it accelerates upwards at A omega^2 = 90 g, so the gap closes again after about
// 2 u / (g + A omega^2): 2e-8 for u = 1e-6. Floor::contact_time must find that second contact
// (not lose it, not report the first one again) at the brute-force time (brute_force.h).
TEST(HardCaseFloor, CatchesAgainShortlyAfterACollisionGamma90) {
  const double A = 0.1, w = 30, t0 = 0.3;  // Gamma = A w^2 / g = 90
  int checked = 0;
  for (const double theta0 : {-M_PI / 2, -M_PI / 2 - 0.3, -M_PI / 2 + 0.3, -1.0, -2.5}) {
    const double phase = theta0 - w * t0;
    const core::Floor floor(A, w, phase, kR, 1);
    const auto cfg = floor_config(4, A, w, phase, 0.9, 0.9, 0, false);
    for (const double u : {1e-7, 1e-6, 1e-4, 1e-2, 0.1, 1.0}) {
      const double z0 = kR + floor.z(t0), vz = floor.v(t0) + u;
      const double t = floor.contact_time(t0, z0, vz, t0 + 2);
      const Found bf = brute_floor(cfg, t0, {0, 0, z0}, {0, 0, vz}, 2);
      ASSERT_TRUE(std::isfinite(static_cast<double>(bf.t)));
      ASSERT_GT(t, t0) << "the contact just made was reported again (u = " << u << ")";
      EXPECT_NEAR(t - t0, static_cast<double>(bf.t), 1e-9 + 2e-12 / static_cast<double>(bf.speed))
          << "theta0 = " << theta0 << ", u = " << u;
      if (theta0 == -M_PI / 2 && u <= 1e-2) {
        // The quick re-catch: within 2 u / (g + A w^2) (+1%) of the first contact. Below
        // u ~ sqrt(2 M tol) = 1.3e-5 (M = g + A w^2, tol = 1e-12 d the engine's gap tolerance)
        // the gap never opens beyond the tolerance and the engine keeps the particle in contact
        // for up to sqrt(2 tol / M) = 1.5e-7 before the next contact, at most ~tol deep.
        const double M = 1 + A * w * w;
        EXPECT_LT(t - t0, 1.01 * std::max(2 * u / M, std::sqrt(2e-12 / M))) << "u = " << u;
        const double gap = z0 + vz * (t - t0) - 0.5 * (t - t0) * (t - t0) - kR - floor.z(t);
        EXPECT_GT(gap, -2e-12) << "u = " << u;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 30);
}

// The same through the engine: a particle launched off the floor at the bottom of its stroke
// is caught and thrown again and again; every floor event equals the brute force and the
// validation (no particle below the floor) holds at each.
TEST(HardCaseFloor, EngineFollowsRepeatedCatchesGamma90) {
  const double A = 0.1, w = 30;
  for (const double u : {1e-6, 1e-3, 0.05}) {
    const double phase = -M_PI / 2;  // the floor at its lowest point at t = 0
    auto cfg = floor_config(4, A, w, phase, 0.9, 0.9, 0, false);
    const core::Floor floor(A, w, phase, kR, 1);
    Engine e(cfg, {make_particle({2, 2, kR + floor.z(0)}, {0, 0, floor.v(0) + u})});
    e.set_validation(true);
    e.predict_all(core::kNever);
    e.schedule_caller(1e300);
    for (int k = 0; k < 200; ++k) {
      const double t0 = e.now();
      const Found bf = brute_floor(cfg, t0, e.position_at(0, t0), e.velocity_at(0, t0), 10);
      ASSERT_EQ(e.event(0).kind, core::EventKind::floor);
      ASSERT_NEAR(e.event(0).t - t0, static_cast<double>(bf.t),
                  1e-9 + 2e-12 / static_cast<double>(bf.speed))
          << "u = " << u << ", event " << k;
      ASSERT_NO_THROW(e.step());
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 2. Grazing floor contacts: constructed cases with known roots.
TEST(HardCaseFloor, StaticFloorExactRoots) {
  const core::Floor floor(0, 0, 0, kR, 1);
  for (const double h : {1e-9, 1e-3, 0.5, 3.0})
    for (const double v : {-2.0, -1e-3, 0.0, 1e-3, 2.0}) {
      const double t = floor.contact_time(1.0, kR + h, v, 100);
      const double exact = (v + std::sqrt(v * v + 2 * h)) / 1.0;
      EXPECT_NEAR(t - 1.0, exact, 1e-12 + 1e-12 / std::sqrt(v * v + 2 * h)) << h << " " << v;
    }
  // Touching and approaching: the contact is now.
  EXPECT_EQ(floor.contact_time(2.0, kR, -0.1, 10), 2.0);
}

// A tangential touch at t* where the floor decelerates faster than gravity (top of the stroke,
// f'' = -g + A w^2 = 89 > 0): the gap f has a minimum delta at t*. delta = 1e-9 and 1e-11 are
// misses (not contacts: the engine's gap tolerance is 1e-12 d); delta = -1e-11 and -1e-9 are
// two close roots (a double root split by delta) and the contact is the first; delta = 0 and
// 1e-13 (below the tolerance) are tangential touches: a contact there, if reported, is within
// sqrt(2 * 1e-12 / 89) = 1.5e-7 of t* at a relative speed below 89 * 1.5e-7 (harmless).
TEST(HardCaseFloor, GrazingTouchesAndDoubleRoots) {
  const double A = 0.1, w = 30, t_star = 0.4;
  const double phase = M_PI / 2 - w * t_star;
  const core::Floor floor(A, w, phase, kR, 1);
  const auto cfg = floor_config(4, A, w, phase, 0.9, 0.9, 0, false);
  const double tau = 0.02, t0 = t_star - tau;
  for (const double delta : {1e-9, 1e-11, 1e-13, 0.0, -1e-11, -1e-9}) {
    // The parabola with its apex at (t*, R + A + delta): the floor is at A there, at rest.
    const double z0 = kR + A + delta - 0.5 * tau * tau, vz = tau;
    const double t = floor.contact_time(t0, z0, vz, t_star + tau);
    ASSERT_FALSE(std::isnan(t));
    if (delta > 1e-12) {
      EXPECT_EQ(t, core::kNever) << "a miss by " << delta << " reported as a contact";
    } else if (delta < -1e-12) {
      const Found bf = brute_floor(cfg, t0, {0, 0, z0}, {0, 0, vz}, 2 * tau);
      const double first_root_approx = t_star - std::sqrt(2 * -delta / (A * w * w - 1));
      EXPECT_NEAR(static_cast<double>(bf.t) + t0, first_root_approx,
                  1e-3 * (t_star - first_root_approx));
      EXPECT_NEAR(t - t0, static_cast<double>(bf.t), 1e-9 + 2e-12 / static_cast<double>(bf.speed))
          << "delta = " << delta;
    } else if (std::isfinite(t)) {
      EXPECT_NEAR(t, t_star, 2e-7) << "delta = " << delta;
      const double rel_speed = vz - (t - t0) - floor.v(t);
      EXPECT_LE(rel_speed, 0);
      EXPECT_GT(rel_speed, -89 * 2e-7);
    }
  }
  // A double root at t0 itself: at rest on the floor at the top of its stroke (f = f' = 0,
  // f'' > 0): the floor falls away faster than gravity, so this is no contact; the next one is
  // the brute force's, after the floor came back up.
  const double z0 = kR + floor.z(t_star), vz = floor.v(t_star);
  const double t = floor.contact_time(t_star, z0, vz, t_star + 2);
  const Found bf = brute_floor(cfg, t_star, {0, 0, z0}, {0, 0, vz}, 2);
  ASSERT_TRUE(std::isfinite(static_cast<double>(bf.t)));
  EXPECT_GT(t - t_star, 0.01);
  EXPECT_NEAR(t - t_star, static_cast<double>(bf.t), 1e-9 + 2e-12 / static_cast<double>(bf.speed));
}

// A ball-scene run on a vibrating floor with validation on at every event. Gamma = 90 with the
// drive of S_{1/16} (d = 1/16, A = 0.1/16, omega = 30 * 4, t_c = 1e-5/16) and r_wall = 0.7:
// the balls stay low, and many end up riding the floor, caught again and again within t_c
// (measured: ~5e4 floor events in 100 time units for 100 balls, most of them TC-elastic).
TEST(HardCaseFloor, BallSceneOnVibratingFloorValidated) {
  const double d = 1.0 / 16, A = 0.1 / 16, w = 120;
  auto p = ball_params(100, d, 2, A, w, 0.7, 1e-5 / 16, 3);
  p.run.t_meas = kSanitized ? 30 : 100;
  core::Simulation sim(p, "{}", true);
  ASSERT_NO_THROW(ASSERT_TRUE(sim.run({})));
  const auto& c = sim.engine().counts();
  std::printf("ball on vibrating floor: %lld floor events, %lld TC-elastic\n",
              static_cast<long long>(c.floor), static_cast<long long>(c.elastic_tc));
  EXPECT_GT(c.floor, 10000);
  EXPECT_EQ(c.pair, 0);
  EXPECT_LT(sim.energy_balance_error(), 1e-9);
  const auto& snap = sim.record().snapshots.back();
  const double zw = A * std::sin(w * sim.record().t_end);
  for (int i = 0; i < 100; ++i) EXPECT_GE(snap.position[3 * i + 2] - d / 2 - zw, -1e-10 * d);
}

// Riding: balls that ride the vibrating floor (caught again within t_c after every bounce) are
// never held inside it beyond the contact search's tolerance. After a bounce the search steps
// at least sqrt(2 tol / M) (floor.h), so a re-contact sooner than that is found one step late,
// at a gap no lower than -tol = -1e-12 d; the validation pass allows 1e-10 d. Checked at every
// floor contact and, for one stretch, at every 1e-5 time units for every ball.
TEST(HardCaseFloor, RidingBallsStayAboveTheFloorToTheSearchTolerance) {
  const double d = 1.0 / 16, A = 0.1 / 16, w = 120;
  auto c = floor_config(2, A, w, 0, 0.7, 0.7, 1e-5 / 16, false);
  c.d = d;
  c.mass = d * d * d;
  std::vector<Particle> p;
  core::Rng rng(3, core::RngStream::test);
  for (int i = 0; i < 100; ++i)
    p.push_back(
        make_particle({2 * rng.uniform(), 2 * rng.uniform(), d / 2 + A + 0.05 * rng.uniform()},
                      {0, 0, 0.1 * rng.normal()}));
  Engine e(c, p);
  e.predict_all(1);
  double worst_contact = 0, worst_sample = 0;
  const auto gap = [&](int i) {
    return (e.position_at(i, e.now()).z - d / 2 - e.floor().z(e.now())) / d;
  };
  const int ticks = 100;  // the balls settle into riding after some tens of time units
  for (int tick = 0; tick < ticks; ++tick) {
    if (tick == 80)
      for (int q = 1; q < 100000; q += kSanitized ? 10 : 1) {
        e.run_until(q * 1e-5);
        for (int i = 0; i < 100; ++i) worst_sample = std::min(worst_sample, gap(i));
      }
    e.schedule_caller(1);
    for (long floors = e.counts().floor;;) {
      const int id = e.step();
      if (id < 0) break;
      if (e.counts().floor > floors) {
        floors = e.counts().floor;
        worst_contact = std::min(worst_contact, gap(id));
      }
    }
    e.run_until(1);
    e.synchronise(1);
    e.rebase(1, tick + 1.0);
    e.predict_all(1);
  }
  std::printf(
      "riding: %lld floor contacts (%lld TC-elastic), lowest gap %.3g d at a contact, "
      "%.3g d at the samples\n",
      static_cast<long long>(e.counts().floor), static_cast<long long>(e.counts().elastic_tc),
      worst_contact, worst_sample);
  EXPECT_GT(e.counts().elastic_tc, 5000);  // they do ride
  EXPECT_GE(worst_contact, -1e-12);
  EXPECT_GE(worst_sample, -1e-12);
}

// ---------------------------------------------------------------------------------------------
// 3. Zeno: particles coming to rest on a static inelastic floor (A = 0, r_wall = 0.5). Without
// bound the bounces would accumulate before a finite time; the TC model makes the bounces
// elastic once they come closer than t_c = 1e-4 (then at most g t_c / 2 = 5e-5 in speed, 1e-9
// high). Time must reach the end; no particle below the floor at any event (validation on).
TEST(HardCaseZeno, StaticInelasticFloorTimeAdvances) {
  auto p = ball_params(4, 1, 5, 0, 0, 0.5, 1e-4, 5);
  p.run.t_meas = 20;
  core::Simulation sim(p, "{}", true);
  ASSERT_NO_THROW(ASSERT_TRUE(sim.run({})));
  EXPECT_EQ(sim.record().t_end, 20.0);
  const auto& c = sim.engine().counts();
  std::printf("Zeno: %lld floor events, %lld elastic by TC\n", static_cast<long long>(c.floor),
              static_cast<long long>(c.elastic_tc));
  EXPECT_GT(c.elastic_tc, 1000);  // the TC model was needed
  const auto& snap = sim.record().snapshots.back();
  for (int i = 0; i < 4; ++i) {
    const double gap = snap.position[3 * i + 2] - kR;
    EXPECT_GE(gap, -1e-10);
    EXPECT_LT(gap, 2e-9);  // at rest: bouncing at most (g t_c)^2 / 8 high
    EXPECT_LT(std::abs(snap.velocity[3 * i + 2]), 1.01 * 1e-4);
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Inelastic collapse of particles in a line (box scene, no gravity, L = 30 so that the line
// meets no periodic image). McNamara & Young, Phys. Fluids A 4, 496 (1992): three particles in
// one dimension collapse (infinitely many collisions in finite time) for r < 7 - 4 sqrt(3) =
// 0.0718. With r = 0.05 and no TC the collision times accumulate at a point: successive
// collisions come closer than 1e-12 (measured: 45 collisions for 3 particles, 786 for 4, the
// shortest intervals exactly 0). In double precision the sequence ends once the relative
// velocities reach round-off, so time does not stall forever; the test shows the accumulation
// and that the engine survives it (no NaN, no overlap: validation on). Above the threshold
// (r = 0.1) three particles collide 6 times with no interval below 1e-3. With the TC model
// (t_c = 1e-5) the collapse is cut short: a handful of collisions, some elastic, no interval
// below 1e-9, and the run reaches its end.
struct LineRun {
  long pairs = 0, elastic = 0;
  double min_interval = INFINITY, t_end = 0;
};

LineRun run_line(int n, double r, double t_c) {
  std::vector<Particle> p;
  const double x[4] = {2.0, 3.6, 5.3, 7.1}, v[4] = {1.0, 0.1, -0.8, -1.1};
  for (int i = 0; i < n; ++i) p.push_back(make_particle({x[i], 5, 5}, {v[i], 0, 0}));
  Engine e(box_config(30, r, t_c), p);
  e.set_validation(true);
  e.predict_all(1);
  LineRun out;
  double t_last = -INFINITY;
  long pairs = 0;
  // The tick loop of Simulation, and every event of the first tick stepped by hand.
  for (long tick = 0; tick < 50; ++tick) {
    e.schedule_caller(1);
    while (e.step() >= 0) {
      if (e.counts().pair > pairs) {
        pairs = e.counts().pair;
        out.min_interval = std::min(out.min_interval, static_cast<double>(tick) + e.now() - t_last);
        t_last = static_cast<double>(tick) + e.now();
      }
      if (pairs > 1000000) return out;
    }
    e.run_until(1);
    e.synchronise(1);
    e.rebase(1, static_cast<double>(tick + 1));
    e.predict_all(1);
    out.t_end = static_cast<double>(tick + 1);
  }
  for (int i = 0; i < n; ++i) {
    const Vec3 vi = e.velocity_at(i, e.now());
    EXPECT_TRUE(std::isfinite(vi.x) && vi.y == 0 && vi.z == 0);
  }
  out.pairs = e.counts().pair;
  out.elastic = e.counts().elastic_tc;
  return out;
}

TEST(HardCaseCollapse, WithoutTcCollisionsAccumulateWithTcTheRunEnds) {
  for (const int n : {3, 4}) {
    SCOPED_TRACE(n);
    LineRun no_tc, tc;
    ASSERT_NO_THROW(no_tc = run_line(n, 0.05, 0));
    ASSERT_NO_THROW(tc = run_line(n, 0.05, 1e-5));
    std::printf(
        "collapse n = %d: without TC %ld collisions, shortest interval %.3g; with TC %ld "
        "collisions (%ld elastic), shortest %.3g\n",
        n, no_tc.pairs, no_tc.min_interval, tc.pairs, tc.elastic, tc.min_interval);
    EXPECT_EQ(no_tc.t_end, 50);
    EXPECT_GE(no_tc.pairs, 40);
    EXPECT_LT(no_tc.min_interval, 1e-12);
    EXPECT_EQ(tc.t_end, 50);
    EXPECT_GE(tc.elastic, 1);
    EXPECT_LE(tc.pairs, 50);
    EXPECT_GT(tc.min_interval, 1e-9);
  }
  // Above the three-particle threshold: no collapse.
  const auto above = run_line(3, 0.1, 0);
  EXPECT_LE(above.pairs, 10);
  EXPECT_GT(above.min_interval, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// 5. Pairs touching or overlapping by round-off: no NaN, no trapped pair, no missed collision.
// Round-off rule (geometry.h, after Bannerman et al. 2014): an overlapping pair that
// approaches collides now, one that recedes has no event.
struct PairOutcome {
  double t_first = INFINITY;   // time of the first 0-1 collision
  double t_second = INFINITY;  // time of the second 0-1 collision
  long pairs = 0;
  bool finite = true;
};

PairOutcome run_pair(const EngineConfig& cfg, Vec3 r0, Vec3 v0, Vec3 r1, Vec3 v1, double t_end) {
  Engine e(cfg, {make_particle(r0, v0), make_particle(r1, v1)});
  e.set_validation(true);
  e.predict_all(core::kNever);
  e.schedule_caller(t_end);
  PairOutcome out;
  for (int k = 0; k < 100000; ++k) {
    const long before = e.counts().pair;
    if (e.step() < 0) break;
    if (e.counts().pair > before) {
      (out.pairs == 0 ? out.t_first : out.t_second) =
          std::min(out.pairs == 0 ? out.t_first : out.t_second, e.now());
      ++out.pairs;
    }
  }
  for (int i = 0; i < 2; ++i) {
    const Vec3 r = e.position_at(i, e.now()), v = e.velocity_at(i, e.now());
    out.finite = out.finite && std::isfinite(r.x + r.y + r.z + v.x + v.y + v.z);
  }
  EXPECT_EQ(e.validate_all(e.now()), "");
  return out;
}

TEST(HardCaseRoundOff, ConstructedTouchingPairs) {
  const double eps = 1e-15;
  for (const bool gravity : {false, true}) {
    SCOPED_TRACE(gravity ? "gravity, floor far below" : "box");
    EngineConfig cfg = gravity ? floor_config(6, 0, 0, 0, 1, 1, 0) : box_config(6, 1);
    if (gravity) cfg.z_top = 20;
    const Vec3 c{3, 3, gravity ? 12.0 : 3.0};
    const Vec3 ex{1, 0, 0};
    // Overlapping by 1e-15 d and approaching: collides at once, then never again (until the
    // periodic images meet, after (6 - 2) / 2 = 2 time units).
    auto o = run_pair(cfg, c, ex, c + (1 - eps) * ex, -1.0 * ex, 1.5);
    EXPECT_EQ(o.t_first, 0);
    EXPECT_EQ(o.pairs, 1) << "trapped: collided again at " << o.t_second;
    EXPECT_TRUE(o.finite);
    // Overlapping by 1e-15 d and receding: no collision at all.
    o = run_pair(cfg, c, -1.0 * ex, c + (1 - eps) * ex, ex, 1.5);
    EXPECT_EQ(o.pairs, 0);
    EXPECT_TRUE(o.finite);
    // Exactly touching, approaching obliquely: collides at once, once.
    const Vec3 n = (1 / std::sqrt(3.0)) * Vec3{1, 1, 1};
    o = run_pair(cfg, c, {0.3, 0.5, 0.2}, c + n, {-0.4, 0.1, -0.9}, 1.0);
    EXPECT_LT(o.t_first, 1e-14);  // |n| = 1 up to an ulp: at once, or a few ulps later
    EXPECT_EQ(o.pairs, 1);
    // Touching tangentially (n . v = 0): no collision, they part.
    o = run_pair(cfg, c, {0, 1, 0}, c + ex, {0, -1, 0}, 1.0);
    EXPECT_EQ(o.pairs, 0);
    EXPECT_TRUE(o.finite);
    // A gap of 1e-15 d closing at speed 2: the collision at 5e-16, once.
    o = run_pair(cfg, c, ex, c + (1 + eps) * ex, -1.0 * ex, 1.5);
    EXPECT_LT(o.t_first, 1e-14);
    EXPECT_EQ(o.pairs, 1);
  }
}

// Many pairs placed at distances d (1 + k 1e-16), |k| <= 8, in random orientations with random
// velocities: every approaching pair collides at once (t < 1e-12: gaps are at most 8e-16 d at
// relative speeds ~0.1; none missed), no receding one does,
// then none collides again (none trapped), no NaN, validation on throughout.
TEST(HardCaseRoundOff, RandomNearContactPairs) {
  core::Rng rng(21, core::RngStream::test);
  const int pairs = 64;  // on a 4 x 4 x 4 grid of spacing 4 d in a box of 16 d
  std::vector<Particle> p;
  std::vector<bool> approaching;
  for (int k = 0; k < pairs; ++k) {
    const Vec3 c{4.0 * (k % 4) + 1.5, 4.0 * ((k / 4) % 4) + 1.5, 4.0 * (k / 16) + 1.5};
    Vec3 n{rng.normal(), rng.normal(), rng.normal()};
    n = (1 / core::norm(n)) * n;
    const double dist = 1 + 1e-16 * std::round(16 * rng.uniform() - 8);
    const Vec3 v0{0.1 * rng.normal(), 0.1 * rng.normal(), 0.1 * rng.normal()};
    const Vec3 v1{0.1 * rng.normal(), 0.1 * rng.normal(), 0.1 * rng.normal()};
    p.push_back(make_particle(c, v0));
    p.push_back(make_particle(c + dist * n, v1));
    approaching.push_back(core::dot(p[2 * k].r - p[2 * k + 1].r, v0 - v1) < 0);
  }
  Engine e(box_config(16, 0.9), p);
  e.set_validation(true);
  e.predict_all(core::kNever);
  e.schedule_caller(1.0);  // before any pair can reach another (relative speeds ~0.3)
  ASSERT_NO_THROW(while (e.step() >= 0){});
  long n_approaching = 0;
  for (int k = 0; k < pairs; ++k) {
    const auto a = e.particle(2 * k);
    const auto b = e.particle(2 * k + 1);
    n_approaching += approaching[k];
    EXPECT_EQ(a.counter, approaching[k] ? 1u : 0u) << "pair " << k;
    EXPECT_EQ(b.counter, approaching[k] ? 1u : 0u) << "pair " << k;
    if (approaching[k]) {
      EXPECT_LT(a.t_last, 1e-12) << "pair " << k << " collided late";  // gap <= 8e-16 d
    }
    for (const auto* q : {&a, &b})
      EXPECT_TRUE(std::isfinite(q->r.x + q->r.y + q->r.z + q->v.x + q->v.y + q->v.z));
    const Vec3 ra = e.position_at(2 * k, 1.0), rb = e.position_at(2 * k + 1, 1.0);
    EXPECT_GT(core::norm(ra - rb), 1.0) << "pair " << k << " did not part";
  }
  EXPECT_EQ(e.counts().pair, n_approaching);
  EXPECT_GT(n_approaching, 10);
  EXPECT_LT(n_approaching, pairs - 10);
}

// A resting stack under gravity: two spheres on a static floor, one on top of the other,
// touching to 1e-15 d, at rest (r = r_wall = 0.5, TC t_c = 1e-5). The contacts persist at
// round-off distance; the TC model turns them into elastic chatter (measured ~2.4e6 events per
// time unit): time must advance, with no overlap and nobody below the floor (validation on).
TEST(HardCaseRoundOff, RestingStackOnTheFloor) {
  auto cfg = floor_config(3, 0, 0, 0, 0.5, 0.5, 1e-5);
  Engine e(cfg, {make_particle({1.5, 1.5, 0.5}, {0, 0, 0}),
                 make_particle({1.5, 1.5, 1.5 - 1e-15}, {0, 0, 0})});
  e.set_validation(true);
  const double dt = 0.05;
  e.predict_all(dt);
  long ticks = 0;
  ASSERT_NO_THROW(run_ticks(e, kSanitized ? 2 : 10, dt, [&](double) {
    ++ticks;
    return e.counts().total() < 10000000;
  }));
  std::printf("resting stack: %lld events in %.2f time units (%lld pair, %lld floor)\n",
              static_cast<long long>(e.counts().total()), static_cast<double>(ticks) * dt,
              static_cast<long long>(e.counts().pair), static_cast<long long>(e.counts().floor));
  EXPECT_EQ(ticks, kSanitized ? 2 : 10);
  EXPECT_EQ(e.validate_all(0), "");
  EXPECT_GT(e.counts().pair, 100);               // the contact was exercised
  EXPECT_LT(e.position_at(1, 0).z, 1.5 + 1e-6);  // still resting
}

}  // namespace
