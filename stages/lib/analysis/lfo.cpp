#include "analysis/lfo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/powerlaw_fit.h"
#include "analysis/statistics.h"
#include "core/number_text.h"

namespace analysis {

namespace {

constexpr double pi = std::numbers::pi;

std::string num(double x) {
  return core::number_text(x, 6);
}

[[noreturn]] void bad(const std::string& message) {
  throw std::invalid_argument(message);
}

// The index of the first sample of the measurement window t >= t_eq.
std::size_t window_start(std::span<const double> t, double t_eq) {
  std::size_t i0 = 0;
  while (i0 < t.size() && t[i0] < t_eq - 1e-9 * std::max(1.0, std::abs(t_eq))) ++i0;
  return i0;
}

// The window's samples must be finite and uniformly spaced; returns the spacing.
double check_window(const std::string& file, std::span<const double> t, std::span<const double> x,
                    std::size_t i0, double t_eq) {
  const std::size_t n = x.size();
  if (n < 2)
    bad(file + ": observables/z_cm: " + std::to_string(n) + " samples at t >= t_eq = " + num(t_eq) +
        "; need a window");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]))
      bad(file + ": observables/z_cm: sample at t = " + num(t[i0 + i]) + " is " + num(x[i]) +
          "; every sample must be finite");
  const double dt = (t.back() - t[i0]) / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(t[i0 + i] - t[i0] - static_cast<double>(i) * dt) > 1e-3 * dt)
      bad(file + ": observables/z_cm/time: sample " + std::to_string(i0 + i) +
          " at t = " + num(t[i0 + i]) + " is off the uniform grid of step " + num(dt) +
          "; the spectrum needs uniform sampling");
  return dt;
}

// Welch segment samples for the run's sampling, checked against the window's length.
std::size_t segment_samples(const std::string& file, const RunLfo& r, std::size_t n, double t_eq,
                            const LfoOptions& opt) {
  const auto M = static_cast<std::size_t>(std::llround(opt.segment / r.dt));
  if (M < 4)
    bad("--segment " + num(opt.segment) + ": " + std::to_string(M) +
        " samples at dt = " + num(r.dt) + " (" + file + "); need at least 4 samples");
  if (n < M)
    bad(file + ": observables/z_cm: the window t >= t_eq = " + num(t_eq) + " holds " +
        std::to_string(n) + " samples (" + num(r.t_window) +
        " time units), too short for one Welch segment of " + std::to_string(M) +
        " samples (--segment " + num(opt.segment) + ")");
  return M;
}

// The search band [omega_lo, omega_hi] of the run, checked against the sampling. The default
// top stays below the drive's response at omega_d; a run without a drive (a floor at rest or
// the thermal floor, omega_d = 0) has none to avoid, and searches up to the Nyquist frequency
// (the fit's band is set by the resonance anyway, lfo_band_top).
void set_band(const std::string& file, RunLfo& r, const LfoOptions& opt) {
  const double nyquist = pi / r.dt;
  r.omega_hi = opt.omega_hi > 0 ? opt.omega_hi : r.omega_d > 0 ? r.omega_d / 2 : nyquist;
  if (r.omega_hi <= opt.omega_lo || r.omega_hi > nyquist)
    bad(file + ": search band [" + num(opt.omega_lo) + ", " + num(r.omega_hi) +
        "]: need omega_lo < omega_hi <= pi/dt = " + num(nyquist));
}

Peak band_peak(const std::string& file, const Spectrum& spectrum, double omega_lo,
               double omega_hi) {
  try {
    return find_peak(spectrum, omega_lo, omega_hi);
  } catch (const std::invalid_argument& e) {
    bad(file + ": " + e.what() + "; use a longer --segment or a wider band");
  }
}

// The Welch peak of the run's spectrum in its search band, with the warnings it deserves.
void find_run_peak(RunLfo& r, const LfoOptions& opt, std::vector<std::string>& notes) {
  const std::string& file = r.file;
  r.peak = band_peak(file, r.spectrum, opt.omega_lo, r.omega_hi);
  if (!std::isfinite(r.peak.fwhm))
    bad(file + ": the z_cm spectrum's peak at omega = " + num(r.peak.omega0) +
        " has no half-maximum crossing on either side; no width can be given");
  if (!r.peak.resolved)
    notes.push_back("warning: " + file +
                    ": no resolved peak in the band: no local maximum reaches half of the "
                    "highest bin, at omega = " +
                    num(r.peak.omega0) + "; omega_peak is that bin");
  else if (!r.peak.interpolated)
    notes.push_back("warning: " + file + ": the peak at omega = " + num(r.peak.omega0) +
                    " could not be interpolated; omega_peak is its bin centre");
}

