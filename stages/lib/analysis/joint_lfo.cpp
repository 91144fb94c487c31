// The joint oscillator fit of one S_d in the lfo reduction (analysis/lfo.h, joint_lfo).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/joint_oscillator.h"
#include "analysis/lfo.h"
#include "analysis/statistics.h"
#include "core/number_text.h"

namespace analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string num(double x) {
  return core::number_text(x, 6);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The start: the median of the converged per-seed fits' omega_0 and gamma, else the mean
// spectrum's peak (its FWHM less the Hann window's widening, as start_from_peak).
JointStart joint_start(const std::vector<RunLfo>& runs, const core::LfoRecord& o) {
  std::vector<double> w, g;
  for (const auto& r : runs)
    if (r.fit.converged && r.fit.omega_0 > 0 && r.fit.gamma > 0)
      w.push_back(r.fit.omega_0), g.push_back(r.fit.gamma);
  if (!w.empty()) return {median(w), median(g)};
  const double fwhm = std::isfinite(o.fwhm_mean_spectrum) ? o.fwhm_mean_spectrum : 4 * o.d_omega;
  return {o.omega_0_mean_spectrum, std::max(fwhm - 1.44 * o.d_omega, 2 * o.d_omega)};
}

// The windows, whole or their first halves.
std::vector<SeriesView> windows(const std::vector<RunLfo>& runs, bool half) {
  std::vector<SeriesView> v;
  for (const auto& r : runs) {
    const std::span<const double> x(r.window);
    v.push_back({half ? x.first(x.size() / 2) : x, r.dt});
  }
  return v;
}

double shortest_window(const std::vector<SeriesView>& v) {
  double T = std::numeric_limits<double>::infinity();
  for (const auto& s : v) T = std::min(T, static_cast<double>(s.x.size()) * s.dt);
  return T;
}

// a_0 of every window (sample standard deviation) over the seeds.
core::ValueErr seed_a_0(const std::vector<SeriesView>& v) {
  std::vector<double> a;
  for (const auto& s : v) a.push_back(std::sqrt(variance(s.x)));
  const auto e = mean_over_replicas(a);
  return {e.value, v.size() > 1 ? e.err : nan};
}

core::LfoJointFit record_of(const JointFit& f, double t_window, const core::ValueErr& a_0) {
  core::LfoJointFit o;
  o.t_window = t_window;
  o.omega_0 = {f.omega_0, f.omega_0_err};
  o.gamma = {f.gamma, f.gamma_err};
  o.Q = {f.Q, f.Q_err};
  o.s_osc = {f.s_osc, f.s_osc_err};
  o.s_slow = {f.s_slow, f.s_slow_err};
  o.s_ou = {f.s_ou, f.s_ou_err};
  o.s_res = {f.s_res, f.s_res_err};
  o.s_floor = {f.s_floor, f.s_floor_err};
  o.nu = f.s_ou > 0 ? core::ValueErr{f.nu, f.nu_err} : core::ValueErr{nan, nan};
  o.omega_s = {f.omega_s, f.omega_s_err};
  o.gamma_s = {f.gamma_s, f.gamma_s_err};
  o.Q_s = {f.Q_s, f.Q_s_err};
  o.a_0 = a_0;
  o.log_likelihood = f.log_likelihood;
  o.chi2_dof = f.chi2_dof;
  o.deviance_per_bin = f.deviance_per_bin;
  o.chi2_dof_max = f.chi2_dof_max;
  o.omega_fit_hi = f.omega_fit_hi;
  o.bins = static_cast<std::int64_t>(f.bins);
  o.free_parameters = static_cast<std::int64_t>(f.free_parameters);
  o.iterations = f.iterations;
  o.converged = f.converged ? 1 : 0;
  o.at_bound = f.at_bound ? 1 : 0;
  o.reason = f.reason;
  return o;
}

// The band of the one-resonance fit over these windows: refitted until the band its own result
// sets is the band it was fitted in (within 10 %, at most 4 fits), as lfo's per-seed fits.
JointOptions settle_band(const std::vector<SeriesView>& v, const JointStart& start, double omega_hi,
                         bool& leaky) {
  const double T = shortest_window(v), dt = v.front().dt;
  JointOptions opt;
  opt.omega_max = lfo_band_top(T, dt, omega_hi, {start.omega_0, start.gamma}, leaky);
  for (int pass = 0; pass < 4; ++pass) {
    const JointFit f = fit_joint_oscillator(v, start, opt);
    if (!(f.omega_0 > 0) || !(f.gamma > 0) || !std::isfinite(f.gamma)) break;
    bool next_leaky = false;
    const double top = lfo_band_top(T, dt, omega_hi, {f.omega_0, f.gamma}, next_leaky);
    if (std::abs(top / opt.omega_max - 1) <= 0.1) break;
    opt.omega_max = top;
    leaky = next_leaky;
  }
  return opt;
}

std::string summary(const std::string& what, const JointFit& f) {
  std::string s = what + ": omega_0 = " + num(f.omega_0) + " +- " + num(f.omega_0_err) +
                  ", gamma = " + num(f.gamma) + " +- " + num(f.gamma_err) +
                  ", s_osc = " + num(f.s_osc) + " +- " + num(f.s_osc_err) +
                  ", s_slow = " + num(f.s_slow) + " +- " + num(f.s_slow_err);
  if (f.second_resonance)
    s += " (omega_s = " + num(f.omega_s) + " +- " + num(f.omega_s_err) + ", Q_s = " + num(f.Q_s) +
         ")";
  s += ", chi2/dof " + num(f.chi2_dof) + " (largest seed's " + num(f.chi2_dof_max) + ") over " +
       std::to_string(f.bins) + " bins up to omega = " + num(f.omega_fit_hi);
  if (!f.converged)
    s += "; not converged: " + f.reason;
  else if (f.at_bound)
    s += "; at a bound: " + f.reason;
  return s;
}

void test_record(const ResonanceTest& t, const ResonanceTestOptions& opt, core::LfoRecord& o) {
  auto& r = o.resonance_test;
  r.alpha = opt.alpha;
  r.statistic = t.statistic;
  r.p_value = t.p_value;
  r.replicates = t.replicates;
  r.bootstrap_seed = static_cast<std::int64_t>(opt.seed);
  r.second_resonance = t.second_resonance ? 1 : 0;
  r.log_likelihood_one = t.one.log_likelihood;
  r.log_likelihood_two = t.two.log_likelihood;
  r.omega_0_one = {t.one.omega_0, t.one.omega_0_err};
  r.reference = t.reference;
}

// The same model over the first half of every window, started from the whole window's fit;
// a window too short for it leaves the half fit unconverged with the reason.
void half_window(const std::vector<RunLfo>& runs, const JointFit& whole, double omega_hi,
                 core::LfoRecord& o, std::vector<std::string>& notes) {
  const auto v = windows(runs, true);
  const double T = shortest_window(v);
  bool leaky = false;
  JointOptions opt;
  opt.second_resonance = whole.second_resonance;
  const JointStart s{whole.omega_0, whole.gamma};
  try {
    if (!(s.omega_0 > 0) || !(s.gamma > 0)) throw std::invalid_argument("no whole-window fit");
    opt.omega_max = lfo_band_top(T, v.front().dt, omega_hi, {s.omega_0, s.gamma}, leaky);
    const JointFit f = fit_joint_oscillator(v, s, opt);
    o.joint_half = record_of(f, T, seed_a_0(v));
    notes.push_back(summary("joint fit, first half of the window", f));
  } catch (const std::invalid_argument& e) {
    o.joint_half = record_of(JointFit{}, T, seed_a_0(v));
    o.joint_half.converged = 0;
    o.joint_half.reason = std::string("no fit of the first halves: ") + e.what();
    for (auto* x :
         {&o.joint_half.omega_0, &o.joint_half.gamma, &o.joint_half.Q, &o.joint_half.s_osc,
          &o.joint_half.s_slow, &o.joint_half.s_ou, &o.joint_half.s_res, &o.joint_half.s_floor,
          &o.joint_half.nu, &o.joint_half.omega_s, &o.joint_half.gamma_s, &o.joint_half.Q_s})
      *x = {nan, nan};
    notes.push_back("warning: " + o.joint_half.reason);
  }
}

}  // namespace

