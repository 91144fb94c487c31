// The chained start: a Leidenfrost column stacked to follow a coarse-grained profile.
// Checked against the profile it was built from, not against earlier output: no overlap, nothing
// below the floor, the number of centres below each height, the local temperature, zero net
// momentum, determinism by seed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/initial_state.h"
#include "core/scaling.h"

namespace {

// A Leidenfrost-like profile on slabs of 0.05 d_1: a hot dilute gas (phi 0.08, T 4) up to
// z = 4, a dense bed (phi 0.62, T 0.3) from 4 to z_b, then nothing; z_b holds the filling.
core::StartProfile leidenfrost_like(double filling_volume_per_area) {
  core::StartProfile p;
  const double dz = 0.05, gas_top = 4, phi_gas = 0.08, phi_bed = 0.62;
  const double bed = (filling_volume_per_area - phi_gas * gas_top) / phi_bed;
  for (double z = 0.5 * dz; z < 40; z += dz) {
    p.z.push_back(z);
    const bool gas = z < gas_top, in_bed = !gas && z < gas_top + bed;
    p.phi.push_back(gas ? phi_gas : in_bed ? phi_bed : 0.0);
    p.T.push_back(gas ? 4.0 : in_bed ? 0.3 : 0.0);
  }
  return p;
}

core::RunParams paper_run(const char* family, double d, std::uint64_t seed) {
  core::Reference ref;
  ref.family = family;
  if (std::string(family) == "quasi_elastic") ref.r = ref.r_wall = 0.99, ref.F = 32;
  const auto s = core::scale_system(ref, d);
  core::RunParams p;
  p.system = {s.d, s.N, s.r, s.r_wall, s.t_c, s.g, s.l, 0, {s.A, s.omega, 0.0}};
  p.run.seed = seed;
  return p;
}

// Particles per unit base area times their volume: the filling volume per area.
double filling(const core::RunParams& p) {
  const double d = p.system.d;
  return static_cast<double>(p.system.N) * M_PI * d * d * d / 6 / (p.system.l * p.system.l);
}

TEST(ProfileStart, NoOverlapNothingBelowTheFloorForThePaperSystems) {
  for (const char* fam : {"dissipative", "quasi_elastic"})
    for (double d : {2.0, 1.0, 0.25, 0.125}) {
      const auto p = paper_run(fam, d, 7);
      const auto prof = leidenfrost_like(filling(p));
      const auto x = core::initial_state(p, &prof);
      ASSERT_EQ(static_cast<long>(x.size()), p.system.N) << fam << " d = " << d;
      EXPECT_GE(core::min_pair_distance(x, p.system.l), d * (1 - 1e-12)) << fam << " d = " << d;
      for (const auto& a : x) {
        ASSERT_GT(a.r.z, p.system.floor.A + 0.5 * d) << fam << " d = " << d;
        ASSERT_GE(a.r.x, 0);
        ASSERT_LT(a.r.x, p.system.l);
        ASSERT_GE(a.r.y, 0);
        ASSERT_LT(a.r.y, p.system.l);
      }
    }
}

TEST(ProfileStart, CentresBelowEachHeightFollowTheProfile) {
  const auto p = paper_run("dissipative", 0.125, 3);  // N = 2400, 16 sites per layer
  const auto prof = leidenfrost_like(filling(p));
  const auto x = core::initial_state(p, &prof);
  const double vp = M_PI * std::pow(p.system.d, 3) / 6, area = p.system.l * p.system.l;
  for (double h : {2.0, 4.0, 6.0, 10.0, 14.0}) {
    double expected = 0;
    for (std::size_t j = 0; j < prof.z.size(); ++j)
      if (prof.z[j] < h) expected += prof.phi[j] * 0.05 * area / vp;
    long below = 0;
    for (const auto& a : x) below += a.r.z < h ? 1 : 0;
    // one layer of 16 sites is the granularity of the stacking (plus the jitter of one layer)
    EXPECT_NEAR(static_cast<double>(below), expected, 2 * 16.0) << "h = " << h;
  }
}

TEST(ProfileStart, VelocitiesAreMaxwellianAtTheLocalTemperatureWithNoNetMomentum) {
  const auto p = paper_run("quasi_elastic", 0.125, 11);  // N = 6400
  const auto prof = leidenfrost_like(filling(p));
  const auto x = core::initial_state(p, &prof);
  core::Vec3 total;
  double v2_gas = 0, v2_bed = 0;
  long n_gas = 0, n_bed = 0;
  for (const auto& a : x) {
    total += a.v;
    if (a.r.z < 3.5) v2_gas += core::norm2(a.v), ++n_gas;
    if (a.r.z > 5 && a.r.z < 8) v2_bed += core::norm2(a.v), ++n_bed;
  }
  EXPECT_LT(std::sqrt(core::norm2(total)), 1e-9 * static_cast<double>(x.size()));
  ASSERT_GT(n_gas, 80);
  ASSERT_GT(n_bed, 500);
  // <v^2>/3 = T within a few standard errors (sqrt(2/(3n)) T for a Maxwellian)
  EXPECT_NEAR(v2_gas / (3 * static_cast<double>(n_gas)), 4.0,
              4 * 4.0 * std::sqrt(2.0 / (3.0 * static_cast<double>(n_gas))));
  EXPECT_NEAR(v2_bed / (3 * static_cast<double>(n_bed)), 0.3,
              4 * 0.3 * std::sqrt(2.0 / (3.0 * static_cast<double>(n_bed))));
}

TEST(ProfileStart, SameSeedSameStateOtherSeedOtherState) {
  const auto p = paper_run("dissipative", 0.25, 5);
  auto q = p;
  q.run.seed = 6;
  const auto prof = leidenfrost_like(filling(p));
  const auto a = core::initial_state(p, &prof), b = core::initial_state(p, &prof),
             c = core::initial_state(q, &prof);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].r.z, b[i].r.z);
    ASSERT_EQ(a[i].v.x, b[i].v.x);
    differs = differs || a[i].v.x != c[i].v.x;
  }
  EXPECT_TRUE(differs);
}

