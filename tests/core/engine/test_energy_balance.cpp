// Energy balance of a long Leidenfrost run (docs/PHYSICS.md section 4): K + U - (K_0 + U_0) = W -
// D, exact up to round-off, required to 1e-9 relative at the end of the run and at every sample of
// the recorded time series. Relative to max(|W| + |D|, |K_0 + U_0|): W and D grow with time, so the
// test over a few hundred time units, where they are ~100 times E_0, is the hard one. The balance
// is independent of the bookkeeping: K and U are recomputed from the particles, W and D are sums
// over collisions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/simulation.h"
#include "run_params_util.h"

namespace {

TEST(EnergyBalance, LongLeidenfrostRunClosesTo1e9) {
  // d = 1, N = 150 on l = 5 (6 layers), r = r_wall = 0.9, A = 0.1, omega = 30 (Gamma = 90),
  // 300 time units.
  auto p = enginetest::leidenfrost_params(150, 5, 0.9, 1e-5, 7);
  p.run.t_eq = 50;
  p.run.t_meas = 250;
  core::Simulation sim(p, "{}");
  ASSERT_TRUE(sim.run({}));
  const auto& s = sim.record().series;
  ASSERT_GT(s.time.size(), 1000u);
  const double e0 = s.kinetic_energy[0] + s.potential_energy[0];
  double worst = 0;
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    const double e = s.kinetic_energy[k] + s.potential_energy[k];
    const double w = s.floor_work[k], d = s.dissipated_energy[k];
    const double scale = std::max(std::abs(w) + std::abs(d), std::abs(e0));
    worst = std::max(worst, std::abs(e - e0 - (w - d)) / scale);
  }
  const double W = s.floor_work.back(), D = s.dissipated_energy.back();
  const auto& c = sim.engine().counts();
  std::printf(
      "energy balance: E0 = %.6g, W = %.6g, D = %.6g, worst series error %.3g, end %.3g, "
      "%lld pair + %lld floor collisions\n",
      e0, W, D, worst, sim.energy_balance_error(), static_cast<long long>(c.pair),
      static_cast<long long>(c.floor));
  // The run must be a real test: energy injected and dissipated many times E_0.
  EXPECT_GT(D, 10 * std::abs(e0));
  EXPECT_GT(W, 10 * std::abs(e0));
  // About 6000 floor contacts in 300 time units; a ball that rides the floor for a while
  // (caught again and again within t_c) adds a thousand TC-elastic ones, but such episodes are
  // rare and come or not with the seed and the engine's round-off.
  EXPECT_GT(c.floor, 4000);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(sim.energy_balance_error(), 1e-9);
  EXPECT_LT(sim.record().energy_balance_rel_err, 1e-9);
  EXPECT_EQ(sim.record().energy_balance_rel_err, sim.energy_balance_error());
}

}  // namespace