double fit_band_top(const RunLfo& r, const OscillatorStart& s, bool& leaky) {
  return lfo_band_top(r.t_window, r.dt, r.omega_hi, s, leaky);
}

// The oscillator fit of the window. The band depends on the resonance it is to hold, so the fit
// is repeated until the band set by its own result is the band it was fitted in (within 10 %):
// the pilot Welch peak of short segments often sits in the slow band below the oscillation, and
// a band of three times that frequency cuts the real peak off (the fit then ends on the band's
// edge). At most kBandPasses fits.
void fit_run(RunLfo& r, std::span<const double> x, const LfoOptions& opt) {
  constexpr int kBandPasses = 4;
  const Peak pilot = band_peak(r.file, r.spectrum, opt.omega_lo, r.omega_hi);
  r.start = start_from_peak(r.spectrum, pilot);
  OscillatorStart s = r.start;
  bool leaky = false;
  OscillatorOptions o;
  o.omega_max = fit_band_top(r, s, leaky);
  for (int pass = 0; pass < kBandPasses; ++pass) {
    try {
      r.fit = fit_oscillator(x, r.dt, s, o);
    } catch (const std::invalid_argument& e) {
      bad(r.file + ": observables/z_cm: " + e.what());
    }
    if (!(r.fit.omega_0 > 0) || !(r.fit.gamma > 0) || !std::isfinite(r.fit.gamma)) break;
    s = {r.fit.omega_0, r.fit.gamma};
    bool next_leaky = false;
    const double top = fit_band_top(r, s, next_leaky);
    if (std::abs(top / o.omega_max - 1) <= 0.1) break;
    o.omega_max = top;
    leaky = next_leaky;
  }
  if (leaky)
    r.notes.push_back("warning: " + r.file +
                      ": the oscillator fit's band reaches omega = " + num(o.omega_max) +
                      ", beyond the window's end-leak limit, to hold 16 Fourier bins");
  if (!r.fit.converged)
    r.notes.push_back(
        "warning: " + r.file + ": the oscillator fit did not converge: " + r.fit.reason +
        "; its values are kept, flagged converged = 0" + (r.fit.at_bound ? ", at_bound = 1" : "") +
        ", and left out of the S_d's means");
}

}  // namespace

double lfo_band_top(double t_window, double dt, double omega_hi, const OscillatorStart& s,
                    bool& leaky) {
  const double leak_top = leakage_band_top(s.omega_0, s.gamma, t_window);
  const double sixteen_bins = 16.5 * 2 * pi / (t_window + dt);
  leaky = leak_top < sixteen_bins;
  return std::min(omega_hi, std::max(leak_top, sixteen_bins));
}

std::size_t min_converged_fits(std::size_t seeds) {
  return std::min<std::size_t>(seeds, 2);
}

std::string check_lfo_options(const LfoOptions& opt) {
  if (!(opt.segment > 0) || !std::isfinite(opt.segment))
    return "--segment " + num(opt.segment) + ": need a segment length > 0";
  if (!(opt.omega_lo >= 0) || !std::isfinite(opt.omega_lo))
    return "--omega-lo " + num(opt.omega_lo) + ": need omega_lo >= 0";
  if (!(opt.omega_hi >= 0) || !std::isfinite(opt.omega_hi))
    return "--omega-hi " + num(opt.omega_hi) + ": need omega_hi > 0";
  if (opt.bootstrap < 0 || opt.bootstrap > 9999)
    return "--bootstrap " + std::to_string(opt.bootstrap) + ": need 0 .. 9999 replicates";
  return "";
}

