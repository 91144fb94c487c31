// A real short Leidenfrost run (d = 1, N = 300, l = 5, r = r_wall = 0.9, A = 0.1, omega = 30,
// tests/coarsegrain/leidenfrost_short.json) through build/bin/simulate and build/bin/coarsegrain:
// the particle count recovered from phi(z) to 1e-9, the steady-state energy closure
// J_in = I_d within its error, and the hydrostatic balance within its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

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
}

}  // namespace
