// Collision operators (docs/PHYSICS.md section 3): the pair rule of core::collide_pair and, through
// the engine, the pair and floor rules with their bookkeeping (D, W, counts) and the TC model.
//
// Pair: v1' = v1 - (1+r)/2 (n.v12) n, v2' = v2 + (1+r)/2 (n.v12) n. Exact consequences checked
// to round-off (1e-13 relative): momentum conserved, kinetic energy lost (1 - r^2) mu v_n^2 / 2
// with mu = m/2, tangential velocities unchanged, normal relative velocity -r v_n after.
// Floor: v_z' = v_w - r_w (v_z - v_w), v_w = A omega cos(omega t + phase), lateral unchanged,
// W grows by m (v'^2 - v^2) / 2.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry.h"
#include "engine_test_util.h"

namespace {

using namespace enginetest;
using core::dot;
using core::norm2;

Vec3 random_vec(core::Rng& rng, double s = 1) {
  return {s * rng.normal(), s * rng.normal(), s * rng.normal()};
}

void expect_near_vec(const Vec3& a, const Vec3& b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

// The bounded contact time (the engine's prediction loop) gives the exact root whenever the root
// is below the bound, and kNever only when it is not: over random approaching and receding
// pairs, overlapping pairs and bounds from 1e-3 to 10 collision times.
TEST(PairContactTime, BoundedRootAgreesWithTheFullOne) {
  core::Rng rng(12, core::RngStream::test);
  long skipped = 0, kept = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vec3 dr = random_vec(rng, 1.5), dv = random_vec(rng);
    const double t = core::pair_contact_time(dr, dv, 1.0);
    if (std::isfinite(t) && t > 0) {  // the root: at contact, distance sigma = 1
      ASSERT_NEAR(core::norm2(dr + t * dv), 1.0, 1e-9) << k;
    }
    const double bound = std::isfinite(t) ? t * std::exp(rng.normal() * 3) : rng.uniform() * 5;
    const double tb = core::pair_contact_time_before(dr, dv, 1.0, bound);
    if (t < bound) {
      ASSERT_EQ(tb, t) << k;
      ++kept;
    } else {
      ASSERT_TRUE(tb == core::kNever || tb == t) << k;
      skipped += tb == core::kNever;
    }
  }
  EXPECT_GT(kept, 3000);
  EXPECT_GT(skipped, 10000);  // the cheap rejection does happen
  // head-on from distance 2 at closing speed 1: contact after exactly 1
  EXPECT_EQ(core::pair_contact_time({2, 0, 0}, {-1, 0, 0}, 1.0), 1.0);
}

TEST(CollidePair, MomentumEnergyAndTangentialVelocity) {
  core::Rng rng(11, core::RngStream::test);
  for (int k = 0; k < 10000; ++k) {
    Vec3 n = random_vec(rng);
    n = (1 / core::norm(n)) * n;
    const Vec3 v1 = random_vec(rng, 2), v2 = random_vec(rng, 2);
    const double r = k % 10 == 0 ? 1.0 : rng.uniform();
    const double m = 0.1 + 3 * rng.uniform();
    Vec3 a = v1, b = v2;
    double dv1n = 0;
    const double lost = core::collide_pair(a, b, n, r, m, dv1n);
    const double vn = dot(n, v1 - v2);
    const double scale = norm2(v1) + norm2(v2);
    // Momentum (equal masses): v1 + v2 unchanged.
    expect_near_vec(a + b, v1 + v2, 1e-13 * std::sqrt(scale), "momentum");
    // Energy: the kinetic energy lost equals (1 - r^2) mu v_n^2 / 2 with mu = m / 2 ...
    const double expected_loss = 0.5 * (1 - r * r) * (0.5 * m) * vn * vn;
    const double measured_loss = 0.5 * m * (norm2(v1) + norm2(v2) - norm2(a) - norm2(b));
    EXPECT_NEAR(measured_loss, expected_loss, 1e-13 * m * scale);
    // ... and the value returned (what D accumulates) is that loss.
    EXPECT_NEAR(lost, expected_loss, 1e-14 * m * scale);
    // Normal relative velocity reversed and scaled by r; dv1n the normal change of v1.
    EXPECT_NEAR(dot(n, a - b), -r * vn, 1e-13 * std::sqrt(scale));
    EXPECT_NEAR(dv1n, dot(n, a - v1), 1e-13 * std::sqrt(scale));
    // Tangential parts unchanged.
    expect_near_vec(a - dot(n, a) * n, v1 - dot(n, v1) * n, 1e-13 * std::sqrt(scale),
                    "tangential 1");
    expect_near_vec(b - dot(n, b) * n, v2 - dot(n, v2) * n, 1e-13 * std::sqrt(scale),
                    "tangential 2");
    if (HasFailure()) return;
  }
}

// Through the engine: an oblique pair collision in the box; D and the virial follow the rule.
TEST(EnginePairCollision, OperatorAndBookkeeping) {
  const double r = 0.7;
  std::vector<Particle> p = {make_particle({2, 2, 2}, {1.0, 0.3, -0.2}),
                             make_particle({3.5, 2.4, 2.1}, {-0.5, 0.1, 0.4})};
  Engine e(box_config(6, r), p);
  e.predict_all(core::kNever);
  e.schedule_caller(1e300);
  int guard = 0;
  while (e.counts().pair == 0 && guard++ < 1000) ASSERT_GE(e.step(), 0);
  ASSERT_EQ(e.counts().pair, 1);
  const double t = e.now();
  // Independent contact time: |dr + dv t| = 1.
  const Vec3 dr0 = p[0].r - p[1].r, dv = p[0].v - p[1].v;
  const double a = norm2(dv), b = dot(dr0, dv), c = norm2(dr0) - 1;
  const double t_exact = (-b - std::sqrt(b * b - a * c)) / a;
  EXPECT_NEAR(t, t_exact, 1e-13);
  Vec3 n = dr0 + t_exact * dv;
  n = (1 / core::norm(n)) * n;
  const double vn = dot(n, dv);
  const Vec3 v0 = e.velocity_at(0, t), v1 = e.velocity_at(1, t);
  expect_near_vec(v0, p[0].v - (0.5 * (1 + r) * vn) * n, 1e-13, "v1'");
  expect_near_vec(v1, p[1].v + (0.5 * (1 + r) * vn) * n, 1e-13, "v2'");
  EXPECT_NEAR(e.dissipated(), 0.25 * (1 - r * r) * vn * vn, 1e-14);
  // Virial r_12 . dp_1 = m (dv1n) sigma with dv1n = -(1+r)/2 v_n > 0.
  EXPECT_NEAR(e.virial(), -0.5 * (1 + r) * vn, 1e-13);
}

// TC model: a collision less than t_c after a particle's previous one is elastic.
// A hits B, which touches C (gap 1e-9): B hits C 1e-9 / v later, well inside t_c = 1e-5.
TEST(EnginePairCollision, TcModelMakesTheQuickSecondCollisionElastic) {
  const double r = 0.5, t_c = 1e-5;
  std::vector<Particle> p = {make_particle({1.0, 3, 3}, {1, 0, 0}),
                             make_particle({2.5, 3, 3}, {0, 0, 0}),
                             make_particle({3.5 + 1e-9, 3, 3}, {0, 0, 0})};
  Engine e(box_config(8, r, t_c), p);
  e.predict_all(core::kNever);
  e.schedule_caller(1e300);
  int guard = 0;
  while (e.counts().pair < 2 && guard++ < 1000) ASSERT_GE(e.step(), 0);
  ASSERT_EQ(e.counts().pair, 2);
  EXPECT_EQ(e.counts().elastic_tc, 1);
  // First collision (A-B, v_n = 1): loss (1 - r^2) / 4; B leaves with (1 + r) / 2 = 0.75.
  EXPECT_NEAR(e.dissipated(), 0.25 * (1 - r * r), 1e-15);
  // Second (B-C) elastic with equal masses: B stops, C takes 0.75.
  const double t = e.now();
  EXPECT_NEAR(e.velocity_at(0, t).x, 0.25, 1e-15);
  EXPECT_NEAR(e.velocity_at(1, t).x, 0.0, 1e-15);
  EXPECT_NEAR(e.velocity_at(2, t).x, 0.75, 1e-15);
  // Without TC the second collision dissipates too.
  Engine e2(box_config(8, r, 0), p);
  e2.predict_all(core::kNever);
  e2.schedule_caller(1e300);
  guard = 0;
  while (e2.counts().pair < 2 && guard++ < 1000) ASSERT_GE(e2.step(), 0);
  EXPECT_EQ(e2.counts().elastic_tc, 0);
  EXPECT_NEAR(e2.dissipated(), 0.25 * (1 - r * r) * (1 + 0.75 * 0.75), 1e-15);
}

// Floor rule on a moving floor (Gamma = 90) for many random drops, through the engine.
TEST(EngineFloorCollision, RuleAndWork) {
  core::Rng rng(5, core::RngStream::test);
  for (int k = 0; k < 2000; ++k) {
    const double r_wall = rng.uniform();
    auto cfg = floor_config(4, 0.1, 30, 2 * M_PI * rng.uniform(), 0.9, r_wall, 0, false);
    const Vec3 v0 = random_vec(rng);
    std::vector<Particle> p = {make_particle({2, 2, 0.6 + 2 * rng.uniform()}, v0)};
    Engine e(cfg, p);
    e.predict_all(core::kNever);
    e.schedule_caller(1e300);
    ASSERT_EQ(e.event(0).kind, core::EventKind::floor);
    const double t = e.event(0).t;
    const Vec3 before = e.velocity_at(0, t);
    ASSERT_EQ(e.step(), 0);
    ASSERT_EQ(e.now(), t);
    const Vec3 after = e.velocity_at(0, t);
    const double vw = 0.1 * 30 * std::cos(30 * t + cfg.floor_phase);
    ASSERT_LT(before.z, vw) << "a floor contact must be approaching";
    EXPECT_NEAR(after.z, vw - r_wall * (before.z - vw), 1e-12);
    EXPECT_EQ(after.x, before.x);
    EXPECT_EQ(after.y, before.y);
    EXPECT_NEAR(e.floor_work(), 0.5 * (after.z * after.z - before.z * before.z), 1e-12);
    // At contact the sphere's bottom is on the floor.
    EXPECT_NEAR(e.position_at(0, t).z - 0.5, 0.1 * std::sin(30 * t + cfg.floor_phase), 1e-11);
    EXPECT_EQ(e.counts().floor, 1);
    if (HasFailure()) return;
  }
}

// TC at the floor: on a static floor with r_wall = 0.5, a drop from 1e-11 lands at 4.5e-6,
// leaves at 2.2e-6 and is back after 2 v / g = 4.5e-6 < t_c = 1e-5: that bounce is elastic.
TEST(EngineFloorCollision, TcModelAtTheFloor) {
  auto cfg = floor_config(4, 0, 0, 0, 0.9, 0.5, 1e-5, false);
  std::vector<Particle> p = {make_particle({2, 2, 0.5 + 1e-11}, {0, 0, 0})};
  Engine e(cfg, p);
  e.predict_all(core::kNever);
  e.schedule_caller(1e300);
  const auto bounce = [&](Vec3& before, Vec3& after) {
    const double t = e.event(0).t;
    ASSERT_EQ(e.event(0).kind, core::EventKind::floor);
    before = e.velocity_at(0, t);
    ASSERT_EQ(e.step(), 0);
    after = e.velocity_at(0, t);
  };
  Vec3 b1, a1, b2, a2;
  bounce(b1, a1);
  const double t1 = e.now();
  EXPECT_EQ(a1.z, -0.5 * b1.z);  // inelastic: v' = -r_w v (v_w = 0)
  EXPECT_EQ(e.counts().elastic_tc, 0);
  const double w1 = e.floor_work();
  EXPECT_NEAR(w1, 0.5 * (a1.z * a1.z - b1.z * b1.z), 1e-20);
  bounce(b2, a2);
  ASSERT_LT(e.now() - t1, 1e-5);
  EXPECT_EQ(e.counts().floor, 2);
  EXPECT_EQ(e.counts().elastic_tc, 1);
  EXPECT_EQ(a2.z, -b2.z);  // elastic
  EXPECT_EQ(e.floor_work(), w1);
}

}  // namespace