RunLfo analyse_run_lfo(const std::string& file, std::span<const double> t,
                       std::span<const double> z, double t_eq, double omega_d,
                       const LfoOptions& opt) {
  if (t.size() != z.size())
    bad(file + ": observables/z_cm: " + std::to_string(z.size()) + " values but " +
        std::to_string(t.size()) + " times");
  RunLfo r;
  r.file = file;
  r.omega_d = omega_d;
  const std::size_t i0 = window_start(t, t_eq);
  const std::span<const double> x = z.subspan(i0);
  const std::size_t n = x.size();
  r.dt = check_window(file, t, x, i0, t_eq);
  r.t_window = t.back() - t[i0];
  const std::size_t M = segment_samples(file, r, n, t_eq, opt);
  r.z_mean = mean(x);
  r.a_0 = std::sqrt(variance(x));
  if (!(r.a_0 > 1e-12 * std::max(std::abs(r.z_mean), 1e-300)))
    bad(file + ": observables/z_cm: constant over the window (mean " + num(r.z_mean) +
        ", standard deviation " + num(r.a_0) + "); no oscillation to analyse");
  std::vector<double> dev2(n);
  for (std::size_t i = 0; i < n; ++i) dev2[i] = (x[i] - r.z_mean) * (x[i] - r.z_mean);
  r.a_0_err_blocked = mean_blocked(dev2).err / (2 * r.a_0);
  r.drift = quarter_drift(x);
  set_band(file, r, opt);
  r.spectrum = welch_psd(x, r.dt, M);  // the pilot, replaced in reduce_lfo
  fit_run(r, x, opt);
  r.window.assign(x.begin(), x.end());
  const auto& f = r.fit;
  r.notes.push_back(file + ": " + std::to_string(n) + " samples: a_0 = " + num(r.a_0) +
                    ", oscillator fit omega_0 = " + num(f.omega_0) + " +- " + num(f.omega_0_err) +
                    ", gamma = " + num(f.gamma) + " +- " + num(f.gamma_err) + ", Q = " + num(f.Q) +
                    " +- " + num(f.Q_err) + ", s_osc = " + num(f.s_osc) +
                    ", s_slow = " + num(f.s_slow) + ", chi2/dof = " + num(f.chi2_dof) + " over " +
                    std::to_string(f.bins) + " bins (started at omega_0 = " + num(r.start.omega_0) +
                    ", gamma = " + num(r.start.gamma) + ")");
  return r;
}

namespace {

// The runs of one S_d must agree on the system and on the sampling.
void check_same_system(const std::vector<RunLfo>& runs) {
  const RunLfo& a = runs.front();
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const RunLfo& b = runs[i];
    if (b.d != a.d || b.N != a.N || b.l != a.l || b.omega_d != a.omega_d)
      bad(b.file + ": system d = " + num(b.d) + ", N = " + std::to_string(b.N) +
          ", l = " + num(b.l) + ", omega_d = " + num(b.omega_d) + " differs from " + a.file +
          " (d = " + num(a.d) + ", N = " + std::to_string(a.N) + ", l = " + num(a.l) +
          ", omega_d = " + num(a.omega_d) + "): give the seeds of one S_d");
    if (std::abs(b.dt - a.dt) > 1e-9 * a.dt)
      bad(b.file + ": sampling dt = " + num(b.dt) + " differs from " + a.file +
          " (dt = " + num(a.dt) + "); the spectra cannot be averaged");
    for (std::size_t k = 0; k < i; ++k)
      if (runs[k].seed == b.seed)
        bad(b.file + ": seed " + std::to_string(b.seed) + " repeats " + runs[k].file +
            "; the replicas must be independent");
  }
}

// One Welch segment for all seeds: the sharpest fitted peak (smallest gamma among the converged
// fits, else the pilot's starting gamma) resolved by 5 bins, within the shortest window.
void welch_peaks(std::vector<RunLfo>& runs, const LfoOptions& opt, core::LfoRecord& o,
                 std::vector<std::string>& notes) {
  double gamma = std::numeric_limits<double>::infinity(), gamma_start = gamma;
  std::size_t n = runs.front().window.size();
  for (const auto& r : runs) {
    if (r.fit.converged) gamma = std::min(gamma, r.fit.gamma);
    gamma_start = std::min(gamma_start, r.start.gamma);
    n = std::min(n, r.window.size());
  }
  const bool from_fit = std::isfinite(gamma);
  const SegmentChoice c = choose_welch_segment(from_fit ? gamma : gamma_start, runs.front().dt, n);
  o.segment = static_cast<double>(c.samples) * runs.front().dt;
  o.segment_samples = static_cast<std::int64_t>(c.samples);
  o.segments = static_cast<std::int64_t>(c.segments);
  o.bins_per_gamma = c.bins_per_gamma;
  o.segment_choice =
      std::string(from_fit ? "" : "no converged fit, from the starting gamma: ") + c.reason;
  notes.push_back("Welch segment " + num(o.segment) + " (" + std::to_string(c.samples) +
                  " samples): " + o.segment_choice);
  if (c.capped) notes.push_back("warning: the Welch peak is resolved by fewer than 5 bins");
  for (auto& r : runs) {
    r.spectrum = welch_psd(r.window, r.dt, c.samples);
    find_run_peak(r, opt, notes);
  }
}

template <class Get>
core::ValueErr over_seeds(const std::vector<RunLfo>& runs, Get get) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(get(r));
  const auto e = mean_over_replicas(v);
  return {e.value, e.err};
}

