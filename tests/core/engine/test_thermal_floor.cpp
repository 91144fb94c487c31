// The thermal floor (docs/PHYSICS.md section 3): a plane at rest at z = 0 that re-emits every
// particle touching it from the flux-weighted Maxwellian of T_w, against exact kinetic theory.
//
// - Ballistic particles (pairs off, as in the ball scene) in gravity g above the floor, started
//   in the equilibrium of the wall (Maxwellian at T_w, barometric heights: exactly stationary).
//   Each re-emission carries v_z Rayleigh of scale sqrt(T_w) and v_x, v_y normal of variance
//   T_w: <v_z^2>/2 = T_w, <v_x^2>/2 = <v_y^2>/2 = T_w/2, so 2 T_w in all (the effusion energy,
//   above the gas's 3/2 T_w), and <v_z> = sqrt(pi T_w / 2) (a half-normal v_z, the plain
//   Maxwellian, would give T_w/2 and sqrt(2 T_w / pi)). A flight of a particle leaving
//   with v_z lasts 2 v_z / g, so the contacts per particle and time are g / (2 <v_z>). The
//   density is barometric, n(z) ~ exp(-g (z - d/2) / T_w): mean height above d/2 T_w / g, mean
//   square 2 (T_w / g)^2. Errors: the draws are independent (standard error of the mean); the
//   particles are independent (standard error over the per-particle time averages).
// - The floor's work is the whole change of kinetic energy at a re-emission (all three
//   components): W = K + U - E_0 at any time to round-off.
// - An elastic gas (r = 1, pairs on) thermalises to T_w from a colder start: its time-averaged
//   K / (3/2 N m) is T_w (the wall is a heat bath: canonical <K> = 3/2 N T_w exactly), within 4
//   block-averaged standard errors, and the floor's net work over the steady window is zero
//   within the fluctuation of the energy.
// - Determinism: two runs are bit-identical, and a run stopped at a checkpoint and restored
//   continues bit for bit (the draws are keyed by seed, id and collision counter, no state).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analysis/statistics.h"
#include "core/simulation.h"
#include "engine_test_util.h"
#include "test_rng.h"

