// docs/PHYSICS.md section 7: long runs (t ~ 1e5, omega ~ 170) keep the floor phase and the
// positions at full precision. References in __float128 (libquadmath, 113-bit mantissa),
// independent of the engine's long double phase reduction.
//
// omega = 30 * sqrt(32) = 169.7 is the drive of S_{1/32} (docs/PHYSICS.md section 2). In double,
// omega t at t = 1e5 is 1.7e7 with an ulp of 3.7e-9 rad; the floor reduces omega t_epoch + phase in
// long double (ulp 1.8e-12 rad there, plus 2 pi rounded to 64 bits times 2.7e6 periods,
// ~6e-13 rad), so z_w must agree with the quad reference to a few 1e-12 A: we require 1e-11 A,
// and check that the naive double evaluation A sin(omega (t_epoch + t) + phase) misses it.
#include <gtest/gtest.h>
#include <quadmath.h>

#include <cmath>
#include <cstdio>

#include "core/floor.h"
#include "core/simulation.h"
#include "run_params_util.h"

namespace {

using Q = __float128;

double z_reference(double A, double omega, double phase, double t_epoch, double t_local) {
  const Q t = static_cast<Q>(t_epoch) + static_cast<Q>(t_local);  // exact
  return static_cast<double>(static_cast<Q>(A) * sinq(static_cast<Q>(omega) * t + phase));
}

TEST(HardCaseLongRun, FloorPhaseAtT1e5Omega170) {
  const double A = 0.1, omega = 30 * std::sqrt(32.0), phase = 0.3;
  core::Floor floor(A, omega, phase, 0.5, 1);
  double worst = 0, worst_naive = 0;
  for (int k = 0; k < 200; ++k) {
    const double t_epoch = 1e5 + 13.0 * k;  // ticks: whole time units near 1e5
    floor.set_epoch(t_epoch);
    for (int j = 0; j <= 20; ++j) {
      const double t_local = 0.05 * j + 1e-3 * k / 200.0;
      const double ref = z_reference(A, omega, phase, t_epoch, t_local);
      worst = std::max(worst, std::abs(floor.z(t_local) - ref));
      worst_naive =
          std::max(worst_naive, std::abs(A * std::sin(omega * (t_epoch + t_local) + phase) - ref));
    }
  }
  std::printf(
      "floor phase at t ~ 1e5, omega = %.4f: max |z_w - reference| = %.3g A (naive double "
      "%.3g A)\n",
      omega, worst / A, worst_naive / A);
  EXPECT_LT(worst, 1e-11 * A);
  EXPECT_GT(worst_naive, 1e-11 * A);  // the check can tell a naive implementation apart
}

// Through the whole schedule: a ball-scene run (d = 1/32, the S_{1/32} drive, Gamma = 90) to
// t = 1e5 (2e4 under sanitizers), validated at every event; the recorded floor height at
// every series sample equals the quad reference at that sample's time.
TEST(HardCaseLongRun, BallRunToT1e5KeepsTheFloorPhase) {
  const double d = 1.0 / 32, A = 0.1 * d, omega = 30 * std::sqrt(32.0);
  auto p = enginetest::ball_params(4, d, 0.25, A, omega, 0.9, 1e-5 * d, 9);
  p.system.floor.phase = 0.3;
  p.run.t_meas = enginetest::kSanitized ? 2e4 : 1e5;
  p.run.dt_ts = 1.3;
  core::Simulation sim(p, "{}", true);
  ASSERT_NO_THROW(ASSERT_TRUE(sim.run({})));
  const auto& s = sim.record().series;
  ASSERT_GT(s.time.size(), 10000u);
  double worst = 0;
  for (std::size_t k = 0; k < s.time.size(); ++k)
    worst = std::max(worst, std::abs(s.floor_z[k] - z_reference(A, omega, 0.3, s.time[k], 0)));
  std::printf("ball run to t = %.0f: %lld floor events, max |floor_z - reference| = %.3g A\n",
              s.time.back(), static_cast<long long>(sim.engine().counts().floor), worst / A);
  EXPECT_LT(worst, 1e-11 * A);
  EXPECT_GT(sim.engine().counts().floor, 10000);
  EXPECT_LT(sim.energy_balance_error(), 1e-9);
}

// Positions: elastic balls on a static floor (r_wall = 1) move exactly periodically in z and
// uniformly in x, y. Their state at ten times up to t = 1e5 (about 2.5e4 bounces) against the
// closed form in quad precision. A per-bounce timing error of one ulp of t ~ 1e5 (1.5e-11, an
// engine on global times) would add up to ~1e-7 over the run; we require 1e-9.
TEST(HardCaseLongRun, ElasticBouncingBallsAtT1e5) {
  const int n = 2;  // two, so that the zero lateral mean leaves them lateral velocities
  const double l = 5;
  auto p = enginetest::ball_params(n, 1, l, 0, 0, 1, 0, 4);
  p.run.t_meas = enginetest::kSanitized ? 2e4 : 1e5;
  p.run.dt_ts = 100;
  p.run.dt_snap = p.run.t_meas / 10;
  core::Simulation sim(p, "{}");
  const auto start = sim.engine().particles();
  ASSERT_TRUE(sim.run({}));
  ASSERT_EQ(sim.record().snapshots.size(), 11u);  // the initial state and ten more
  double worst_z = 0, worst_v = 0, worst_x = 0;
  long bounces = 0;
  for (int i = 0; i < n; ++i) {
    // Closed form: first impact at t1, then period T = 2 V / g with V the impact speed.
    const Q R = 0.5, zq = start[i].r.z, vq = start[i].v.z;
    const Q V = sqrtq(vq * vq + 2 * (zq - R));
    const Q t1 = vq + V, T = 2 * V;
    bounces += static_cast<long>((static_cast<Q>(sim.record().t_end) - t1) / T);
    ASSERT_NE(start[i].v.x, 0);
    for (const auto& snap : sim.record().snapshots) {
      const Q t = snap.time;
      Q tau = fmodq(t - t1, T);
      if (tau < 0) tau += T;  // before the first impact (t = 0): the flight that ends at t1
      worst_z = std::max(worst_z, std::abs(snap.position[3 * i + 2] -
                                           static_cast<double>(R + V * tau - tau * tau / 2)));
      worst_v =
          std::max(worst_v, std::abs(snap.velocity[3 * i + 2] - static_cast<double>(V - tau)));
      for (int a = 0; a < 2; ++a) {
        const double x0 = a == 0 ? start[i].r.x : start[i].r.y;
        const double vx = a == 0 ? start[i].v.x : start[i].v.y;
        Q x = fmodq(static_cast<Q>(x0) + static_cast<Q>(vx) * t, l);
        if (x < 0) x += l;
        worst_x = std::max(worst_x, std::abs(snap.position[3 * i + a] - static_cast<double>(x)));
      }
    }
  }
  std::printf(
      "elastic balls, %ld bounces to t = %.0f: max |z - exact| = %.3g, |v_z - exact| = "
      "%.3g, |x, y - exact| = %.3g\n",
      bounces, sim.record().t_end, worst_z, worst_v, worst_x);
  EXPECT_LT(worst_z, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_x, 1e-9);
}

}  // namespace