// A fitted value over the runs given (the converged ones): the mean, with the larger of the
// seeds' standard error and the pooled fit error sqrt(sum sigma_i^2) / R (non-finite fit errors,
// of a singular fit, count as 0), so that seeds agreeing by chance, or a single seed, do not
// make the value exact. NaN (value and error) for no run.
template <class Get, class GetErr>
core::ValueErr fitted_over_seeds(const std::vector<const RunLfo*>& runs, Get get, GetErr get_err,
                                 double* pooled_out = nullptr) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (runs.empty()) {
    if (pooled_out) *pooled_out = nan;
    return {nan, nan};
  }
  std::vector<double> values;
  double pooled = 0;
  for (const RunLfo* r : runs) {
    values.push_back(get(*r));
    const double e = get_err(*r);
    if (std::isfinite(e)) pooled += e * e;
  }
  const auto m = mean_over_replicas(values);
  pooled = std::sqrt(pooled) / static_cast<double>(runs.size());
  if (pooled_out) *pooled_out = pooled;
  return {m.value, std::max(m.err, pooled)};
}

// The seed-averaged spectrum (written up to max(omega_hi, 1.25 omega_d)) and its peak.
void mean_spectrum(const std::vector<RunLfo>& runs, const LfoOptions& opt, core::LfoRecord& o) {
  const RunLfo& first = runs.front();
  const auto& s0 = first.spectrum;
  const double w_out = std::max(first.omega_hi, 1.25 * first.omega_d);
  std::size_t B = 0;
  while (B < s0.omega.size() && s0.omega[B] <= w_out) ++B;
  Spectrum mean_spec = s0;
  std::vector<double> psd_err(s0.psd.size());
  for (std::size_t k = 0; k < s0.psd.size(); ++k) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r.spectrum.psd[k]);
    const auto e = mean_over_replicas(v);
    mean_spec.psd[k] = e.value;
    psd_err[k] = e.err;
  }
  for (const auto& r : runs)
    o.psd_runs.insert(o.psd_runs.end(), r.spectrum.psd.begin(),
                      r.spectrum.psd.begin() + static_cast<long>(B));
  const auto mp = find_peak(mean_spec, opt.omega_lo, first.omega_hi);
  o.omega_0_mean_spectrum = mp.omega0;
  o.fwhm_mean_spectrum = mp.fwhm;
  o.Q_mean_spectrum = mp.Q;
  o.omega.assign(s0.omega.begin(), s0.omega.begin() + static_cast<long>(B));
  o.psd.assign(mean_spec.psd.begin(), mean_spec.psd.begin() + static_cast<long>(B));
  psd_err.resize(B);
  o.psd_err = psd_err;
}

// The runs whose oscillator fit converged to an interior optimum: only they enter the fitted
// means. An unconverged fit (an optimum on a bound, a singular information) has no meaningful
// omega_0 or gamma, and one such value in a mean of three makes it absurd. Fewer than
// min_converged_fits(R) of them: the fitted means are NaN (the claims that need them are
// inconclusive).
// With width: only the fits whose gamma is off its bounds (gamma and Q are measured).
std::vector<const RunLfo*> converged_fits(const std::vector<RunLfo>& runs, bool width = false) {
  std::vector<const RunLfo*> c;
  for (const auto& r : runs)
    if (r.fit.converged && !(width && r.fit.at_bound)) c.push_back(&r);
  if (c.size() < min_converged_fits(runs.size())) c.clear();
  return c;
}

void fit_means(const std::vector<RunLfo>& runs, core::LfoRecord& o) {
  const auto ok = converged_fits(runs), resolved = converged_fits(runs, true);
  o.omega_0 = fitted_over_seeds(
      ok, [](const RunLfo& r) { return r.fit.omega_0; },
      [](const RunLfo& r) { return r.fit.omega_0_err; }, &o.omega_0_err_floor);
  o.gamma = fitted_over_seeds(
      resolved, [](const RunLfo& r) { return r.fit.gamma; },
      [](const RunLfo& r) { return r.fit.gamma_err; });
  o.Q = fitted_over_seeds(
      resolved, [](const RunLfo& r) { return r.fit.Q; },
      [](const RunLfo& r) { return r.fit.Q_err; });
  o.s_osc = fitted_over_seeds(
      ok, [](const RunLfo& r) { return r.fit.s_osc; },
      [](const RunLfo& r) { return r.fit.s_osc_err; });
  o.s_slow = fitted_over_seeds(
      ok, [](const RunLfo& r) { return r.fit.s_slow; },
      [](const RunLfo& r) { return r.fit.s_slow_err; });
  for (const auto& r : runs) {
    o.fits_converged += r.fit.converged ? 1 : 0;
    o.fit_chi2_dof_max = std::max(o.fit_chi2_dof_max, r.fit.chi2_dof);
  }
}

