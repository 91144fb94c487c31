// The flat-floor approximation (the speed-error study, core/floor.h): contacts with a
// plane fixed at z = 0 that moves particles with the drive's velocity. Exact free-fall contact
// times, the moving-wall rule and its at-rest fallback, and the energy balance of a Leidenfrost
// run, which must close as well as with the exact floor (the floor's work is still its work).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/engine.h"
#include "core/floor.h"
#include "core/simulation.h"
#include "run_params_util.h"

namespace {

TEST(FlatFloor, FreeFallContactTimeIsExact) {
  const double g = 2, radius = 0.5, A = 0.1, omega = 30;
  const core::Floor f(A, omega, 0, radius, g, true);
  EXPECT_TRUE(f.flat());
  // Dropped from rest at height h above contact: t = sqrt(2 h / g), whatever the drive does.
  for (double dh : {1e-6, 0.3, 2.0, 17.0}) {
    const double z0 = radius + dh, h = z0 - radius;  // h exactly as the floor sees it
    const double t = f.contact_time(1.5, z0, 0, 1e9);
    EXPECT_NEAR(t - 1.5, std::sqrt(2 * h / g), 1e-14 * (1 + std::sqrt(h)));
  }
  // Thrown up at v from contact height: back after 2 v / g (the later root).
  EXPECT_NEAR(f.contact_time(0, radius, 3, 1e9), 3.0, 1e-14);
  // Touching and falling: now. Beyond t_max: never.
  EXPECT_EQ(f.contact_time(4, radius, -1, 1e9), 4);
  EXPECT_EQ(f.contact_time(0, radius + 2, 0, 1.0), core::kNever);
  // The exact floor of the same drive meets the same sphere elsewhere (it moves).
  const core::Floor exact(A, omega, 0, radius, g);
  EXPECT_NE(exact.contact_time(0, radius + 0.3, 0, 1e9), f.contact_time(0, radius + 0.3, 0, 1e9));
  EXPECT_EQ(f.surface(0.123), 0);
  EXPECT_EQ(exact.surface(0.123), exact.z(0.123));
}

// One ball on the flat floor: each bounce leaves with v' = v_w - r (v - v_w) where that is
// upward, else -r v; the floor's work is the kinetic energy change.
TEST(FlatFloor, BounceRuleAndFloorWork) {
  core::EngineConfig c;
  c.pairs = false;
  c.has_floor = true;
  c.flat_floor = true;
  c.g = 1;
  c.r_wall = 0.8;
  c.floor_A = 0.1;
  c.floor_omega = 30;
  c.box = {5, 5, 0};
  core::Particle p;
  p.r = {1, 1, 2.0};
  core::Engine e(c, {p});
  e.predict_all(core::kNever);
  e.schedule_caller(1e9);
  int up = 0, rest = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = e.event(0).t;
    const double v_before = e.velocity_at(0, t).z, vw = e.floor().v(t);
    const double w_before = e.floor_work();
    ASSERT_EQ(e.step(), 0);
    EXPECT_NEAR(e.position_at(0, t).z, 0.5, 1e-10);  // the validation tolerance
    const double v_after = e.particle(0).v.z;
    const double rule = vw - 0.8 * (v_before - vw);
    if (rule > 0) {
      EXPECT_EQ(v_after, rule);
      ++up;
    } else {
      EXPECT_EQ(v_after, -0.8 * v_before);
      ++rest;
    }
    EXPECT_GT(v_after, 0);
    EXPECT_NEAR(e.floor_work() - w_before, 0.5 * (v_after * v_after - v_before * v_before), 1e-12);
  }
  std::printf("flat floor: %d bounces by the moving-wall rule, %d at rest\n", up, rest);
  EXPECT_GT(up, 0);
}

TEST(FlatFloor, LeidenfrostEnergyBalanceCloses) {
  auto p = enginetest::leidenfrost_params(150, 5, 0.9, 1e-5, 3);
  p.system.floor.flat = true;
  p.run.t_eq = 10;
  p.run.t_meas = enginetest::kSanitized ? 10 : 60;
  core::Simulation sim(p, "{}", true);  // validation on: no sphere below the plane
  ASSERT_TRUE(sim.run({}));
  const auto& s = sim.record().series;
  // The floor did work: several times the initial energy (twice in the short sanitized run).
  const double e0 = s.kinetic_energy[0] + s.potential_energy[0];
  EXPECT_GT(s.floor_work.back(), (enginetest::kSanitized ? 2 : 10) * e0);
  EXPECT_LT(sim.energy_balance_error(), 1e-9);
  // The column is lifted: its centre of mass stays well above the plane.
  EXPECT_GT(s.z_cm.back(), 1.0);
}

}  // namespace