void joint_lfo(const std::vector<RunLfo>& runs, const LfoOptions& opt, core::LfoRecord& o,
               std::vector<std::string>& notes) {
  const auto v = windows(runs, false);
  const JointStart start = joint_start(runs, o);
  const double omega_hi = runs.front().omega_hi;
  bool leaky = false;
  ResonanceTest t;
  ResonanceTestOptions to;
  to.replicates = opt.bootstrap;
  to.exceedances = 5;
  to.seed = opt.bootstrap_seed;
  try {
    const JointOptions band = settle_band(v, start, omega_hi, leaky);
    t = test_second_resonance(v, start, band, to);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the joint oscillator fit of " + runs.front().file + " .. " +
                                runs.back().file + ": " + e.what());
  }
  if (leaky)
    notes.push_back(
        "warning: the joint fit's band reaches beyond the window's end-leak limit "
        "to hold 16 Fourier bins");
  test_record(t, to, o);
  const JointFit& kept = t.kept();
  o.joint = record_of(kept, shortest_window(v), o.a_0);
  notes.push_back(summary("joint fit, one resonance", t.one));
  notes.push_back(summary("joint fit, two resonances", t.two));
  notes.push_back("second resonance: T = 2 (l_two - l_one) = " + num(t.statistic) +
                  ", p = " + num(t.p_value) + " (" + t.reference +
                  "): " + (t.second_resonance ? "kept" : "not kept"));
  if (!kept.converged)
    notes.push_back("warning: the joint oscillator fit did not converge: " + kept.reason);
  half_window(runs, kept, omega_hi, o, notes);
}

}  // namespace analysis