void seed_means(const std::vector<RunLfo>& runs, core::LfoRecord& o) {
  const RunLfo& first = runs.front();
  const std::size_t R = runs.size();
  o.a_0 = over_seeds(runs, [](const RunLfo& r) { return r.a_0; });
  fit_means(runs, o);
  o.omega_peak = over_seeds(runs, [](const RunLfo& r) { return r.peak.omega0; });
  // A peak located on the bin grid is uncertain by at least the quantisation error of one bin,
  // d_omega / sqrt(12) per run: seeds that agree to the bin do not make omega_peak exact.
  o.omega_peak_err_floor = first.spectrum.d_omega / std::sqrt(12.0 * static_cast<double>(R));
  o.omega_peak.err = std::max(o.omega_peak.err, o.omega_peak_err_floor);
  o.fwhm = over_seeds(runs, [](const RunLfo& r) { return r.peak.fwhm; });
  o.Q_peak = over_seeds(runs, [](const RunLfo& r) { return r.peak.Q; });
  // A relaxing bed drifts the same way in every seed; noise averages out over seeds.
  o.drift_over_a0 = over_seeds(runs, [](const RunLfo& r) { return r.drift / r.a_0; });
  if (R == 1) o.drift_over_a0.err = std::nan("");
  o.error_kind =
      "replicas (fitted values: over the converged fits, at least their pooled fit error)";
  if (R == 1) {
    o.a_0.err = first.a_0_err_blocked;
    o.error_kind =
        "single seed: blocking for a_0, the fit's errors for the fitted values, none for the rest";
  }
  double within = 0, drift_max = 0;
  for (const auto& r : runs) {
    within += r.a_0_err_blocked * r.a_0_err_blocked;
    drift_max = std::max(drift_max, std::abs(r.drift) / r.a_0);
    o.peaks_resolved += (r.peak.resolved && r.peak.interpolated) ? 1 : 0;
  }
  o.a_0_err_within = std::sqrt(within) / static_cast<double>(R);
  o.drift_max_over_a0 = drift_max;
}

core::LfoRun run_row(const RunLfo& r) {
  core::LfoRun w;
  w.file = r.file;
  w.seed = static_cast<std::int64_t>(r.seed);
  w.a_0 = r.a_0;
  w.a_0_err_blocked = r.a_0_err_blocked;
  const auto& f = r.fit;
  w.omega_0 = f.omega_0;
  w.omega_0_err = f.omega_0_err;
  w.gamma = f.gamma;
  w.gamma_err = f.gamma_err;
  w.Q = f.Q;
  w.Q_err = f.Q_err;
  w.s_osc = f.s_osc;
  w.s_osc_err = f.s_osc_err;
  w.s_slow = f.s_slow;
  w.s_slow_err = f.s_slow_err;
  w.s_floor = f.s_floor;
  w.nu = f.nu;
  w.fit_chi2_dof = f.chi2_dof;
  w.fit_deviance_per_bin = f.deviance_per_bin;
  w.converged = f.converged ? 1 : 0;
  w.at_bound = f.at_bound ? 1 : 0;
  w.fit_reason = f.reason;
  w.omega_peak = r.peak.omega0;
  w.fwhm = r.peak.fwhm;
  w.Q_peak = r.peak.Q;
  w.psd_peak = r.peak.psd_peak;
  w.z_mean = r.z_mean;
  w.t_window = r.t_window;
  w.drift = r.drift;
  w.resolved = r.peak.resolved ? 1 : 0;
  w.interpolated = r.peak.interpolated ? 1 : 0;
  return w;
}

}  // namespace