namespace {

using core::FloorKind;
using enginetest::Engine;
using enginetest::EngineConfig;
using enginetest::Particle;
using enginetest::Vec3;

constexpr double kPi = std::numbers::pi;

// Mean and standard error of the mean of independent values.
struct Moments {
  double n = 0, sum = 0, sum2 = 0;
  void add(double x) {
    n += 1;
    sum += x;
    sum2 += x * x;
  }
  double mean() const { return sum / n; }
  double err() const { return std::sqrt((sum2 / n - mean() * mean()) / (n - 1)); }
};

EngineConfig thermal_config(double l, double T_w, bool pairs, double r, std::uint64_t seed) {
  auto c = enginetest::floor_config(l, 0, 0, 0, r, 1, 0, pairs);
  c.floor_kind = FloorKind::thermal;
  c.floor_T = T_w;
  c.seed = seed;
  return c;
}

// The wall's equilibrium: Maxwellian velocities at T_w, centres at d/2 + Exp(T_w / g).
std::vector<Particle> equilibrium_state(int n, double l, double T_w, double g, std::uint64_t seed) {
  test_support::Rng rng(seed);
  std::vector<Particle> p;
  const double sd = std::sqrt(T_w);
  for (int i = 0; i < n; ++i) {
    const Vec3 r{l * rng.uniform(), l * rng.uniform(), 0.5 - T_w / g * std::log(rng.uniform())};
    const Vec3 v{sd * rng.normal(), sd * rng.normal(), sd * rng.normal()};
    p.push_back(enginetest::make_particle(r, v));
  }
  return p;
}

struct BallisticResult {
  Moments vz2_half, vx2_half, vy2_half, v2_half, vz;  // per re-emission
  Moments rate, height, height2, T;                   // per particle (time averages)
  double work_error = 0;                              // |K + U - E0 - W| / (|E0| + |W|)
};

// n ballistic particles for `ticks` ticks of length 1: every event is a floor contact (no pairs,
// no cells), so the velocity after each step() is a re-emission's. Heights and velocities are
// sampled at every tick.
BallisticResult run_ballistic(int n, double T_w, long ticks, std::uint64_t seed) {
  const double l = 50, g = 1, dt = 1;
  Engine e(thermal_config(l, T_w, false, 1, seed), equilibrium_state(n, l, T_w, g, seed));
  const double e0 = enginetest::kinetic(e, 0) + enginetest::potential(e, 0);
  e.predict_all(dt);
  BallisticResult res;
  std::vector<double> contacts(n, 0), h(n, 0), h2(n, 0), v2(n, 0);
  for (long k = 1; k <= ticks; ++k) {
    e.schedule_caller(dt);
    for (int id = e.step(); id >= 0; id = e.step()) {
      const Vec3 v = e.velocity_at(id, e.now());
      EXPECT_NEAR(e.position_at(id, e.now()).z, 0.5, 1e-9);
      res.vz2_half.add(0.5 * v.z * v.z);
      res.vx2_half.add(0.5 * v.x * v.x);
      res.vy2_half.add(0.5 * v.y * v.y);
      res.v2_half.add(0.5 * core::norm2(v));
      res.vz.add(v.z);
      contacts[id] += 1;
    }
    e.run_until(dt);
    e.synchronise(dt);
    for (int id = 0; id < n; ++id) {
      const double z = e.position_at(id, dt).z - 0.5;
      h[id] += z;
      h2[id] += z * z;
      v2[id] += core::norm2(e.velocity_at(id, dt)) / 3;
    }
    e.rebase(dt, static_cast<double>(k) * dt);
    e.predict_all(dt);
  }
  const double t = static_cast<double>(ticks) * dt, samples = static_cast<double>(ticks);
  for (int id = 0; id < n; ++id) {
    res.rate.add(contacts[id] / t);
    res.height.add(h[id] / samples);
    res.height2.add(h2[id] / samples);
    res.T.add(v2[id] / samples);
  }
  const double energy = enginetest::kinetic(e, e.now()) + enginetest::potential(e, e.now());
  res.work_error =
      std::abs(energy - e0 - e.floor_work()) / (std::abs(e0) + std::abs(e.floor_work()));
  EXPECT_EQ(static_cast<double>(e.counts().floor), res.vz.n);
  return res;
}

// |value - expected| within 4 standard errors.
void expect_within(const char* what, const Moments& m, double expected) {
  std::printf("%s = %.5f +- %.5f (expected %.5f, %+.2f sigma)\n", what, m.mean(), m.err(), expected,
              (m.mean() - expected) / m.err());
  EXPECT_LT(std::abs(m.mean() - expected), 4 * m.err()) << what;
}

TEST(ThermalFloor, BallisticParticlesFollowKineticTheory) {
  const double T_w = 2, g = 1;
  const int n = enginetest::kSanitized ? 500 : 4000;
  const auto r = run_ballistic(n, T_w, enginetest::kSanitized ? 100 : 400, 17);
  std::printf("%.0f re-emissions of %d particles\n", r.vz.n, n);
  // (i) what one re-emission carries away: 2 T_w, half of it in v_z (flux weighting).
  expect_within("<v^2>/2 per re-emission", r.v2_half, 2 * T_w);
  expect_within("<v_z^2>/2 per re-emission", r.vz2_half, T_w);
  expect_within("<v_x^2>/2 per re-emission", r.vx2_half, T_w / 2);
  expect_within("<v_y^2>/2 per re-emission", r.vy2_half, T_w / 2);
  expect_within("<v_z> per re-emission", r.vz, std::sqrt(kPi * T_w / 2));
  // (ii) contacts per particle and time: one per flight of mean duration 2 <v_z> / g.
  expect_within("contact rate per particle", r.rate, g / (2 * std::sqrt(kPi * T_w / 2)));
  // (iii) barometric heights and the wall's temperature in the gas.
  expect_within("mean height above d/2", r.height, T_w / g);
  expect_within("mean square height above d/2", r.height2, 2 * (T_w / g) * (T_w / g));
  expect_within("<v^2>/3 of the gas", r.T, T_w);
  // The bookkeeping: the floor's work is the whole energy the floor exchanged.
  std::printf("energy balance |K + U - E0 - W| / (|E0| + |W|) = %.2e\n", r.work_error);
  EXPECT_LT(r.work_error, 1e-11);
}

TEST(ThermalFloor, ReemissionIgnoresTheArrivingVelocity) {
  // One particle dropped from rest and one thrown down fast: each leaves with a fresh draw
  // (full accommodation), not with a velocity tied to the one it arrived with.
  auto c = thermal_config(10, 1, false, 1, 3);
  std::vector<Particle> p = {enginetest::make_particle({1, 1, 5}, {0, 0, 0}),
                             enginetest::make_particle({5, 5, 5}, {3, -2, -40})};
  Engine e(c, p);
  e.predict_all(10);
  e.schedule_caller(10);
  int seen = 0;
  for (int id = e.step(); id >= 0 && seen < 2; id = e.step(), ++seen) {
    const Vec3 v = e.velocity_at(id, e.now());
    EXPECT_GT(v.z, 0);
    EXPECT_LT(core::norm2(v), 40.0);  // a draw at T_w = 1, not the 40 it arrived with
  }
  EXPECT_EQ(seen, 2);
}

// RunParams of a thermal-floor leidenfrost run built in code.
core::RunParams thermal_run(long N, double r, double T_w, std::uint64_t seed, double t_eq,
                            double t_meas) {
  auto p = enginetest::scene_params(core::Scene::leidenfrost, N, r, 1, 0, 1, seed, t_eq, 0.1);
  p.system.l = 5;
  p.system.floor.kind = FloorKind::thermal;
  p.system.floor.T = T_w;
  p.run.t_meas = t_meas;
  p.run.z_top = 60;
  p.run.dt_prof = 1;
  p.run.dt_block = 10;
  return p;
}

TEST(ThermalFloor, ElasticGasThermalisesToTheWallTemperature) {
  const double T_w = 5;
  const long N = 60;
  const double t_meas = enginetest::kSanitized ? 200 : 4000;
  const auto p = thermal_run(N, 1, T_w, 23, 50, t_meas);  // T0 = 1: the wall heats it
  core::Simulation sim(p, "{}");
  ASSERT_TRUE(sim.run({}));
  const auto& s = sim.record().series;
  std::vector<double> T, E;
  double w_eq = 0;
  bool first = true;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] < p.run.t_eq - 1e-9) continue;
    if (first) w_eq = s.floor_work[i], first = false;
    T.push_back(s.kinetic_energy[i] / (1.5 * static_cast<double>(N)));
    E.push_back(s.kinetic_energy[i] + s.potential_energy[i]);
  }
  const auto t = analysis::mean_blocked(T);
  std::printf("(1/3) <v^2> = %.4f +- %.4f (T_w = %.1f, %+.2f sigma), %zu samples\n", t.value, t.err,
              T_w, (t.value - T_w) / t.err, T.size());
  EXPECT_LT(std::abs(t.value - T_w), 4 * t.err);
  EXPECT_LT(t.err,
            (enginetest::kSanitized ? 0.08 : 0.015) * T_w);  // error below 1.5 % (8 % sanitized)
  // Zero net floor work in the steady window: W changes by what E does, no drift.
  double e_mean = 0, e_var = 0;
  for (double x : E) e_mean += x / static_cast<double>(E.size());
  for (double x : E) e_var += (x - e_mean) * (x - e_mean) / static_cast<double>(E.size() - 1);
  const double dW = s.floor_work.back() - w_eq;
  std::printf("net floor work over the window %.2f (energy sd %.2f; work before it %.1f)\n", dW,
              std::sqrt(e_var), w_eq);
  EXPECT_LT(std::abs(dW), 4 * std::sqrt(2 * e_var));
  EXPECT_GT(w_eq, 0.5 * 1.5 * static_cast<double>(N) * (T_w - 1));  // it did heat the gas
  EXPECT_LT(sim.record().energy_balance_rel_err, 1e-10);
  EXPECT_EQ(sim.record().events.at("elastic_tc"), 0);
}

