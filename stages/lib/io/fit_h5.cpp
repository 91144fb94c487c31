// FIT.h5 and the CSVs beside it (io/lfo_h5.h).
#include <cmath>
#include <filesystem>
#include <tuple>

#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/file_kind.h"
#include "io/h5_file.h"
#include "io/lfo_h5.h"

namespace io {

namespace fs = std::filesystem;

namespace {

// The numeric columns of /table, in the order they are written.
const std::pair<const char*, std::vector<double> core::FitRecord::*> kTable[] = {
    {"d", &core::FitRecord::d},
    {"N", &core::FitRecord::N},
    {"n_seeds", &core::FitRecord::n_seeds},
    {"a_0", &core::FitRecord::a_0},
    {"a_0_err", &core::FitRecord::a_0_err},
    {"omega_0", &core::FitRecord::omega_0},
    {"omega_0_err", &core::FitRecord::omega_0_err},
    {"Q", &core::FitRecord::Q},
    {"Q_err", &core::FitRecord::Q_err},
    {"gamma", &core::FitRecord::gamma},
    {"gamma_err", &core::FitRecord::gamma_err},
    {"a_0_err_dof", &core::FitRecord::a_0_err_dof},
    {"omega_0_err_dof", &core::FitRecord::omega_0_err_dof},
    {"joint_omega_0", &core::FitRecord::joint_omega_0},
    {"joint_omega_0_err", &core::FitRecord::joint_omega_0_err},
    {"joint_gamma", &core::FitRecord::joint_gamma},
    {"joint_gamma_err", &core::FitRecord::joint_gamma_err},
    {"joint_s_osc", &core::FitRecord::joint_s_osc},
    {"joint_s_osc_err", &core::FitRecord::joint_s_osc_err},
    {"joint_s_slow", &core::FitRecord::joint_s_slow},
    {"joint_s_slow_err", &core::FitRecord::joint_s_slow_err},
    {"joint_converged", &core::FitRecord::joint_converged},
    {"joint_second_resonance", &core::FitRecord::joint_second_resonance}};

void write_fit_csvs(const fs::path& dir, const core::FitRecord& r) {
  const std::vector<std::string> comment = {
      std::string("fit ") + code_version() + ": family " + r.family +
      "; weighted least squares in log space, errors from the seeds"};
  write_csv((dir / "table.csv").string(),
            {"d [d_1]",
             "a_0 [d_1]",
             "a_0_err [d_1]",
             "omega_0 [sqrt(g/d_1)]",
             "omega_0_err [sqrt(g/d_1)]",
             "Q [1]",
             "Q_err [1]",
             "gamma [sqrt(g/d_1)]",
             "gamma_err [sqrt(g/d_1)]",
             "a_0_err_dof [1]",
             "omega_0_err_dof [1]",
             "joint_omega_0 [sqrt(g/d_1)]",
             "joint_omega_0_err [sqrt(g/d_1)]",
             "joint_gamma [sqrt(g/d_1)]",
             "joint_gamma_err [sqrt(g/d_1)]",
             "joint_s_osc [d_1]",
             "joint_s_osc_err [d_1]",
             "joint_s_slow [d_1]",
             "joint_s_slow_err [d_1]",
             "joint_converged [1]",
             "joint_second_resonance [1]"},
            {r.d,
             r.a_0,
             r.a_0_err,
             r.omega_0,
             r.omega_0_err,
             r.Q,
             r.Q_err,
             r.gamma,
             r.gamma_err,
             r.a_0_err_dof,
             r.omega_0_err_dof,
             r.joint_omega_0,
             r.joint_omega_0_err,
             r.joint_gamma,
             r.joint_gamma_err,
             r.joint_s_osc,
             r.joint_s_osc_err,
             r.joint_s_slow,
             r.joint_s_slow_err,
             r.joint_converged,
             r.joint_second_resonance},
            comment);
  write_csv((dir / "fits.csv").string(),
            {"C_half [d_1^(1/2)]",
             "C_half_err [d_1^(1/2)]",
             "chi2_dof_half [1]",
             "C [d_1]",
             "C_err [d_1]",
             "beta [1]",
             "beta_err [1]",
             "chi2_dof [1]",
             "omega_mean [sqrt(g/d_1)]",
             "omega_mean_err [sqrt(g/d_1)]",
             "omega_amp [sqrt(g/d_1)]",
             "omega_amp_err [sqrt(g/d_1)]",
             "omega_slope [1]",
             "omega_slope_err [1]",
             "gamma_slope [1]",
             "gamma_slope_err [1]",
             "gamma_slope_chi2_dof [1]",
             "C_half_err_dof [1]",
             "beta_err_dof [1]",
             "omega_slope_err_dof [1]",
             "joint_omega_mean [sqrt(g/d_1)]",
             "joint_omega_mean_err [sqrt(g/d_1)]",
             "joint_omega_slope [1]",
             "joint_omega_slope_err [1]",
             "joint_s_osc_beta [1]",
             "joint_s_osc_beta_err [1]",
             "joint_s_slow_beta [1]",
             "joint_s_slow_beta_err [1]"},
            {{r.half.C},
             {r.half.C_err},
             {r.half.chi2_dof},
             {r.free.C},
             {r.free.C_err},
             {r.free.beta},
             {r.free.beta_err},
             {r.free.chi2_dof},
             {r.omega_mean.value},
             {r.omega_mean.err},
             {r.omega.C},
             {r.omega.C_err},
             {r.omega.beta},
             {r.omega.beta_err},
             {r.damping.beta},
             {r.damping.beta_err},
             {r.damping.chi2_dof},
             {r.half.C_err_dof},
             {r.free.beta_err_dof},
             {r.omega.beta_err_dof},
             {r.joint_omega_mean.value},
             {r.joint_omega_mean.err},
             {r.joint_omega.beta},
             {r.joint_omega.beta_err},
             {r.joint_s_osc_law.beta},
             {r.joint_s_osc_law.beta_err},
             {r.joint_s_slow_law.beta},
             {r.joint_s_slow_law.beta_err}},
            comment);
}

// The attribute names of one fit line: <C>, <C>_err, <C>_err_dof, <beta>, <beta>_err,
// <beta>_err_dof (when beta is fitted), <chi2>, <dof> (when given).
struct LineNames {
  std::string C, beta, chi2, dof;
};
const LineNames kHalf{"C_half", "", "chi2_dof_half", "dof_half"};
const LineNames kFree{"C", "beta", "chi2_dof", "dof"};
const LineNames kOmega{"omega_amp", "omega_slope", "omega_slope_chi2_dof", "omega_slope_dof"};
const LineNames kGamma{"gamma_amp", "gamma_slope", "gamma_slope_chi2_dof", "gamma_slope_dof"};
const LineNames kSmallD{"small_d_C", "small_d_beta", "small_d_chi2_dof", "small_d_dof"};
const LineNames kJointOmega{"joint_omega_amp", "joint_omega_slope", "joint_omega_slope_chi2_dof",
                            "joint_omega_slope_dof"};
const LineNames kJointSOsc{"joint_s_osc_C", "joint_s_osc_beta", "joint_s_osc_chi2_dof",
                           "joint_s_osc_dof"};
const LineNames kJointSSlow{"joint_s_slow_C", "joint_s_slow_beta", "joint_s_slow_chi2_dof",
                            "joint_s_slow_dof"};

void write_line(H5Writer& h5, const LineNames& n, const core::FitLine& l) {
  h5.attr("/", n.C, l.C);
  h5.attr("/", n.C + "_err", l.C_err);
  h5.attr("/", n.C + "_err_dof", l.C_err_dof);
  if (!n.beta.empty()) {
    h5.attr("/", n.beta, l.beta);
    h5.attr("/", n.beta + "_err", l.beta_err);
    h5.attr("/", n.beta + "_err_dof", l.beta_err_dof);
  }
  h5.attr("/", n.chi2, l.chi2_dof);
  if (!n.dof.empty()) h5.attr("/", n.dof, l.dof);
}

void write_fit_attrs(H5Writer& h5, const core::FitRecord& r) {
  h5.attr("/", "family", r.family);
  h5.attr("/", "n_diameters", static_cast<std::int64_t>(r.d.size()));
  h5.attr("/", "peaks_unresolved", r.peaks_unresolved);
  h5.attr("/", "inputs", r.inputs);
  h5.attr("/", "code_version", code_version());
  h5.attr("/", "power_laws_ok", static_cast<std::int64_t>(r.power_laws_ok));
  h5.attr("/", "power_laws_why", r.power_laws_why);
  write_line(h5, kHalf, r.half);
  write_line(h5, kFree, r.free);
  h5.attr("/", "cov_lnC_beta", r.free.cov_lnC_beta);
  h5.attr("/", "omega_mean", r.omega_mean.value);
  h5.attr("/", "omega_mean_err", r.omega_mean.err);
  h5.attr("/", "omega_mean_chi2_dof", r.omega_mean_chi2_dof);
  h5.attr("/", "omega_mean_err_dof", r.omega_mean_err_dof);
  write_line(h5, kOmega, r.omega);
  h5.attr("/", "omega_ok", static_cast<std::int64_t>(r.omega_ok));
  h5.attr("/", "omega_why", r.omega_why);
  h5.attr("/", "gamma_ok", static_cast<std::int64_t>(r.gamma_ok));
  h5.attr("/", "gamma_why", r.gamma_why);
  write_line(h5, kGamma, r.damping);
  h5.attr("/", "small_d_max", r.small_d_max);
  h5.attr("/", "small_d_ok", static_cast<std::int64_t>(r.small_d_ok));
  h5.attr("/", "small_d_why", r.small_d_why);
  write_line(h5, kSmallD, r.small_d);
  h5.attr("/", "joint_omega_mean", r.joint_omega_mean.value);
  h5.attr("/", "joint_omega_mean_err", r.joint_omega_mean.err);
  h5.attr("/", "joint_omega_mean_chi2_dof", r.joint_omega_mean_chi2_dof);
  h5.attr("/", "joint_omega_mean_err_dof", r.joint_omega_mean_err_dof);
  for (const auto& [names, line, ok, why] :
       {std::tuple{&kJointOmega, &r.joint_omega, r.joint_omega_ok, &r.joint_omega_why},
        std::tuple{&kJointSOsc, &r.joint_s_osc_law, r.joint_s_osc_ok, &r.joint_s_osc_why},
        std::tuple{&kJointSSlow, &r.joint_s_slow_law, r.joint_s_slow_ok, &r.joint_s_slow_why}}) {
    write_line(h5, *names, *line);
    h5.attr("/", names->beta + "_ok", static_cast<std::int64_t>(ok));
    h5.attr("/", names->beta + "_why", *why);
  }
}

std::string num(double x) {
  return core::number_text(x, 6);
}

// A fit value: finite, or NaN where allowed (chi2/dof with no degree of freedom).
double fit_attr(const H5Reader& h, const std::string& name, bool nan_ok = false) {
  const double v = h.attr_double("/", name);
  if (!std::isfinite(v) && !(nan_ok && std::isnan(v)))
    throw InputError(h.path() + ": attribute " + name + " = " + num(v) +
                     ": must be a finite number");
  return v;
}

double fit_err(const H5Reader& h, const std::string& name) {
  const double v = fit_attr(h, name);
  if (v < 0)
    throw InputError(h.path() + ": attribute " + name + " = " + num(v) +
                     ": a standard error must be >= 0");
  return v;
}

// An error's degrees of freedom: >= 1, infinite (an exactly known error), or NaN where allowed.
double dof_attr(const H5Reader& h, const std::string& name, bool nan_ok) {
  const double v = h.attr_double("/", name);
  if (!(v >= 1) && !(nan_ok && std::isnan(v)))
    throw InputError(h.path() + ": attribute " + name + " = " + num(v) +
                     ": degrees of freedom must be >= 1 (or inf)");
  return v;
}

// A fit line; every value may be NaN when the family has no power laws (one diameter).
core::FitLine read_line(const H5Reader& h, const LineNames& n, bool nan_ok) {
  core::FitLine l;
  const auto err = [&](const std::string& name) {
    const double v = fit_attr(h, name, nan_ok);
    return std::isnan(v) ? v : fit_err(h, name);
  };
  l.C = fit_attr(h, n.C, nan_ok);
  l.C_err = err(n.C + "_err");
  l.C_err_dof = dof_attr(h, n.C + "_err_dof", nan_ok);
  if (!n.beta.empty()) {
    l.beta = fit_attr(h, n.beta, nan_ok);
    l.beta_err = err(n.beta + "_err");
    // NaN for a fixed exponent (the half line has no beta attribute)
    l.beta_err_dof = dof_attr(h, n.beta + "_err_dof", nan_ok);
  }
  l.chi2_dof = fit_attr(h, n.chi2, true);
  if (!n.dof.empty()) l.dof = h.attr_int("/", n.dof);
  return l;
}

std::vector<double> table(const H5Reader& h, const std::string& name, std::size_t n) {
  auto v = h.doubles("table/" + name);
  if (v.size() != n)
    throw InputError(h.path() + ": table/" + name + ": " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(n));
  return v;
}

}  // namespace

void write_fit_h5(const std::string& path, const core::FitRecord& r) {
  const fs::path csv_dir = csv_folder_beside(path, "fit", "table.csv");
  write_fit_csvs(csv_dir, r);
  H5Writer h5(path);
  for (const auto& [name, column] : kTable) h5.write(std::string("table/") + name, r.*column);
  h5.write_strings("table/file", r.inputs);
  std::vector<std::int64_t> in_small(r.d.size(), 0);  // a flag per row: no empty datasets
  for (std::size_t i = 0; i < r.d.size(); ++i)
    for (const double x : r.small_d_diameters) in_small[i] |= x == r.d[i] ? 1 : 0;
  h5.write("table/in_small_d", in_small);
  write_fit_attrs(h5, r);
  h5.commit();
}

core::FitRecord read_fit_h5(const std::string& path) try {
  const H5Reader h(path);
  core::FitRecord r;
  r.family = h.attr_string("/", "family");
  const auto n = h.attr_int("/", "n_diameters");
  if (n < 1)
    throw InputError(path + ": attribute n_diameters = " + std::to_string(n) + ": need >= 1");
  r.power_laws_ok = h.attr_int("/", "power_laws_ok") != 0;
  if (r.power_laws_ok != (n >= 2))
    throw InputError(path + ": attribute power_laws_ok = " + std::to_string(r.power_laws_ok) +
                     " with n_diameters = " + std::to_string(n) +
                     ": the power laws need, and are fitted with, two or more diameters");
  r.power_laws_why = h.attr_string("/", "power_laws_why");
  const bool none = !r.power_laws_ok;
  r.code_version = h.attr_string("/", "code_version");
  r.inputs = h.attr_strings("/", "inputs");
  r.peaks_unresolved = h.attr_int("/", "peaks_unresolved");
  r.half = read_line(h, kHalf, none);
  r.free = read_line(h, kFree, none);
  r.free.cov_lnC_beta = fit_attr(h, "cov_lnC_beta", none);
  r.omega_mean = {fit_attr(h, "omega_mean"), fit_err(h, "omega_mean_err")};
  r.omega_mean_chi2_dof = fit_attr(h, "omega_mean_chi2_dof", true);
  r.omega_mean_err_dof = dof_attr(h, "omega_mean_err_dof", true);
  r.omega_ok = h.attr_int("/", "omega_ok") != 0;
  r.omega_why = h.attr_string("/", "omega_why");
  r.omega = read_line(h, kOmega, none || !r.omega_ok);
  r.gamma_ok = h.attr_int("/", "gamma_ok") != 0;
  r.gamma_why = h.attr_string("/", "gamma_why");
  r.damping = read_line(h, kGamma, none || !r.gamma_ok);
  r.small_d_max = fit_attr(h, "small_d_max");
  r.small_d_ok = h.attr_int("/", "small_d_ok") != 0;
  r.small_d_why = h.attr_string("/", "small_d_why");
  r.small_d = read_line(h, kSmallD, none || !r.small_d_ok);
  r.joint_omega_mean = {fit_attr(h, "joint_omega_mean", true),
                        fit_attr(h, "joint_omega_mean_err", true)};
  r.joint_omega_mean_chi2_dof = fit_attr(h, "joint_omega_mean_chi2_dof", true);
  r.joint_omega_mean_err_dof = dof_attr(h, "joint_omega_mean_err_dof", true);
  for (const auto& [names, line, ok, why] :
       {std::tuple{&kJointOmega, &r.joint_omega, &r.joint_omega_ok, &r.joint_omega_why},
        std::tuple{&kJointSOsc, &r.joint_s_osc_law, &r.joint_s_osc_ok, &r.joint_s_osc_why},
        std::tuple{&kJointSSlow, &r.joint_s_slow_law, &r.joint_s_slow_ok, &r.joint_s_slow_why}}) {
    *ok = h.attr_int("/", names->beta + "_ok") != 0;
    *why = h.attr_string("/", names->beta + "_why");
    *line = read_line(h, *names, none || !*ok);
  }
  const auto D = static_cast<std::size_t>(n);
  for (const auto& [name, column] : kTable) r.*column = table(h, name, D);
  const auto in_small = h.int64s("table/in_small_d");
  if (in_small.size() != D)
    throw InputError(path + ": table/in_small_d: " + std::to_string(in_small.size()) +
                     " values, expected " + std::to_string(D));
  for (std::size_t i = 0; i < D; ++i)
    if (in_small[i]) r.small_d_diameters.push_back(r.d[i]);
  return r;
} catch (const InputError& e) {
  rethrow_for_kind(e, path, FileKind::fit_h5);  // another stage's file says what it is
}

}  // namespace io
