#include "io/lfo_h5.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/file_kind.h"
#include "io/h5_file.h"

namespace io {

namespace fs = std::filesystem;

namespace {

std::string num(double x) {
  return core::number_text(x, 6);
}

// The joint fit's fields (core::LfoJointFit), written as <prefix><name> on the root.
const std::pair<const char*, core::ValueErr core::LfoJointFit::*> kJointValues[] = {
    {"omega_0", &core::LfoJointFit::omega_0},
    {"gamma", &core::LfoJointFit::gamma},
    {"Q", &core::LfoJointFit::Q},
    {"s_osc", &core::LfoJointFit::s_osc},
    {"s_slow", &core::LfoJointFit::s_slow},
    {"s_ou", &core::LfoJointFit::s_ou},
    {"s_res", &core::LfoJointFit::s_res},
    {"s_floor", &core::LfoJointFit::s_floor},
    {"nu", &core::LfoJointFit::nu},
    {"omega_s", &core::LfoJointFit::omega_s},
    {"gamma_s", &core::LfoJointFit::gamma_s},
    {"Q_s", &core::LfoJointFit::Q_s},
    {"a_0", &core::LfoJointFit::a_0}};
const std::pair<const char*, double core::LfoJointFit::*> kJointDoubles[] = {
    {"t_window", &core::LfoJointFit::t_window},
    {"log_likelihood", &core::LfoJointFit::log_likelihood},
    {"chi2_dof", &core::LfoJointFit::chi2_dof},
    {"deviance_per_bin", &core::LfoJointFit::deviance_per_bin},
    {"chi2_dof_max", &core::LfoJointFit::chi2_dof_max},
    {"omega_fit_hi", &core::LfoJointFit::omega_fit_hi}};
const std::pair<const char*, std::int64_t core::LfoJointFit::*> kJointInts[] = {
    {"bins", &core::LfoJointFit::bins},
    {"free_parameters", &core::LfoJointFit::free_parameters},
    {"iterations", &core::LfoJointFit::iterations},
    {"converged", &core::LfoJointFit::converged},
    {"at_bound", &core::LfoJointFit::at_bound}};

// lfo/joint.csv: the joint fit over the whole window and over its first half, one row each.
void write_joint_csv(const fs::path& dir, const core::LfoRecord& r,
                     const std::vector<std::string>& comment) {
  std::vector<std::string> names{"window [1]", "t_window [sqrt(d_1/g)]"};
  std::vector<std::vector<double>> columns{{1.0, 0.5}, {r.joint.t_window, r.joint_half.t_window}};
  const auto add = [&](const std::string& name, double a, double b) {
    names.push_back(name);
    columns.push_back({a, b});
  };
  const char* units[] = {"sqrt(g/d_1)", "sqrt(g/d_1)", "1",   "d_1",         "d_1",
                         "d_1",         "d_1",         "d_1", "sqrt(g/d_1)", "sqrt(g/d_1)",
                         "sqrt(g/d_1)", "1",           "d_1"};
  for (std::size_t i = 0; i < std::size(kJointValues); ++i) {
    const auto& [name, member] = kJointValues[i];
    const std::string u = std::string(" [") + units[i] + "]";
    add(name + u, (r.joint.*member).value, (r.joint_half.*member).value);
    add(std::string(name) + "_err" + u, (r.joint.*member).err, (r.joint_half.*member).err);
  }
  add("chi2_dof [1]", r.joint.chi2_dof, r.joint_half.chi2_dof);
  add("converged [1]", static_cast<double>(r.joint.converged),
      static_cast<double>(r.joint_half.converged));
  add("at_bound [1]", static_cast<double>(r.joint.at_bound),
      static_cast<double>(r.joint_half.at_bound));
  const double second = static_cast<double>(r.resonance_test.second_resonance);
  add("second_resonance [1]", second, second);
  add("lr_statistic [1]", r.resonance_test.statistic, r.resonance_test.statistic);
  add("lr_p_value [1]", r.resonance_test.p_value, r.resonance_test.p_value);
  write_csv((dir / "joint.csv").string(), names, columns, comment);
}

void write_lfo_csvs(const fs::path& dir, const core::LfoRecord& r) {
  const std::vector<std::string> comment = {
      std::string("lfo ") + code_version() + ": d = " + num(r.d) + ", N = " + std::to_string(r.N) +
      ", " + std::to_string(r.n_seeds) + " seeds, Welch segment " + num(r.segment) +
      " (Hann, 50% overlap), one-sided PSD in omega (integral = variance)"};
  write_csv((dir / "spectrum.csv").string(),
            {"omega [sqrt(g/d_1)]", "psd [d_1^2 sqrt(d_1/g)]", "psd_err [d_1^2 sqrt(d_1/g)]"},
            {r.omega, r.psd, r.psd_err}, comment);
  // The columns before omega_d are those of the first layout; the rest were added after it.
  write_csv((dir / "summary.csv").string(),
            {"d [d_1]",
             "N [1]",
             "n_seeds [1]",
             "a_0 [d_1]",
             "a_0_err [d_1]",
             "omega_0 [sqrt(g/d_1)]",
             "omega_0_err [sqrt(g/d_1)]",
             "fwhm [sqrt(g/d_1)]",
             "fwhm_err [sqrt(g/d_1)]",
             "Q [1]",
             "Q_err [1]",
             "omega_d [sqrt(g/d_1)]",
             "gamma [sqrt(g/d_1)]",
             "gamma_err [sqrt(g/d_1)]",
             "omega_peak [sqrt(g/d_1)]",
             "omega_peak_err [sqrt(g/d_1)]",
             "Q_peak [1]",
             "Q_peak_err [1]",
             "s_osc [d_1]",
             "s_osc_err [d_1]",
             "s_slow [d_1]",
             "s_slow_err [d_1]",
             "fits_converged [1]",
             "segment [sqrt(d_1/g)]"},
            {{r.d},
             {static_cast<double>(r.N)},
             {static_cast<double>(r.n_seeds)},
             {r.a_0.value},
             {r.a_0.err},
             {r.omega_0.value},
             {r.omega_0.err},
             {r.fwhm.value},
             {r.fwhm.err},
             {r.Q.value},
             {r.Q.err},
             {r.omega_d},
             {r.gamma.value},
             {r.gamma.err},
             {r.omega_peak.value},
             {r.omega_peak.err},
             {r.Q_peak.value},
             {r.Q_peak.err},
             {r.s_osc.value},
             {r.s_osc.err},
             {r.s_slow.value},
             {r.s_slow.err},
             {static_cast<double>(r.fits_converged)},
             {r.segment}},
            comment);
  write_joint_csv(dir, r, comment);
}

// The attributes <name> and <name>_err on the root.
void value_attr(H5Writer& h5, const std::string& name, const core::ValueErr& v) {
  h5.attr("/", name, v.value);
  h5.attr("/", name + "_err", v.err);
}

// The columns of /runs, in the order they are written.
const std::pair<const char*, double core::LfoRun::*> kRunDoubles[] = {
    {"a_0", &core::LfoRun::a_0},
    {"omega_0", &core::LfoRun::omega_0},
    {"fwhm", &core::LfoRun::fwhm},
    {"Q", &core::LfoRun::Q},
    {"psd_peak", &core::LfoRun::psd_peak},
    {"z_mean", &core::LfoRun::z_mean},
    {"t_window", &core::LfoRun::t_window},
    {"a_0_err_blocked", &core::LfoRun::a_0_err_blocked},
    {"drift", &core::LfoRun::drift},
    {"omega_0_err", &core::LfoRun::omega_0_err},
    {"gamma", &core::LfoRun::gamma},
    {"gamma_err", &core::LfoRun::gamma_err},
    {"Q_err", &core::LfoRun::Q_err},
    {"s_osc", &core::LfoRun::s_osc},
    {"s_osc_err", &core::LfoRun::s_osc_err},
    {"s_slow", &core::LfoRun::s_slow},
    {"s_slow_err", &core::LfoRun::s_slow_err},
    {"s_floor", &core::LfoRun::s_floor},
    {"nu", &core::LfoRun::nu},
    {"fit_chi2_dof", &core::LfoRun::fit_chi2_dof},
    {"fit_deviance_per_bin", &core::LfoRun::fit_deviance_per_bin},
    {"omega_peak", &core::LfoRun::omega_peak},
    {"Q_peak", &core::LfoRun::Q_peak}};
const std::pair<const char*, std::int64_t core::LfoRun::*> kRunInts[] = {
    {"seed", &core::LfoRun::seed},
    {"resolved", &core::LfoRun::resolved},
    {"interpolated", &core::LfoRun::interpolated},
    {"converged", &core::LfoRun::converged},
    {"at_bound", &core::LfoRun::at_bound}};

void write_joint(H5Writer& h5, const std::string& prefix, const core::LfoJointFit& j) {
  for (const auto& [name, member] : kJointValues) value_attr(h5, prefix + name, j.*member);
  for (const auto& [name, member] : kJointDoubles) h5.attr("/", prefix + name, j.*member);
  for (const auto& [name, member] : kJointInts) h5.attr("/", prefix + name, j.*member);
  h5.attr("/", prefix + "reason", j.reason);
}

void write_resonance_test(H5Writer& h5, const core::LfoResonanceTest& t) {
  h5.attr("/", "lr_statistic", t.statistic);
  h5.attr("/", "lr_p_value", t.p_value);
  h5.attr("/", "lr_alpha", t.alpha);
  h5.attr("/", "lr_replicates", t.replicates);
  h5.attr("/", "lr_bootstrap_seed", t.bootstrap_seed);
  h5.attr("/", "lr_second_resonance", t.second_resonance);
  h5.attr("/", "lr_log_likelihood_one", t.log_likelihood_one);
  h5.attr("/", "lr_log_likelihood_two", t.log_likelihood_two);
  value_attr(h5, "lr_omega_0_one", t.omega_0_one);
  h5.attr("/", "lr_reference", t.reference);
}

void write_lfo_runs(H5Writer& h5, const core::LfoRecord& r) {
  for (const auto& [name, member] : kRunInts) {
    std::vector<std::int64_t> v;
    for (const auto& x : r.runs) v.push_back(x.*member);
    h5.write(std::string("runs/") + name, v);
  }
  for (const auto& [name, member] : kRunDoubles) {
    std::vector<double> v;
    for (const auto& x : r.runs) v.push_back(x.*member);
    h5.write(std::string("runs/") + name, v);
  }
  std::vector<std::string> files, reasons;
  for (const auto& x : r.runs) {
    files.push_back(x.file);
    reasons.push_back(x.fit_reason);
  }
  h5.write_strings("runs/file", files);
  h5.write_strings("runs/fit_reason", reasons);
}

void write_lfo_attrs(H5Writer& h5, const core::LfoRecord& r) {
  h5.attr("/", "d", r.d);
  h5.attr("/", "N", r.N);
  h5.attr("/", "l", r.l);
  h5.attr("/", "omega_d", r.omega_d);
  h5.attr("/", "family", r.family);
  h5.attr("/", "n_seeds", r.n_seeds);
  h5.attr("/", "segment", r.segment);
  h5.attr("/", "segment_pilot", r.segment_pilot);
  h5.attr("/", "segment_choice", r.segment_choice);
  h5.attr("/", "bins_per_gamma", r.bins_per_gamma);
  h5.attr("/", "segment_samples", r.segment_samples);
  h5.attr("/", "segments", r.segments);
  h5.attr("/", "dt", r.dt);
  h5.attr("/", "d_omega", r.d_omega);
  h5.attr("/", "omega_lo", r.omega_lo);
  h5.attr("/", "omega_hi", r.omega_hi);
  value_attr(h5, "a_0", r.a_0);
  h5.attr("/", "a_0_err_within", r.a_0_err_within);
  value_attr(h5, "omega_0", r.omega_0);
  h5.attr("/", "omega_0_err_floor", r.omega_0_err_floor);
  value_attr(h5, "fwhm", r.fwhm);
  value_attr(h5, "Q", r.Q);
  value_attr(h5, "gamma", r.gamma);
  value_attr(h5, "s_osc", r.s_osc);
  value_attr(h5, "s_slow", r.s_slow);
  value_attr(h5, "omega_peak", r.omega_peak);
  h5.attr("/", "omega_peak_err_floor", r.omega_peak_err_floor);
  value_attr(h5, "Q_peak", r.Q_peak);
  h5.attr("/", "fits_converged", r.fits_converged);
  h5.attr("/", "fit_chi2_dof_max", r.fit_chi2_dof_max);
  h5.attr("/", "omega_0_mean_spectrum", r.omega_0_mean_spectrum);
  h5.attr("/", "fwhm_mean_spectrum", r.fwhm_mean_spectrum);
  h5.attr("/", "Q_mean_spectrum", r.Q_mean_spectrum);
  h5.attr("/", "peaks_resolved", r.peaks_resolved);
  h5.attr("/", "drift_max_over_a0", r.drift_max_over_a0);
  h5.attr("/", "drift_over_a0", r.drift_over_a0.value);
  h5.attr("/", "drift_over_a0_err", r.drift_over_a0.err);
  h5.attr("/", "inputs", r.inputs);
  h5.attr("/", "code_version", code_version());
  h5.attr("/", "error_kind", r.error_kind);
  write_joint(h5, "joint_", r.joint);
  write_joint(h5, "joint_half_", r.joint_half);
  write_resonance_test(h5, r.resonance_test);
}

// ---- reading

// <name> (finite, or > 0 when `positive`) and <name>_err (finite and >= 0).
core::ValueErr value_err(const H5Reader& h, const std::string& name, bool positive = false) {
  core::ValueErr v{positive ? positive_attr(h, "/", name) : finite_attr(h, "/", name),
                   finite_attr(h, "/", name + "_err")};
  if (v.err < 0)
    throw InputError(h.path() + ": attribute " + name + "_err = " + num(v.err) +
                     ": a standard error must be >= 0");
  return v;
}

// An oscillator mean: NaN (value and error) when too few fits converged for one
// (analysis::min_converged_fits: 2, or 1 of a single seed), else as value_err.
core::ValueErr fitted_value_err(const H5Reader& h, const std::string& name, bool none,
                                bool positive = false) {
  if (none && std::isnan(h.attr_double("/", name)) && std::isnan(h.attr_double("/", name + "_err")))
    return {std::nan(""), std::nan("")};
  return value_err(h, name, positive);
}

void read_lfo_spectrum(const H5Reader& h, core::LfoRecord& r) {
  r.omega = finite_column(h, "spectrum/omega", 0);
  if (r.omega.size() < 2) throw InputError(h.path() + ": spectrum/omega: fewer than 2 bins");
  r.psd = finite_column(h, "spectrum/psd", r.omega.size());
  r.psd_err = finite_column(h, "spectrum/psd_err", r.omega.size());
  r.psd_runs = h.doubles("spectrum/psd_runs");
}

void read_lfo_runs(const H5Reader& h, core::LfoRecord& r) {
  const auto files = h.strings("runs/file");
  r.runs.assign(files.size(), {});
  const auto check = [&](std::size_t n, const char* name) {
    if (n != files.size())
      throw InputError(h.path() + ": runs/" + name + ": " + std::to_string(n) +
                       " values, runs/file has " + std::to_string(files.size()));
  };
  const auto reasons = h.strings("runs/fit_reason");
  check(reasons.size(), "fit_reason");
  for (std::size_t i = 0; i < files.size(); ++i) {
    r.runs[i].file = files[i];
    r.runs[i].fit_reason = reasons[i];
  }
  for (const auto& [name, member] : kRunDoubles) {
    const auto v = h.doubles(std::string("runs/") + name);
    check(v.size(), name);
    for (std::size_t i = 0; i < v.size(); ++i) r.runs[i].*member = v[i];
  }
  for (const auto& [name, member] : kRunInts) {
    const auto v = h.int64s(std::string("runs/") + name);
    check(v.size(), name);
    for (std::size_t i = 0; i < v.size(); ++i) r.runs[i].*member = v[i];
  }
}

// A flag attribute: 0 or 1.
std::int64_t flag_attr(const H5Reader& h, const std::string& name) {
  const auto v = h.attr_int("/", name);
  if (v != 0 && v != 1)
    throw InputError(h.path() + ": attribute " + name + " = " + std::to_string(v) +
                     ": must be 0 or 1");
  return v;
}

// A joint fit: its flags, and for a converged fit omega_0, gamma, s_osc > 0 with finite errors
// >= 0; every other value may be NaN (a component absent, a fit that failed).
core::LfoJointFit read_joint(const H5Reader& h, const std::string& prefix) {
  core::LfoJointFit j;
  for (const auto& [name, member] : kJointValues)
    j.*member = {h.attr_double("/", prefix + name), h.attr_double("/", prefix + name + "_err")};
  for (const auto& [name, member] : kJointDoubles) j.*member = h.attr_double("/", prefix + name);
  for (const auto& [name, member] : kJointInts) j.*member = h.attr_int("/", prefix + name);
  j.reason = h.attr_string("/", prefix + "reason");
  flag_attr(h, prefix + "converged");
  flag_attr(h, prefix + "at_bound");
  if (j.converged)
    for (const auto& [name, v] : {std::pair<const char*, core::ValueErr>{"omega_0", j.omega_0},
                                  {"gamma", j.gamma},
                                  {"s_osc", j.s_osc}})
      if (!(v.value > 0) || !std::isfinite(v.value) || !(v.err >= 0) || !std::isfinite(v.err))
        throw InputError(h.path() + ": attribute " + prefix + name + " = " + num(v.value) + " +- " +
                         num(v.err) + ": a converged joint fit needs a value > 0 " +
                         "with a finite error >= 0");
  return j;
}

core::LfoResonanceTest read_resonance_test(const H5Reader& h) {
  core::LfoResonanceTest t;
  t.statistic = h.attr_double("/", "lr_statistic");
  t.p_value = h.attr_double("/", "lr_p_value");
  t.alpha = h.attr_double("/", "lr_alpha");
  t.replicates = h.attr_int("/", "lr_replicates");
  t.bootstrap_seed = h.attr_int("/", "lr_bootstrap_seed");
  t.second_resonance = flag_attr(h, "lr_second_resonance");
  t.log_likelihood_one = h.attr_double("/", "lr_log_likelihood_one");
  t.log_likelihood_two = h.attr_double("/", "lr_log_likelihood_two");
  t.omega_0_one = {h.attr_double("/", "lr_omega_0_one"), h.attr_double("/", "lr_omega_0_one_err")};
  t.reference = h.attr_string("/", "lr_reference");
  if (!(t.statistic >= 0))
    throw InputError(h.path() + ": attribute lr_statistic = " + num(t.statistic) + ": need >= 0");
  if (!(t.p_value >= 0 && t.p_value <= 1) && !(std::isnan(t.p_value) && t.replicates == 0))
    throw InputError(h.path() + ": attribute lr_p_value = " + num(t.p_value) +
                     ": need 0 <= p <= 1 (NaN only with lr_replicates = 0)");
  return t;
}

}  // namespace

void write_lfo_h5(const std::string& path, const core::LfoRecord& r) {
  const fs::path csv_dir = csv_folder_beside(path, "lfo", "summary.csv");
  write_lfo_csvs(csv_dir, r);
  H5Writer h5(path);
  write_lfo_attrs(h5, r);
  h5.write("spectrum/omega", r.omega);
  h5.write("spectrum/psd", r.psd);
  h5.write("spectrum/psd_err", r.psd_err);
  h5.write("spectrum/psd_runs", r.psd_runs,
           {static_cast<std::uint64_t>(r.runs.size()), static_cast<std::uint64_t>(r.omega.size())});
  write_lfo_runs(h5, r);
  h5.commit();
}

core::LfoRecord read_lfo_h5(const std::string& path) try {
  const H5Reader h(path);
  core::LfoRecord r;
  r.d = positive_attr(h, "/", "d");
  r.N = h.attr_int("/", "N");
  r.n_seeds = h.attr_int("/", "n_seeds");
  r.peaks_resolved = h.attr_int("/", "peaks_resolved");
  r.family = h.attr_string("/", "family");
  r.fits_converged = h.attr_int("/", "fits_converged");
  const bool none = r.fits_converged < std::min<std::int64_t>(2, r.n_seeds);
  r.a_0 = value_err(h, "a_0", true);
  r.omega_0 = fitted_value_err(h, "omega_0", none, true);
  r.fwhm = value_err(h, "fwhm");
  // gamma and Q also NaN where every converged fit is a line narrower than the resolution
  r.Q = fitted_value_err(h, "Q", true);
  r.gamma = fitted_value_err(h, "gamma", true, true);
  r.s_osc = fitted_value_err(h, "s_osc", none, true);
  r.s_slow = fitted_value_err(h, "s_slow", none);
  r.omega_peak = value_err(h, "omega_peak", true);
  r.Q_peak = value_err(h, "Q_peak");
  r.segment_choice = h.attr_string("/", "segment_choice");
  r.code_version = h.attr_string("/", "code_version");
  r.error_kind = h.attr_string("/", "error_kind");
  r.inputs = h.attr_strings("/", "inputs");
  for (const auto& [name, v] : {std::pair<const char*, double*>{"l", &r.l},
                                {"omega_d", &r.omega_d},
                                {"segment", &r.segment},
                                {"segment_pilot", &r.segment_pilot},
                                {"bins_per_gamma", &r.bins_per_gamma},
                                {"omega_peak_err_floor", &r.omega_peak_err_floor},
                                {"fit_chi2_dof_max", &r.fit_chi2_dof_max},
                                {"dt", &r.dt},
                                {"d_omega", &r.d_omega},
                                {"omega_lo", &r.omega_lo},
                                {"omega_hi", &r.omega_hi},
                                {"a_0_err_within", &r.a_0_err_within},
                                {"omega_0_err_floor", &r.omega_0_err_floor},
                                {"omega_0_mean_spectrum", &r.omega_0_mean_spectrum},
                                {"fwhm_mean_spectrum", &r.fwhm_mean_spectrum},
                                {"Q_mean_spectrum", &r.Q_mean_spectrum},
                                {"drift_max_over_a0", &r.drift_max_over_a0},
                                {"drift_over_a0", &r.drift_over_a0.value},
                                {"drift_over_a0_err", &r.drift_over_a0.err}})
    *v = h.attr_double("/", name);  // drift_over_a0_err is NaN with one seed
  r.segment_samples = h.attr_int("/", "segment_samples");
  r.segments = h.attr_int("/", "segments");
  read_lfo_spectrum(h, r);
  read_lfo_runs(h, r);
  r.joint = read_joint(h, "joint_");
  r.joint_half = read_joint(h, "joint_half_");
  r.resonance_test = read_resonance_test(h);
  return r;
} catch (const InputError& e) {
  rethrow_for_kind(e, path, FileKind::lfo_h5);  // another stage's file says what it is
}

}  // namespace io