// Every dataset of two records and two final states, bit for bit.
void expect_same_run(const core::Simulation& a, const core::Simulation& b) {
  const auto &x = a.record().series, &y = b.record().series;
  EXPECT_EQ(x.time, y.time);
  EXPECT_EQ(x.z_cm, y.z_cm);
  EXPECT_EQ(x.kinetic_energy, y.kinetic_energy);
  EXPECT_EQ(x.floor_work, y.floor_work);
  EXPECT_EQ(x.floor_z, y.floor_z);
  EXPECT_EQ(x.step, y.step);
  EXPECT_EQ(a.record().profiles.volume, b.record().profiles.volume);
  EXPECT_EQ(a.record().profiles.kinetic_flux, b.record().profiles.kinetic_flux);
  EXPECT_TRUE(a.final_state() == b.final_state());
}

TEST(ThermalFloor, RunsAreDeterministicAndResumeBitForBit) {
  const auto p = thermal_run(100, 0.9, 10, 31, 5, enginetest::kSanitized ? 20 : 30);
  // Validated: every event checks its particles for overlaps and for centres below the plane
  // (the cell grid starts at the floor's z = 0; validation changes no arithmetic).
  core::Simulation a(p, "{}", true), b(p, "{}");
  ASSERT_TRUE(a.run({}));
  ASSERT_TRUE(b.run({}));
  EXPECT_GT(a.engine().counts().floor, 200);
  for (double z : a.record().series.floor_z) EXPECT_EQ(z, 0.0);  // the floor at rest
  expect_same_run(a, b);

  // Stopped at the 6th checkpoint opportunity (after the 5 ticks of t_eq, the first block's
  // end at t = 15), restored into a fresh simulation, continued to the end.
  std::vector<char> ckpt;
  int asked = 0;
  core::Simulation::Hooks hooks;
  hooks.checkpoint_due = [&] { return ++asked == 6; };
  hooks.write_checkpoint = [&](const std::vector<char>& bytes) { ckpt = bytes; };
  hooks.stop_requested = [] { return true; };
  core::Simulation stopped(p, "{}");
  ASSERT_FALSE(stopped.run(hooks));
  ASSERT_FALSE(ckpt.empty());
  std::printf("stopped at t = %.1f of %.1f\n", stopped.time(), p.run.t_eq + p.run.t_meas);
  core::Simulation resumed(p, "{}");
  resumed.restore(ckpt);
  ASSERT_TRUE(resumed.run({}));
  expect_same_run(a, resumed);

  // The comparison can fail: another seed re-emits differently.
  auto q = p;
  q.run.seed = 32;
  core::Simulation other(q, "{}");
  ASSERT_TRUE(other.run({}));
  EXPECT_NE(a.record().series.kinetic_energy, other.record().series.kinetic_energy);
}

TEST(ThermalFloor, ReemissionsAreKeyedByTheSeed) {
  // The same initial state under two seeds: the first re-emission already differs, so the seed
  // reaches the floor's draws (and not only the initial state).
  std::vector<Particle> p = {enginetest::make_particle({1, 1, 2}, {0, 0, 0})};
  Vec3 first[2];
  for (int s = 0; s < 2; ++s) {
    Engine e(thermal_config(10, 1, false, 1, 100 + s), p);
    e.predict_all(10);
    e.schedule_caller(10);
    ASSERT_EQ(e.step(), 0);
    first[s] = e.velocity_at(0, e.now());
  }
  EXPECT_NE(first[0].x, first[1].x);
  EXPECT_NE(first[0].z, first[1].z);
}

}  // namespace