core::LfoRecord reduce_lfo(std::vector<RunLfo> runs, const LfoOptions& opt,
                           std::vector<std::string>& notes) {
  if (runs.empty()) bad("lfo: no runs");
  check_same_system(runs);
  const RunLfo& first = runs.front();
  core::LfoRecord o;
  o.d = first.d;
  o.N = first.N;
  o.l = first.l;
  o.omega_d = first.omega_d;
  o.family = first.family;
  o.n_seeds = static_cast<std::int64_t>(runs.size());
  o.segment_pilot = opt.segment;
  welch_peaks(runs, opt, o, notes);
  o.dt = first.dt;
  o.d_omega = first.spectrum.d_omega;
  o.omega_lo = opt.omega_lo;
  o.omega_hi = first.omega_hi;
  seed_means(runs, o);
  mean_spectrum(runs, opt, o);
  joint_lfo(runs, opt, o, notes);
  for (const auto& r : runs) {
    o.inputs.push_back(r.file);
    o.runs.push_back(run_row(r));
  }
  return o;
}
namespace {

// The fit inputs: one family, each diameter once, errors usable as weights.
void check_fit_inputs(const std::vector<core::LfoRecord>& sds,
                      const std::vector<std::string>& files) {
  for (std::size_t i = 0; i < sds.size(); ++i) {
    // omega_0 NaN: no converged oscillator mean (lfo's min_converged_fits); that S_d is left
    // out of the oscillator's fits.
    const bool no_oscillator = std::isnan(sds[i].omega_0.value);
    for (const auto& [name, v] : {std::pair<const char*, double>{"a_0_err", sds[i].a_0.err},
                                  {"omega_0_err", no_oscillator ? 1.0 : sds[i].omega_0.err}})
      if (!(v > 0) || !std::isfinite(v))
        bad(files[i] + ": attribute " + name + " = " + num(v) +
            ": need > 0 (the weighted fit needs a standard error" +
            (std::string(name) == "omega_0_err" ? "; run lfo with two or more seeds)" : ")"));
    for (std::size_t k = 0; k < i; ++k) {
      if (sds[i].d == sds[k].d)
        bad(files[i] + ": d = " + num(sds[i].d) + " repeats " + files[k] +
            "; give one LFO.h5 per diameter");
      if (sds[i].family != sds[k].family)
        bad(files[i] + ": family \"" + sds[i].family + "\" differs from " + files[k] + " (\"" +
            sds[k].family + "\"); give one family");
    }
  }
  if (sds.empty()) bad("fit: no LFO.h5 given");
}

core::FitLine line(const PowerLawFit& f) {
  return {f.C,        f.C_err, f.beta,        f.beta_err,    f.cov_lnC_beta,
          f.chi2_dof, f.dof,   f.lnC_err_dof, f.beta_err_dof};
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// The degrees of freedom of an S_d's errors (FitRecord): a_0's from its seeds (one seed: a
// blocked error of at least 8 blocks, 7); a fitted mean's from its converged seeds when their
// scatter set it, infinite when the pooled fit error did (a Fisher information's); gamma's,
// whose pooled floor the record does not keep, from its converged seeds.
double a_0_dof(const core::LfoRecord& s) {
  return s.n_seeds >= 2 ? static_cast<double>(s.n_seeds - 1) : 7.0;
}
double fitted_dof(const core::LfoRecord& s, double err, double floor) {
  const double seeds = static_cast<double>(std::max<std::int64_t>(s.fits_converged - 1, 1));
  return std::isfinite(floor) && !(err > floor) ? kInf : seeds;
}

// a_0 = C d^beta over the diameters d <= kSmallD.
void small_d_fit(core::FitRecord& o) {
  std::vector<double> a, e, dof;
  o.small_d_max = kSmallD;
  for (std::size_t i = 0; i < o.d.size(); ++i)
    if (o.d[i] <= kSmallD * (1 + 1e-12)) {
      o.small_d_diameters.push_back(o.d[i]);
      a.push_back(o.a_0[i]);
      e.push_back(o.a_0_err[i]);
      dof.push_back(o.a_0_err_dof[i]);
    }
  if (o.small_d_diameters.size() < 2) {
    o.small_d_why = std::to_string(o.small_d_diameters.size()) +
                    " diameter(s) with d <= " + core::number_text(kSmallD);
    return;
  }
  try {
    o.small_d = line(fit_power_law(o.small_d_diameters, a, e, dof));
    o.small_d_ok = true;
  } catch (const std::exception& ex) {
    o.small_d_why = ex.what();
  }
}

// A family of one diameter: its table and the mean of omega_0 (its only value), no law
// against d; every fitted number NaN and the reason in power_laws_why, gamma_why, small_d_why.
void no_power_laws(core::FitRecord& o) {
  const double nan = std::nan("");
  const core::FitLine none{nan, nan, nan, nan, nan, nan, 0, nan, nan};
  o.half = o.free = o.omega = o.damping = o.small_d = none;
  o.joint_omega = o.joint_s_osc_law = o.joint_s_slow_law = none;
  if (std::isfinite(o.omega_0.front())) {
    o.omega_mean = {o.omega_0.front(), o.omega_0_err.front()};
    o.omega_mean_err_dof = o.omega_0_err_dof.front();
  } else {
    o.omega_mean_err_dof = nan;  // omega_mean stays 0 +- 0: no converged fit
  }
  if (std::isfinite(o.joint_omega_0.front())) {
    o.joint_omega_mean = {o.joint_omega_0.front(), o.joint_omega_0_err.front()};
    o.joint_omega_mean_err_dof = kInf;
  } else {
    o.joint_omega_mean = {nan, nan};
    o.joint_omega_mean_err_dof = nan;
  }
  o.omega_mean_chi2_dof = o.joint_omega_mean_chi2_dof = nan;
  o.power_laws_ok = false;
  o.power_laws_why =
      "1 diameter (d = " + num(o.d.front()) + "): a power law against d needs at least two";
  o.omega_ok = false;  // no fit against d (the table and omega_mean hold its value)
  o.omega_why = o.gamma_why = o.small_d_why = o.power_laws_why;
  o.joint_omega_why = o.joint_s_osc_why = o.joint_s_slow_why = o.power_laws_why;
  o.joint_omega_ok = o.joint_s_osc_ok = o.joint_s_slow_ok = false;
  o.small_d_max = kSmallD;
}

// The columns x, e (and the errors' dof) of the S_d where x is finite (a converged oscillator
// mean, or joint fit) and, with positive, > 0.
struct Columns {
  std::vector<double> d, x, e, dof;
};
Columns columns_of(const core::FitRecord& o, const std::vector<double>& x,
                   const std::vector<double>& e, const std::vector<double>& dof,
                   bool positive = false) {
  Columns c;
  for (std::size_t i = 0; i < o.d.size(); ++i)
    if (std::isfinite(x[i]) && (!positive || x[i] > 0)) {
      c.d.push_back(o.d[i]);
      c.x.push_back(x[i]);
      c.e.push_back(e[i]);
      c.dof.push_back(dof.empty() ? kInf : dof[i]);
    }
  return c;
}

// x = C d^beta over the columns; ok false, why saying why, when it cannot be made.
void law(const Columns& c, core::FitLine& l, bool& ok, std::string& why, const std::string& what,
         std::vector<std::string>& notes) {
  try {
    l = line(fit_power_law(c.d, c.x, c.e, c.dof));
    ok = true;
  } catch (const std::invalid_argument& e) {
    ok = false;
    why = e.what();
    notes.push_back("warning: no fit of " + what + " against d: " + why);
  }
}

// omega_0 as a weighted mean and against d, and the damping gamma against d, over the S_d with
// a converged oscillator mean; omega_ok / gamma_ok false, with the reason, when they cannot be.
void oscillator_fits(core::FitRecord& o, const std::vector<double>& gamma_dof,
                     std::vector<std::string>& notes) {
  const auto w = columns_of(o, o.omega_0, o.omega_0_err, o.omega_0_err_dof);
  const auto g = columns_of(o, o.gamma, o.gamma_err, gamma_dof);
  for (std::size_t i = 0; i < o.d.size(); ++i)
    if (!std::isfinite(o.omega_0[i]))
      notes.push_back(
          "warning: " + o.inputs[i] +
          ": too few converged oscillator fits; left out of the omega_0 and gamma fits");
  try {
    const auto wm = weighted_mean(w.x, w.e, w.dof);
    o.omega_mean = {wm.value, wm.err};
    o.omega_mean_chi2_dof = wm.chi2_dof;
    o.omega_mean_err_dof = wm.err_dof;
  } catch (const std::invalid_argument& e) {
    o.omega_why = e.what();
    o.omega_mean_err_dof = std::nan("");
  }
  law(w, o.omega, o.omega_ok, o.omega_why, "omega_0", notes);
  // the damping: does the mode's width scale with d, or stay macroscopic?
  law(g, o.damping, o.gamma_ok, o.gamma_why, "gamma", notes);
}

// The joint fits' laws: omega_0 (weighted mean and against d), s_osc and s_slow against d, over
// the S_d whose joint fit converged (the table holds NaN elsewhere); errors from the Fisher
// information, of infinite dof.
void joint_fits(core::FitRecord& o, std::vector<std::string>& notes) {
  const auto w = columns_of(o, o.joint_omega_0, o.joint_omega_0_err, {});
  try {
    const auto wm = weighted_mean(w.x, w.e, w.dof);
    o.joint_omega_mean = {wm.value, wm.err};
    o.joint_omega_mean_chi2_dof = wm.chi2_dof;
    o.joint_omega_mean_err_dof = wm.err_dof;
  } catch (const std::invalid_argument& e) {
    o.joint_omega_mean = {std::nan(""), std::nan("")};
    o.joint_omega_mean_chi2_dof = o.joint_omega_mean_err_dof = std::nan("");
    o.joint_omega_why = e.what();
  }
  law(w, o.joint_omega, o.joint_omega_ok, o.joint_omega_why, "the joint omega_0", notes);
  law(columns_of(o, o.joint_s_osc, o.joint_s_osc_err, {}), o.joint_s_osc_law, o.joint_s_osc_ok,
      o.joint_s_osc_why, "the joint s_osc", notes);
  law(columns_of(o, o.joint_s_slow, o.joint_s_slow_err, {}, true), o.joint_s_slow_law,
      o.joint_s_slow_ok, o.joint_s_slow_why, "the joint s_slow", notes);
  const double nan = std::nan("");
  const core::FitLine none{nan, nan, nan, nan, nan, nan, 0, nan, nan};
  if (!o.joint_omega_ok) o.joint_omega = none;
  if (!o.joint_s_osc_ok) o.joint_s_osc_law = none;
  if (!o.joint_s_slow_ok) o.joint_s_slow_law = none;
}

// The table's row of one S_d (its joint values NaN where its joint fit did not converge).
void table_row(const core::LfoRecord& s, const std::string& file, core::FitRecord& o,
               std::vector<double>& gamma_dof) {
  o.d.push_back(s.d);
  o.a_0.push_back(s.a_0.value);
  o.a_0_err.push_back(s.a_0.err);
  o.a_0_err_dof.push_back(a_0_dof(s));
  o.omega_0.push_back(s.omega_0.value);
  o.omega_0_err.push_back(s.omega_0.err);
  o.omega_0_err_dof.push_back(fitted_dof(s, s.omega_0.err, s.omega_0_err_floor));
  o.Q.push_back(s.Q.value);
  o.Q_err.push_back(s.Q.err);
  o.gamma.push_back(s.gamma.value);
  o.gamma_err.push_back(s.gamma.err);
  gamma_dof.push_back(fitted_dof(s, s.gamma.err, std::nan("")));
  o.N.push_back(static_cast<double>(s.N));
  o.n_seeds.push_back(static_cast<double>(s.n_seeds));
  o.inputs.push_back(file);
  const auto& j = s.joint;
  const bool ok = j.converged != 0;
  const auto put = [ok](std::vector<double>& v, std::vector<double>& e, const core::ValueErr& x) {
    v.push_back(ok ? x.value : std::nan(""));
    e.push_back(ok ? x.err : std::nan(""));
  };
  put(o.joint_omega_0, o.joint_omega_0_err, j.omega_0);
  put(o.joint_gamma, o.joint_gamma_err, j.gamma);
  put(o.joint_s_osc, o.joint_s_osc_err, j.s_osc);
  put(o.joint_s_slow, o.joint_s_slow_err, j.s_slow);
  o.joint_converged.push_back(ok ? 1 : 0);
  o.joint_second_resonance.push_back(static_cast<double>(s.resonance_test.second_resonance));
}

}  // namespace

core::FitRecord fit_family(const std::vector<core::LfoRecord>& sds_in,
                           const std::vector<std::string>& files_in,
                           std::vector<std::string>& notes) {
  check_fit_inputs(sds_in, files_in);
  std::vector<std::size_t> order(sds_in.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return sds_in[a].d > sds_in[b].d; });
  core::FitRecord o;
  o.family = sds_in.front().family;
  std::vector<double> gamma_dof;
  for (const std::size_t i : order) {
    const auto& s = sds_in[i];
    table_row(s, files_in[i], o, gamma_dof);
    if (s.peaks_resolved < s.n_seeds) {
      ++o.peaks_unresolved;
      notes.push_back("warning: " + files_in[i] + ": " +
                      std::to_string(s.n_seeds - s.peaks_resolved) + " of " +
                      std::to_string(s.n_seeds) +
                      " seeds have no resolved spectral peak (omega_0 is the highest band bin)");
    }
    if (!s.joint.converged)
      notes.push_back("warning: " + files_in[i] + ": the joint oscillator fit did not converge (" +
                      s.joint.reason + "); left out of the joint fits");
  }
  if (o.d.size() < 2) {
    no_power_laws(o);
    return o;
  }
  o.half = line(fit_power_law_fixed(o.d, o.a_0, o.a_0_err, 0.5, o.a_0_err_dof));
  o.free = line(fit_power_law(o.d, o.a_0, o.a_0_err, o.a_0_err_dof));
  oscillator_fits(o, gamma_dof, notes);
  joint_fits(o, notes);
  small_d_fit(o);
  return o;
}

}  // namespace analysis
