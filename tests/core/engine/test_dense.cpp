// docs/PHYSICS.md section 7: a dense elastic packing near freezing (phi = 0.5; hard spheres freeze
// at phi_f = 0.494 and melt at 0.545, Hoover & Ree 1968) for 10^7 collisions: the kinetic energy is
// conserved to 1e-10 relative and no pair overlaps by more than 1e-10 d. Box scene, N = 500
// from an FCC lattice, kT = 1, the tick loop of core::Simulation (ticks of 1 time unit); every
// tick the whole state is validated (Engine::validate_all) and the energy compared with the
// start; the first 10^5 events are also validated one by one (Engine::set_validation).
// Under sanitizers (kSanitized) the run is scaled down to 10^6 collisions.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/initial_state.h"
#include "engine_test_util.h"
#include "run_params_util.h"

namespace {

using namespace enginetest;

TEST(HardCaseDense, ElasticNearFreezingTenMillionCollisions) {
  const long target = kSanitized ? 1000000 : 10000000;
  const auto params = box_params(500, 0.5, 1, 0, 17);
  auto cfg = box_config(params.system.L, 1, 0);
  Engine e(cfg, core::initial_state(params));
  const double k0 = kinetic(e, 0);
  ASSERT_NEAR(k0, 1.5 * 500, 1e-9);  // initial_state rescales to exactly T0 = 1
  ASSERT_EQ(e.validate_all(0), "");
  e.set_validation(true);
  e.predict_all(1);
  double worst_energy = 0;
  std::string problem;
  const auto t_start = std::chrono::steady_clock::now();
  run_ticks(e, 100000, 1.0, [&](double) {
    if (e.counts().total() > 100000) e.set_validation(false);
    worst_energy = std::max(worst_energy, std::abs(kinetic(e, 0) - k0) / k0);
    problem = e.validate_all(0);
    for (int i = 0; i < e.size() && problem.empty(); ++i) {
      const Vec3 r = e.position_at(i, 0), v = e.velocity_at(i, 0);
      if (!std::isfinite(r.x + r.y + r.z + v.x + v.y + v.z)) problem = "NaN";
    }
    return problem.empty() && e.counts().pair < target;
  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::printf(
      "dense phi = 0.5: %lld collisions, %lld events in %.2f s (%.3g events/s), worst "
      "relative energy error %.3g\n",
      static_cast<long long>(e.counts().pair), static_cast<long long>(e.counts().total()), wall,
      static_cast<double>(e.counts().total()) / wall, worst_energy);
  EXPECT_EQ(problem, "");
  EXPECT_GE(e.counts().pair, target);
  EXPECT_LT(worst_energy, 1e-10);
}

}  // namespace