TEST(ProfileStart, DenserThanTheStackingAllowsStillPlacesWithoutOverlap) {
  // phi = 0.75 everywhere low down: the layers keep h_min and the column grows instead.
  const auto p = paper_run("dissipative", 0.25, 1);
  core::StartProfile prof;
  for (int j = 0; j < 400; ++j) {
    prof.z.push_back(0.025 + 0.05 * j);
    prof.phi.push_back(j < 60 ? 0.75 : 0.0);
    prof.T.push_back(j < 60 ? 1.0 : 0.0);
  }
  const auto x = core::initial_state(p, &prof);
  EXPECT_GE(core::min_pair_distance(x, p.system.l), p.system.d * (1 - 1e-12));
}

TEST(ProfileStart, UnusableProfilesAreRejected) {
  const auto p = paper_run("dissipative", 0.5, 1);
  auto prof = leidenfrost_like(filling(p));
  auto empty = prof;
  for (auto& v : empty.phi) v = 0;
  EXPECT_THROW(core::initial_state(p, &empty), std::invalid_argument);
  auto nan = prof;
  nan.T[3] = std::nan("");
  EXPECT_THROW(core::initial_state(p, &nan), std::invalid_argument);
  auto short_T = prof;
  short_T.T.pop_back();
  EXPECT_THROW(core::initial_state(p, &short_T), std::invalid_argument);
  auto too_dense = prof;  // above one hexagonal layer's pi / (2 sqrt 3)
  too_dense.phi[3] = 0.91;
  EXPECT_THROW(core::initial_state(p, &too_dense), std::invalid_argument);
  auto layered = prof;  // a layer peak above close packing, below the hexagonal bound
  layered.phi[3] = 0.9;
  EXPECT_NO_THROW(core::initial_state(p, &layered));
  auto box = p;
  box.scene = core::Scene::box;
  EXPECT_THROW(core::initial_state(box, &prof), std::invalid_argument);
}

}  // namespace

// The start from another run's final state (start_from): positions and velocities as they were,
// every height above the floor kept when the new run's floor starts elsewhere.
namespace {

TEST(StartFromState, KeepsTheStateAndTheHeightsAboveTheFloor) {
  core::RunParams source;
  source.system.N = 2;
  source.system.d = 1;
  source.system.l = 5;
  source.system.floor = {0.1, 30, 0.25};
  core::Snapshot final_state{10, 0, {1, 2, 0.6, 3, 4, 2.5}, {0.5, -0.5, 1, 0, 0, -2}, {}};
  const double t_end = 10;
  auto branch = source;
  branch.system.floor.phase = 1.0;  // the floor starts higher or lower than it ended
  branch.system.floor.A = 0.2;
  const auto p = core::initial_state_from(branch, final_state, source, t_end);
  ASSERT_EQ(p.size(), 2U);
  const double old_floor = 0.1 * std::sin(30 * t_end + 0.25), new_floor = 0.2 * std::sin(1.0);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(p[i].r.x, final_state.position[3 * i]);
    EXPECT_EQ(p[i].r.y, final_state.position[3 * i + 1]);
    EXPECT_NEAR(p[i].r.z - new_floor, final_state.position[3 * i + 2] - old_floor, 1e-13);
    EXPECT_EQ(p[i].v.x, final_state.velocity[3 * i]);
    EXPECT_EQ(p[i].v.y, final_state.velocity[3 * i + 1]);
    EXPECT_EQ(p[i].v.z, final_state.velocity[3 * i + 2]);
  }
  EXPECT_GT(std::abs(new_floor - old_floor), 0.05);  // the case tests a real shift

  // The same floor where it was: no shift at all. Another N: refused.
  EXPECT_EQ(core::initial_state_from(source, final_state, source, 0)[1].r.z, 2.5);
  branch.system.N = 3;
  EXPECT_THROW(core::initial_state_from(branch, final_state, source, t_end), std::invalid_argument);
}

}  // namespace
