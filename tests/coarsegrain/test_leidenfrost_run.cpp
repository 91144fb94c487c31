// A real short Leidenfrost run (d = 1, N = 300, l = 5, r = r_wall = 0.9, A = 0.1, omega = 30,
// tests/coarsegrain/leidenfrost_short.json) through build/bin/simulate and build/bin/coarsegrain:
// the particle count recovered from phi(z) to 1e-9, the steady-state energy closure
// J_in = I_d within its error, the hydrostatic balance within its errors, the window's halves
// (their mean is the whole window's I_d, their change consistent with 0 after 5 relaxation
// times) and the frequency theory's mass bookkeeping (gas + bed = N m / l^2 for every split).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/statistics.h"
#include "io/fields_h5.h"
#include "io/h5_file.h"
#include "io/params.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

TEST(LeidenfrostRun, CountEnergyClosureAndHydrostatics) {
  const std::string params = test_support::kSourceDir + "/tests/coarsegrain/leidenfrost_short.json";
  io::read_run_file(params);  // the params file itself is valid
  const std::string simulate = test_support::kBinDir + "/simulate";
  ASSERT_TRUE(fs::exists(simulate)) << simulate << " not built";
  const test_support::ScratchDir dir("leidenfrost_run");
  const auto run_h5 = (dir / "RUN.h5").string(), fields = (dir / "FIELDS.h5").string();
  const auto sim_run =
      test_support::run_stage("simulate", "--params " + params + " --out " + run_h5);
  ASSERT_EQ(sim_run.code, 0) << sim_run.err;
  const auto cg_run = test_support::run_stage("coarsegrain", "--out " + fields + " " + run_h5);
  ASSERT_EQ(cg_run.code, 0) << cg_run.err;
  const auto sim = nlohmann::json::parse(test_support::last_line(sim_run.out));
  const auto j = nlohmann::json::parse(test_support::last_line(cg_run.out));
  std::printf("simulate: %s\ncoarsegrain: %s\n", sim.dump().c_str(), j.dump().c_str());

  // particle count: N_recovered + N_above_top = N to 1e-9
  EXPECT_LT(j["N_rel_error"].get<double>(), 1e-9);
  EXPECT_NEAR(j["N_recovered"].get<double>() + j["N_above_top"].get<double>(), 300.0, 300e-9);

  // energy closure: |J_in - I_d| within 3 of its standard errors; and a real dissipation
  const double I = j["I_d"], J = j["J_in"], c = j["energy_closure"],
               c_err = j["energy_closure_err"];
  EXPECT_GT(I, 0);
  EXPECT_GT(j["I_d_err"].get<double>(), 0);
  EXPECT_LT(c, 3 * c_err) << "I_d = " << I << ", J_in = " << J;
  // J_in - I_d telescopes (Delta E / T), so its block error is conservative (analysis/fields.h):
  // also bound the closure itself (measured 4e-4 here, < 2e-3 over 6 seeds of t_meas = 200)
  EXPECT_LT(c, 0.02);

  // hydrostatic balance at every edge where at least 1% of the material lies above and the
  // floor cannot reach: residual within 4 errors
  io::H5Reader h(fields);
  EXPECT_GT(h.attr_int("hydrostatic", "n_checked"), 20);
  const double max_pull = h.attr_double("hydrostatic", "max_pull");
  const auto z = h.doubles("hydrostatic/z_edge"), res = h.doubles("hydrostatic/residual"),
             err = h.doubles("hydrostatic/residual_err"), w = h.doubles("hydrostatic/weight"),
             kin = h.doubles("hydrostatic/kinetic"), col = h.doubles("hydrostatic/collisional");
  const auto applies = h.int64s("hydrostatic/applies");
  double chi2 = 0;
  int n = 0;
  for (std::size_t e = 0; e < z.size(); ++e) {
    if (!applies[e] || w[e] < 0.01 * 300.0 / 25) continue;
    chi2 += res[e] * res[e] / (err[e] * err[e]);
    ++n;
    if (e % 20 == 0)
      std::printf("z %.2f kinetic %.4f collisional %.4f weight %.4f residual %.2e +- %.1e\n", z[e],
                  kin[e], col[e], w[e], res[e], err[e]);
  }
  std::printf(
      "hydrostatic: %d edges, mean pull^2 %.3f, max pull %.2f, max |res| / (N m g / l^2) %.2e\n", n,
      chi2 / n, max_pull, h.attr_double("hydrostatic", "max_rel"));
  EXPECT_LT(max_pull, 4.0);
  EXPECT_LT(chi2 / n, 2.0);
  // the residual errors are conservative (a telescoping time derivative): also bound the largest
  // residual relative to the total weight per area. Over seeds 11-34 of this file it is 0.057 on
  // average (largest 0.094, 10 of 24 above 0.06; an engine with neighbour lists, measured
  // beside it, gave 0.053, largest 0.094): 0.12 bounds the noise of one seed.
  EXPECT_LT(h.attr_double("hydrostatic", "max_rel"), 0.12);

  // the halves: 64 chunks of equal length, so the mean of the halves' I_d is the window's
  const auto f = io::read_fields_h5(fields);
  ASSERT_TRUE(f.halves.present);
  const auto& hI = f.halves.I_d;
  EXPECT_NEAR(0.5 * (hI.first.value + hI.second.value), f.totals.I_d.value,
              1e-12 * f.totals.I_d.value);
  for (const auto* x : {&f.halves.I_d, &f.halves.J_in, &f.halves.T_tot}) {
    std::printf("halves: %.5g -> %.5g, change %.3g +- %.2g (dof %.0f)\n", x->first.value,
                x->second.value, x->change.value, x->change.err, x->change_dof);
    EXPECT_LT(std::abs(x->change.value), analysis::student_t95(x->change_dof) * x->change.err);
  }
  // the frequency theory: every rule splits this Leidenfrost column, and gas + bed is all mass
  ASSERT_TRUE(f.frequency.present);
  for (const auto& sp : f.frequency.splits) {
    std::printf("%s: z_b %.3f, omega_paper %.3f, omega_spring %.3f +- %.3f, p_gas / p_load %.2f\n",
                sp.rule.c_str(), sp.z_b.value, sp.omega_paper.value, sp.omega_spring.value,
                sp.omega_spring.err, sp.p_gas.value / sp.p_load.value);
    ASSERT_EQ(sp.found, 1) << sp.rule;
    EXPECT_NEAR(sp.M_g.value + sp.m_s.value, 300.0 / 25, 1e-9) << sp.rule;
    EXPECT_GT(sp.omega_spring.err, 0);
  }
}

}  // namespace
