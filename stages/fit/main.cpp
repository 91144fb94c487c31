// fit: the family fits across diameters (docs/PHYSICS.md section 4; analysis/lfo.h).
//
//   fit --out DIR/FIT.h5 LFO.h5 [LFO.h5 ...]
//
// The LFO.h5 files of one family's diameters: a_0 = C d^(1/2); a_0 = C d^beta over every d and
// over d <= 1/2 (the paper's "d small enough"); omega_0 as a weighted mean and as
// C_omega d^omega_slope; the same for the joint oscillator fit of each S_d (lfo's joint_*: its
// omega_0, and the d exponents of a_0's two parts s_osc and s_slow). A family of one diameter
// gets its table and mean omega_0 only, the fits NaN and marked (power_laws_ok = 0), so that its
// figures can still be drawn. Weighted least squares in log space with the errors of the seeds
// (analysis/powerlaw_fit.h), every fitted error with its degrees of freedom. Writes FIT.h5 and,
// beside it, fit/table.csv and fit/fits.csv (docs/FORMATS.md).
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "analysis/lfo.h"
#include "core/number_text.h"
#include "io/errors.h"
#include "io/lfo_h5.h"
#include "io/stage_main.h"

namespace {

// The stdout summary: the fit results.
nlohmann::json summary(const core::FitRecord& fit, const std::string& out) {
  return nlohmann::json{{"family", fit.family},
                        {"n_diameters", fit.d.size()},
                        {"power_laws_ok", fit.power_laws_ok},
                        {"C_half", fit.half.C},
                        {"C_half_err", fit.half.C_err},
                        {"chi2_dof_half", fit.half.chi2_dof},
                        {"C", fit.free.C},
                        {"C_err", fit.free.C_err},
                        {"beta", fit.free.beta},
                        {"beta_err", fit.free.beta_err},
                        {"chi2_dof", fit.free.chi2_dof},
                        {"omega_mean", fit.omega_mean.value},
                        {"omega_mean_err", fit.omega_mean.err},
                        {"omega_slope", fit.omega.beta},
                        {"omega_slope_err", fit.omega.beta_err},
                        {"small_d_beta", fit.small_d.beta},
                        {"small_d_beta_err", fit.small_d.beta_err},
                        {"small_d_beta_err_dof", fit.small_d.beta_err_dof},
                        {"beta_err_dof", fit.free.beta_err_dof},
                        {"joint_omega_mean", fit.joint_omega_mean.value},
                        {"joint_omega_mean_err", fit.joint_omega_mean.err},
                        {"joint_omega_mean_chi2_dof", fit.joint_omega_mean_chi2_dof},
                        {"joint_omega_slope", fit.joint_omega.beta},
                        {"joint_omega_slope_err", fit.joint_omega.beta_err},
                        {"joint_s_osc_beta", fit.joint_s_osc_law.beta},
                        {"joint_s_osc_beta_err", fit.joint_s_osc_law.beta_err},
                        {"joint_s_slow_beta", fit.joint_s_slow_law.beta},
                        {"joint_s_slow_beta_err", fit.joint_s_slow_law.beta_err},
                        {"out", out}};
}

int run(const std::vector<std::string>& inputs, const std::string& out) {
  std::vector<core::LfoRecord> sds;
  for (const auto& f : inputs) sds.push_back(io::read_lfo_h5(f));
  std::vector<std::string> notes;
  core::FitRecord fit;
  try {
    fit = analysis::fit_family(sds, inputs, notes);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }
  for (const auto& n : notes) std::cerr << "fit: " << n << "\n";
  const auto num = [](double x) { return core::number_text(x, 6); };
  if (!fit.power_laws_ok)
    std::cerr << "fit: no power-law fits: " << fit.power_laws_why << "\n";
  else
    std::cerr << "fit: over " << fit.d.size() << " diameters: a_0 = (" << num(fit.half.C) << " +- "
              << num(fit.half.C_err) << ") d^1/2 (chi2/dof " << num(fit.half.chi2_dof)
              << "); beta = " << num(fit.free.beta) << " +- " << num(fit.free.beta_err)
              << " (chi2/dof " << num(fit.free.chi2_dof) << "); omega_0 slope "
              << num(fit.omega.beta) << " +- " << num(fit.omega.beta_err)
              << "; joint fits: omega_0 " << num(fit.joint_omega_mean.value) << " +- "
              << num(fit.joint_omega_mean.err) << " (chi2/dof "
              << num(fit.joint_omega_mean_chi2_dof) << "), s_osc ~ d^"
              << num(fit.joint_s_osc_law.beta) << " +- " << num(fit.joint_s_osc_law.beta_err)
              << ", s_slow ~ d^" << num(fit.joint_s_slow_law.beta) << " +- "
              << num(fit.joint_s_slow_law.beta_err) << "\n";
  io::write_fit_h5(out, fit);
  std::cout << summary(fit, out).dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fit: the family fits a_0 = C d^(1/2), a_0 = C d^beta (all d and d <= 1) and omega_0 vs d "
      "over the LFO.h5 files of one family"};
  std::string out;
  std::vector<std::string> inputs;
  app.add_option("--out", out, "output file (FIT.h5)")->required();
  app.add_option("inputs", inputs, "LFO.h5 files of one family, one per diameter")->required();
  return io::parse_and_run("fit", app, argc, argv, [&] { return run(inputs, out); });
}
