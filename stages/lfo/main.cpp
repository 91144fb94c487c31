// lfo: the low-frequency oscillation of the bed's centre of mass (docs/PHYSICS.md section 4).
//
//   lfo --out DIR/LFO.h5 [--segment 100] [--omega-lo 0.0628] [--omega-hi W] RUN.h5 [RUN.h5 ...]
//       one S_d: its seeds. Per run, over the measurement window t >= t_eq: a_0 = sample standard
//       deviation of z_cm (n - 1 denominator); the Welch PSD of z_cm - mean (analysis/spectrum.h:
//       Hann, 50% overlap, segments of --segment time units, one-sided, integral over omega =
//       variance); omega_0 = the highest local maximum of the PSD in [--omega-lo, --omega-hi]
//       (analysis::find_peak; default omega_hi = omega_d / 2 with omega_d from the run's
//       RUN.json), with log-parabola sub-bin interpolation, its FWHM and Q = omega_0 / FWHM.
//       When that maximum does not reach half of the band's highest bin (e.g. the band's
//       maximum is a slope at its lower edge), the highest bin is used, runs/resolved = 0 and a
//       warning is logged. Across seeds: mean and standard error (analysis::mean_over_replicas;
//       with a single seed a_0_err comes from block averaging of (z - mean)^2 and the other errors
//       are 0) and the mean spectrum.
//   lfo --fit --out DIR/FIT.h5 LFO.h5 [LFO.h5 ...]
//       one family: its diameters. a_0 = C d^(1/2), a_0 = C d^beta (analysis/powerlaw_fit.h,
//       weighted least squares in log space, errors from the quoted a_0_err), and omega_0 vs d:
//       the weighted mean and the log-log slope omega_0 = C_omega d^omega_slope.
//
// Units: lengths d_1, time sqrt(d_1/g), angular frequency sqrt(g/d_1), PSD d_1^2 sqrt(d_1/g).
//
// LFO.h5 FIELDS
//   root attributes: d, N, l, omega_d, family ("" when the run has no provenance.family),
//     n_seeds, segment (time), segment_samples, segments (Welch segments per run), dt, d_omega,
//     omega_lo, omega_hi, a_0, a_0_err, omega_0, omega_0_err, fwhm, fwhm_err, Q, Q_err (means
//     over seeds and standard errors), a_0_err_within (the same error from block averaging
//     within each run, pooled: a check on the replica error when there are few seeds),
//     omega_0_mean_spectrum, fwhm_mean_spectrum,
//     Q_mean_spectrum (the peak of the seed-averaged spectrum), peaks_resolved (the number of
//     runs whose peak is resolved and was interpolated), inputs (the RUN.h5 paths),
//     code_version, error_kind ("replicas" or "single seed: blocking for a_0, none for the rest"),
//     drift_over_a0, drift_over_a0_err (mean over seeds of runs/drift / runs/a_0 and its standard
//     error, NaN with one seed: the steadiness check), drift_max_over_a0 (max of |that| per seed).
//   spectrum/omega [B], spectrum/psd [B], spectrum/psd_err [B] (mean over seeds and its
//     standard error), spectrum/psd_runs [R][B]; bins k = 0 .. B-1 up to
//     max(omega_hi, 1.25 omega_d), capped at the Nyquist frequency pi / dt.
//   runs/seed [R] (int64), runs/a_0, runs/a_0_err_blocked, runs/omega_0, runs/fwhm, runs/Q,
//   runs/psd_peak,
//     runs/z_mean, runs/t_window (duration of the window) [R], runs/drift (z_cm mean of the
//     window's last quarter minus its first quarter's) [R], runs/resolved,
//     runs/interpolated [R] (int64 0/1, see analysis::Peak), runs/file [R] (strings).
//   Beside it, in DIR/lfo/: spectrum.csv (omega, psd, psd_err) and summary.csv (one row).
//
// FIT.h5 FIELDS
//   table/d, table/N, table/a_0, table/a_0_err, table/omega_0, table/omega_0_err, table/Q,
//     table/Q_err, table/n_seeds [D] (sorted by decreasing d), table/file [D] (strings).
//   root attributes: family, n_diameters, inputs, code_version, peaks_unresolved (the number of
//     diameters whose LFO.h5 has peaks_resolved < n_seeds);
//     a_0 = C d^(1/2): C_half, C_half_err, chi2_dof_half, dof_half;
//     a_0 = C d^beta: C, C_err, beta, beta_err, cov_lnC_beta, chi2_dof, dof;
//     omega_0 vs d: omega_mean, omega_mean_err, omega_mean_chi2_dof, omega_amp, omega_amp_err,
//     omega_slope, omega_slope_err, omega_slope_chi2_dof (chi2_dof is NaN when dof = 0).
//   Beside it, in DIR/fit/: table.csv (d, a_0, a_0_err, omega_0, omega_0_err, Q, Q_err) and
//   fits.csv (one row of the fit results).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "analysis/powerlaw_fit.h"
#include "analysis/spectrum.h"
#include "analysis/statistics.h"
#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/code_version.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/h5_file.h"
#include "io/params.h"
#include "io/run_h5.h"

namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;

struct Options {
  double segment = 100;
  double omega_lo = 2 * pi / 100;
  double omega_hi = 0;  // 0: omega_d / 2
};

// ---- one run ---------------------------------------------------------------------------------

struct RunLfo {
  std::string file, family;
  std::uint64_t seed = 0;
  double d = 0, l = 0, omega_d = 0, dt = 0, z_mean = 0, t_window = 0;
  std::int64_t N = 0;
  double a_0 = 0, a_0_err_blocked = 0;
  double drift = 0;  // z_cm mean of the window's last quarter minus its first quarter's
  analysis::Spectrum spectrum;
  analysis::Peak peak;
  double omega_hi = 0;
};

RunLfo analyse_run(const std::string& file, const Options& opt) {
  if (!fs::exists(file)) throw io::InputError(file + ": no such file");
  const core::RunRecord rec = io::read_run_h5_series(file);
  if (rec.scene != "leidenfrost")
    throw io::InputError(file + ": attribute scene = \"" + rec.scene +
                         "\": lfo needs a leidenfrost run (a floor drive and z_cm)");
  RunLfo r;
  r.file = file;
  r.seed = rec.seed;
  r.d = rec.d;
  r.l = rec.l;
  r.N = rec.N;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(rec.run_json);
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(file + ": attribute run_json: not valid JSON (" + e.what() + ")");
  }
  const io::RunFile run = io::parse_run_json(j, file + " (attribute run_json)");
  r.omega_d = run.params.system.floor.omega;
  if (run.provenance.contains("family") && run.provenance["family"].is_string())
    r.family = run.provenance["family"].get<std::string>();

  // The measurement window t >= t_eq.
  const auto& t = rec.series.time;
  const auto& z = rec.series.z_cm;
  if (t.size() != z.size())
    throw io::InputError(file + ": observables/z_cm: " + std::to_string(z.size()) + " values but " +
                         std::to_string(t.size()) + " times");
  std::size_t i0 = 0;
  while (i0 < t.size() && t[i0] < rec.t_eq - 1e-9 * std::max(1.0, std::abs(rec.t_eq))) ++i0;
  std::vector<double> x(z.begin() + static_cast<std::ptrdiff_t>(i0), z.end());
  const std::size_t n = x.size();
  if (n < 2)
    throw io::InputError(file + ": observables/z_cm: " + std::to_string(n) +
                         " samples at t >= t_eq = " + core::number_text(rec.t_eq, 6) +
                         "; need a window");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]))
      throw io::InputError(file +
                           ": observables/z_cm: sample at t = " + core::number_text(t[i0 + i], 6) +
                           " is " + core::number_text(x[i], 6) + "; every sample must be finite");
  r.t_window = t.back() - t[i0];
  r.dt = r.t_window / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(t[i0 + i] - t[i0] - static_cast<double>(i) * r.dt) > 1e-3 * r.dt)
      throw io::InputError(file + ": observables/z_cm/time: sample " + std::to_string(i0 + i) +
                           " at t = " + core::number_text(t[i0 + i], 6) +
                           " is off the uniform grid of step " + core::number_text(r.dt, 6) +
                           "; the spectrum needs uniform sampling");
  const double nyquist = pi / r.dt;
  if (nyquist <= r.omega_d)
    throw io::InputError(
        file + ": sampling interval dt = " + core::number_text(r.dt, 6) +
        ": Nyquist frequency pi/dt = " + core::number_text(nyquist, 6) +
        " is below the drive's omega_d = " + core::number_text(r.omega_d, 6) +
        " (aliasing); need dt_ts < pi/omega_d = " + core::number_text(pi / r.omega_d, 6));
  const auto M = static_cast<std::size_t>(std::llround(opt.segment / r.dt));
  if (M < 4)
    throw io::InputError("--segment " + core::number_text(opt.segment, 6) + ": " +
                         std::to_string(M) + " samples at dt = " + core::number_text(r.dt, 6) +
                         " (" + file + "); need at least 4 samples");
  if (n < M)
    throw io::InputError(
        file + ": observables/z_cm: the window t >= t_eq = " + core::number_text(rec.t_eq, 6) +
        " holds " + std::to_string(n) + " samples (" + core::number_text(r.t_window, 6) +
        " time units), too short for one Welch segment of " + std::to_string(M) +
        " samples (--segment " + core::number_text(opt.segment, 6) + ")");
  r.z_mean = analysis::mean(x);
  r.a_0 = std::sqrt(analysis::variance(x));
  if (!(r.a_0 > 1e-12 * std::max(std::abs(r.z_mean), 1e-300)))
    throw io::InputError(file + ": observables/z_cm: constant over the window (mean " +
                         core::number_text(r.z_mean, 6) + ", standard deviation " +
                         core::number_text(r.a_0, 6) + "); no oscillation to analyse");
  std::vector<double> dev2(n);
  for (std::size_t i = 0; i < n; ++i) dev2[i] = (x[i] - r.z_mean) * (x[i] - r.z_mean);
  r.a_0_err_blocked = analysis::mean_blocked(dev2).err / (2 * r.a_0);
  r.drift = analysis::quarter_drift(x);

  r.omega_hi = opt.omega_hi > 0 ? opt.omega_hi : r.omega_d / 2;
  if (!(r.omega_hi > 0))
    throw io::InputError(file +
                         ": the drive frequency omega_d = " + core::number_text(r.omega_d, 6) +
                         " gives no default search band; pass --omega-hi");
  if (r.omega_hi <= opt.omega_lo || r.omega_hi > nyquist)
    throw io::InputError(file + ": search band [" + core::number_text(opt.omega_lo, 6) + ", " +
                         core::number_text(r.omega_hi, 6) +
                         "]: need omega_lo < omega_hi <= pi/dt = " + core::number_text(nyquist, 6));
  r.spectrum = analysis::welch_psd(x, r.dt, M);
  try {
    r.peak = analysis::find_peak(r.spectrum, opt.omega_lo, r.omega_hi);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(file + ": " + e.what() + "; use a longer --segment or a wider band");
  }
  if (!std::isfinite(r.peak.fwhm))
    throw io::InputError(
        file + ": the z_cm spectrum's peak at omega = " + core::number_text(r.peak.omega0, 6) +
        " has no half-maximum crossing on either side; no width can be given");
  if (!r.peak.resolved)
    std::cerr << "lfo: warning: " << file << ": no resolved peak in the band: no local maximum "
              << "reaches half of the highest bin, at omega = "
              << core::number_text(r.peak.omega0, 6) << "; omega_0 is that bin\n";
  else if (!r.peak.interpolated)
    std::cerr << "lfo: warning: " << file
              << ": the peak at omega = " << core::number_text(r.peak.omega0, 6)
              << " could not be interpolated; omega_0 is its bin centre\n";
  std::cerr << "lfo: " << file << ": seed " << r.seed << ", " << n << " samples, "
            << r.spectrum.segments << " segments of " << M
            << ": a_0 = " << core::number_text(r.a_0, 6)
            << ", omega_0 = " << core::number_text(r.peak.omega0, 6)
            << ", FWHM = " << core::number_text(r.peak.fwhm, 6)
            << ", Q = " << core::number_text(r.peak.Q, 6) << "\n";
  return r;
}

// The runs of one S_d must agree on the system and on the sampling.
void check_same_system(const std::vector<RunLfo>& runs) {
  const RunLfo& a = runs.front();
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const RunLfo& b = runs[i];
    if (b.d != a.d || b.N != a.N || b.l != a.l || b.omega_d != a.omega_d)
      throw io::InputError(
          b.file + ": system d = " + core::number_text(b.d, 6) + ", N = " + std::to_string(b.N) +
          ", l = " + core::number_text(b.l, 6) + ", omega_d = " + core::number_text(b.omega_d, 6) +
          " differs from " + a.file + " (d = " + core::number_text(a.d, 6) +
          ", N = " + std::to_string(a.N) + ", l = " + core::number_text(a.l, 6) +
          ", omega_d = " + core::number_text(a.omega_d, 6) + "): give the seeds of one S_d");
    if (b.spectrum.segment_samples != a.spectrum.segment_samples ||
        std::abs(b.dt - a.dt) > 1e-9 * a.dt)
      throw io::InputError(b.file + ": sampling dt = " + core::number_text(b.dt, 6) +
                           " differs from " + a.file + " (dt = " + core::number_text(a.dt, 6) +
                           "); the spectra cannot be averaged");
    for (std::size_t k = 0; k < i; ++k)
      if (runs[k].seed == b.seed)
        throw io::InputError(b.file + ": seed " + std::to_string(b.seed) + " repeats " +
                             runs[k].file + "; the replicas must be independent");
  }
}

analysis::Estimate over_seeds(const std::vector<RunLfo>& runs, double (*get)(const RunLfo&)) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(get(r));
  return analysis::mean_over_replicas(v);
}

int run_sd(const std::vector<std::string>& inputs, const std::string& out, const Options& opt) {
  if (!(opt.segment > 0) || !std::isfinite(opt.segment))
    throw io::InputError("--segment " + core::number_text(opt.segment, 6) +
                         ": need a segment length > 0");
  if (!(opt.omega_lo >= 0) || !std::isfinite(opt.omega_lo))
    throw io::InputError("--omega-lo " + core::number_text(opt.omega_lo, 6) +
                         ": need omega_lo >= 0");
  if (!(opt.omega_hi >= 0) || !std::isfinite(opt.omega_hi))
    throw io::InputError("--omega-hi " + core::number_text(opt.omega_hi, 6) +
                         ": need omega_hi > 0");
  std::vector<RunLfo> runs;
  for (const auto& f : inputs) runs.push_back(analyse_run(f, opt));
  check_same_system(runs);
  const RunLfo& first = runs.front();
  const std::size_t R = runs.size();

  const auto a0 = over_seeds(runs, [](const RunLfo& r) { return r.a_0; });
  auto w0 = over_seeds(runs, [](const RunLfo& r) { return r.peak.omega0; });
  // A peak located on the bin grid is uncertain by at least the quantisation error of one bin,
  // d_omega / sqrt(12) per run: seeds that agree to the bin do not make omega_0 exact.
  const double omega_err_floor =
      runs.front().spectrum.d_omega / std::sqrt(12.0 * static_cast<double>(R));
  w0.err = std::max(w0.err, omega_err_floor);
  const auto fw = over_seeds(runs, [](const RunLfo& r) { return r.peak.fwhm; });
  const auto Q = over_seeds(runs, [](const RunLfo& r) { return r.peak.Q; });
  // A relaxing bed drifts the same way in every seed; noise averages out over seeds.
  const auto drift = over_seeds(runs, [](const RunLfo& r) { return r.drift / r.a_0; });
  analysis::Estimate a0e = a0;
  std::string error_kind = "replicas";
  if (R == 1) {
    a0e.err = first.a_0_err_blocked;
    error_kind = "single seed: blocking for a_0, none for the rest";
    std::cerr << "lfo: warning: one seed: omega_0, FWHM and Q have no standard error\n";
  }

  // Mean spectrum over seeds, written up to max(omega_hi, 1.25 omega_d).
  const auto& s0 = first.spectrum;
  const double w_out = std::max(first.omega_hi, 1.25 * first.omega_d);
  std::size_t B = 0;
  while (B < s0.omega.size() && s0.omega[B] <= w_out) ++B;
  analysis::Spectrum mean_spec = s0;
  std::vector<double> psd_err(s0.psd.size()), psd_runs;
  for (std::size_t k = 0; k < s0.psd.size(); ++k) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r.spectrum.psd[k]);
    const auto e = analysis::mean_over_replicas(v);
    mean_spec.psd[k] = e.value;
    psd_err[k] = e.err;
  }
  for (const auto& r : runs)
    psd_runs.insert(psd_runs.end(), r.spectrum.psd.begin(),
                    r.spectrum.psd.begin() + static_cast<long>(B));
  const auto mp = analysis::find_peak(mean_spec, opt.omega_lo, first.omega_hi);
  const std::vector<double> omega(s0.omega.begin(), s0.omega.begin() + static_cast<long>(B));
  const std::vector<double> psd(mean_spec.psd.begin(),
                                mean_spec.psd.begin() + static_cast<long>(B));
  psd_err.resize(B);

  // Everything is known: write. CSVs first, LFO.h5 (the make target) committed last.
  io::require_writable_parent(out);
  const fs::path csv_dir = fs::path(out).parent_path() / "lfo";
  io::require_writable_parent(csv_dir / "summary.csv");
  std::vector<std::string> files;
  for (const auto& r : runs) files.push_back(r.file);
  const std::vector<std::string> comment = {
      std::string("lfo ") + io::code_version() + ": d = " + core::number_text(first.d, 6) +
      ", N = " + std::to_string(first.N) + ", " + std::to_string(R) + " seeds, Welch segment " +
      core::number_text(opt.segment, 6) +
      " (Hann, 50% overlap), one-sided PSD in omega (integral = variance)"};
  io::write_csv((csv_dir / "spectrum.csv").string(),
                {"omega [sqrt(g/d_1)]", "psd [d_1^2 sqrt(d_1/g)]", "psd_err [d_1^2 sqrt(d_1/g)]"},
                {omega, psd, psd_err}, comment);
  io::write_csv((csv_dir / "summary.csv").string(),
                {"d [d_1]", "N [1]", "n_seeds [1]", "a_0 [d_1]", "a_0_err [d_1]",
                 "omega_0 [sqrt(g/d_1)]", "omega_0_err [sqrt(g/d_1)]", "fwhm [sqrt(g/d_1)]",
                 "fwhm_err [sqrt(g/d_1)]", "Q [1]", "Q_err [1]", "omega_d [sqrt(g/d_1)]"},
                {{first.d},
                 {static_cast<double>(first.N)},
                 {static_cast<double>(R)},
                 {a0e.value},
                 {a0e.err},
                 {w0.value},
                 {w0.err},
                 {fw.value},
                 {fw.err},
                 {Q.value},
                 {Q.err},
                 {first.omega_d}},
                comment);

  io::H5Writer h5(out);
  h5.attr("/", "d", first.d);
  h5.attr("/", "N", first.N);
  h5.attr("/", "l", first.l);
  h5.attr("/", "omega_d", first.omega_d);
  h5.attr("/", "family", first.family);
  h5.attr("/", "n_seeds", static_cast<std::int64_t>(R));
  h5.attr("/", "segment", opt.segment);
  h5.attr("/", "segment_samples", static_cast<std::int64_t>(s0.segment_samples));
  h5.attr("/", "segments", static_cast<std::int64_t>(s0.segments));
  h5.attr("/", "dt", first.dt);
  h5.attr("/", "d_omega", s0.d_omega);
  h5.attr("/", "omega_lo", opt.omega_lo);
  h5.attr("/", "omega_hi", first.omega_hi);
  h5.attr("/", "a_0", a0e.value);
  h5.attr("/", "a_0_err", a0e.err);
  double within = 0;
  for (const auto& r : runs) within += r.a_0_err_blocked * r.a_0_err_blocked;
  h5.attr("/", "a_0_err_within", std::sqrt(within) / static_cast<double>(R));
  h5.attr("/", "omega_0", w0.value);
  h5.attr("/", "omega_0_err", w0.err);
  h5.attr("/", "omega_0_err_floor", omega_err_floor);
  h5.attr("/", "fwhm", fw.value);
  h5.attr("/", "fwhm_err", fw.err);
  h5.attr("/", "Q", Q.value);
  h5.attr("/", "Q_err", Q.err);
  h5.attr("/", "omega_0_mean_spectrum", mp.omega0);
  h5.attr("/", "fwhm_mean_spectrum", mp.fwhm);
  h5.attr("/", "Q_mean_spectrum", mp.Q);
  std::int64_t n_resolved = 0;
  for (const auto& r : runs) n_resolved += (r.peak.resolved && r.peak.interpolated) ? 1 : 0;
  h5.attr("/", "peaks_resolved", n_resolved);
  double drift_max = 0;
  for (const auto& r : runs) drift_max = std::max(drift_max, std::abs(r.drift) / r.a_0);
  h5.attr("/", "drift_max_over_a0", drift_max);
  h5.attr("/", "drift_over_a0", drift.value);
  h5.attr("/", "drift_over_a0_err", R > 1 ? drift.err : std::nan(""));
  h5.attr("/", "inputs", files);
  h5.attr("/", "code_version", io::code_version());
  h5.attr("/", "error_kind", error_kind);
  h5.write("spectrum/omega", omega);
  h5.write("spectrum/psd", psd);
  h5.write("spectrum/psd_err", psd_err);
  h5.write("spectrum/psd_runs", psd_runs, {R, B});
  std::vector<std::int64_t> seeds, resolved, interpolated;
  std::vector<double> ra0, rw0, rfw, rQ, rpk, rzm, rtw;
  for (const auto& r : runs) {
    seeds.push_back(static_cast<std::int64_t>(r.seed));
    resolved.push_back(r.peak.resolved ? 1 : 0);
    interpolated.push_back(r.peak.interpolated ? 1 : 0);
    ra0.push_back(r.a_0);
    rw0.push_back(r.peak.omega0);
    rfw.push_back(r.peak.fwhm);
    rQ.push_back(r.peak.Q);
    rpk.push_back(r.peak.psd_peak);
    rzm.push_back(r.z_mean);
    rtw.push_back(r.t_window);
  }
  h5.write("runs/seed", seeds);
  h5.write("runs/a_0", ra0);
  h5.write("runs/omega_0", rw0);
  h5.write("runs/fwhm", rfw);
  h5.write("runs/Q", rQ);
  h5.write("runs/psd_peak", rpk);
  h5.write("runs/z_mean", rzm);
  h5.write("runs/t_window", rtw);
  std::vector<double> rbe;
  std::vector<double> rdr;
  for (const auto& r : runs) rbe.push_back(r.a_0_err_blocked), rdr.push_back(r.drift);
  h5.write("runs/a_0_err_blocked", rbe);
  h5.write("runs/drift", rdr);
  h5.write("runs/resolved", resolved);
  h5.write("runs/interpolated", interpolated);
  h5.write_strings("runs/file", files);
  h5.commit();

  std::cout << nlohmann::json{{"d", first.d},
                              {"N", first.N},
                              {"n_seeds", R},
                              {"a_0", a0e.value},
                              {"a_0_err", a0e.err},
                              {"omega_0", w0.value},
                              {"omega_0_err", w0.err},
                              {"fwhm", fw.value},
                              {"fwhm_err", fw.err},
                              {"Q", Q.value},
                              {"Q_err", Q.err},
                              {"out", out},
                              {"drift_over_a0", drift.value},
                              {"drift_over_a0_err", R > 1 ? drift.err : std::nan("")}}
                   .dump()
            << "\n";
  return 0;
}

// ---- one family ------------------------------------------------------------------------------

struct SdLfo {
  std::string file, family;
  double d = 0, a_0 = 0, a_0_err = 0, omega_0 = 0, omega_0_err = 0, Q = 0, Q_err = 0;
  std::int64_t N = 0, n_seeds = 0, peaks_resolved = 0;
};

SdLfo read_lfo(const std::string& file) {
  if (!fs::exists(file)) throw io::InputError(file + ": no such file");
  const io::H5Reader h5(file);
  SdLfo s;
  s.file = file;
  s.d = h5.attr_double("/", "d");
  s.N = h5.attr_int("/", "N");
  s.n_seeds = h5.attr_int("/", "n_seeds");
  s.peaks_resolved = h5.attr_int("/", "peaks_resolved");
  s.family = h5.attr_string("/", "family");
  s.a_0 = h5.attr_double("/", "a_0");
  s.a_0_err = h5.attr_double("/", "a_0_err");
  s.omega_0 = h5.attr_double("/", "omega_0");
  s.omega_0_err = h5.attr_double("/", "omega_0_err");
  s.Q = h5.attr_double("/", "Q");
  s.Q_err = h5.attr_double("/", "Q_err");
  const auto positive = [&](const char* name, double v, const char* why) {
    if (!(v > 0) || !std::isfinite(v))
      throw io::InputError(file + ": attribute " + name + " = " + core::number_text(v, 6) +
                           ": need > 0" + why);
  };
  positive("d", s.d, "");
  positive("a_0", s.a_0, "");
  positive("omega_0", s.omega_0, "");
  positive("a_0_err", s.a_0_err, " (the weighted fit needs a standard error)");
  positive("omega_0_err", s.omega_0_err,
           " (the weighted fit needs a standard error; run lfo with two or more seeds)");
  return s;
}

int run_fit(const std::vector<std::string>& inputs, const std::string& out) {
  std::vector<SdLfo> sds;
  for (const auto& f : inputs) sds.push_back(read_lfo(f));
  for (std::size_t i = 0; i < sds.size(); ++i)
    for (std::size_t k = 0; k < i; ++k) {
      if (sds[i].d == sds[k].d)
        throw io::InputError(sds[i].file + ": d = " + core::number_text(sds[i].d, 6) + " repeats " +
                             sds[k].file + "; give one LFO.h5 per diameter");
      if (sds[i].family != sds[k].family)
        throw io::InputError(sds[i].file + ": family \"" + sds[i].family + "\" differs from " +
                             sds[k].file + " (\"" + sds[k].family + "\"); give one family");
    }
  if (sds.size() < 2)
    throw io::InputError((inputs.empty() ? std::string("lfo --fit") : inputs.front()) + ": " +
                         std::to_string(sds.size()) +
                         " diameter(s); a fit against d needs at least two");
  std::sort(sds.begin(), sds.end(), [](const SdLfo& a, const SdLfo& b) { return a.d > b.d; });
  std::vector<double> d, a0, a0e, w0, w0e, Q, Qe, N, ns;
  std::vector<std::string> files;
  for (const auto& s : sds) {
    d.push_back(s.d);
    a0.push_back(s.a_0);
    a0e.push_back(s.a_0_err);
    w0.push_back(s.omega_0);
    w0e.push_back(s.omega_0_err);
    Q.push_back(s.Q);
    Qe.push_back(s.Q_err);
    N.push_back(static_cast<double>(s.N));
    ns.push_back(static_cast<double>(s.n_seeds));
    files.push_back(s.file);
  }
  std::int64_t unresolved = 0;
  for (const auto& s : sds)
    if (s.peaks_resolved < s.n_seeds) {
      ++unresolved;
      std::cerr << "lfo: warning: " << s.file << ": " << s.n_seeds - s.peaks_resolved << " of "
                << s.n_seeds
                << " seeds have no resolved spectral peak (omega_0 is the highest band bin)\n";
    }
  const auto half = analysis::fit_power_law_fixed(d, a0, a0e, 0.5);
  const auto free = analysis::fit_power_law(d, a0, a0e);
  const auto wm = analysis::weighted_mean(w0, w0e);
  const auto ws = analysis::fit_power_law(d, w0, w0e);
  std::cerr << "lfo: fit over " << sds.size() << " diameters: a_0 = ("
            << core::number_text(half.C, 6) << " +- " << core::number_text(half.C_err, 6)
            << ") d^1/2 (chi2/dof " << core::number_text(half.chi2_dof, 6)
            << "); beta = " << core::number_text(free.beta, 6) << " +- "
            << core::number_text(free.beta_err, 6) << " (chi2/dof "
            << core::number_text(free.chi2_dof, 6) << "); omega_0 slope "
            << core::number_text(ws.beta, 6) << " +- " << core::number_text(ws.beta_err, 6) << "\n";

  io::require_writable_parent(out);
  const fs::path csv_dir = fs::path(out).parent_path() / "fit";
  io::require_writable_parent(csv_dir / "table.csv");
  const std::vector<std::string> comment = {
      std::string("lfo --fit ") + io::code_version() + ": family " + sds.front().family +
      "; weighted least squares in log space, errors from the seeds"};
  io::write_csv((csv_dir / "table.csv").string(),
                {"d [d_1]", "a_0 [d_1]", "a_0_err [d_1]", "omega_0 [sqrt(g/d_1)]",
                 "omega_0_err [sqrt(g/d_1)]", "Q [1]", "Q_err [1]"},
                {d, a0, a0e, w0, w0e, Q, Qe}, comment);
  io::write_csv(
      (csv_dir / "fits.csv").string(),
      {"C_half [d_1^(1/2)]", "C_half_err [d_1^(1/2)]", "chi2_dof_half [1]", "C [d_1]",
       "C_err [d_1]", "beta [1]", "beta_err [1]", "chi2_dof [1]", "omega_mean [sqrt(g/d_1)]",
       "omega_mean_err [sqrt(g/d_1)]", "omega_amp [sqrt(g/d_1)]", "omega_amp_err [sqrt(g/d_1)]",
       "omega_slope [1]", "omega_slope_err [1]"},
      {{half.C},
       {half.C_err},
       {half.chi2_dof},
       {free.C},
       {free.C_err},
       {free.beta},
       {free.beta_err},
       {free.chi2_dof},
       {wm.value},
       {wm.err},
       {ws.C},
       {ws.C_err},
       {ws.beta},
       {ws.beta_err}},
      comment);

  io::H5Writer h5(out);
  h5.write("table/d", d);
  h5.write("table/N", N);
  h5.write("table/n_seeds", ns);
  h5.write("table/a_0", a0);
  h5.write("table/a_0_err", a0e);
  h5.write("table/omega_0", w0);
  h5.write("table/omega_0_err", w0e);
  h5.write("table/Q", Q);
  h5.write("table/Q_err", Qe);
  h5.write_strings("table/file", files);
  h5.attr("/", "family", sds.front().family);
  h5.attr("/", "n_diameters", static_cast<std::int64_t>(sds.size()));
  h5.attr("/", "peaks_unresolved", unresolved);
  h5.attr("/", "inputs", files);
  h5.attr("/", "code_version", io::code_version());
  h5.attr("/", "C_half", half.C);
  h5.attr("/", "C_half_err", half.C_err);
  h5.attr("/", "chi2_dof_half", half.chi2_dof);
  h5.attr("/", "dof_half", static_cast<std::int64_t>(half.dof));
  h5.attr("/", "C", free.C);
  h5.attr("/", "C_err", free.C_err);
  h5.attr("/", "beta", free.beta);
  h5.attr("/", "beta_err", free.beta_err);
  h5.attr("/", "cov_lnC_beta", free.cov_lnC_beta);
  h5.attr("/", "chi2_dof", free.chi2_dof);
  h5.attr("/", "dof", static_cast<std::int64_t>(free.dof));
  h5.attr("/", "omega_mean", wm.value);
  h5.attr("/", "omega_mean_err", wm.err);
  h5.attr("/", "omega_mean_chi2_dof", wm.chi2_dof);
  h5.attr("/", "omega_amp", ws.C);
  h5.attr("/", "omega_amp_err", ws.C_err);
  h5.attr("/", "omega_slope", ws.beta);
  h5.attr("/", "omega_slope_err", ws.beta_err);
  h5.attr("/", "omega_slope_chi2_dof", ws.chi2_dof);
  h5.commit();

  std::cout << nlohmann::json{{"family", sds.front().family},
                              {"n_diameters", sds.size()},
                              {"C_half", half.C},
                              {"C_half_err", half.C_err},
                              {"chi2_dof_half", half.chi2_dof},
                              {"C", free.C},
                              {"C_err", free.C_err},
                              {"beta", free.beta},
                              {"beta_err", free.beta_err},
                              {"chi2_dof", free.chi2_dof},
                              {"omega_mean", wm.value},
                              {"omega_mean_err", wm.err},
                              {"omega_slope", ws.beta},
                              {"omega_slope_err", ws.beta_err},
                              {"out", out}}
                   .dump()
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "lfo: the low-frequency oscillation spectrum of z_cm (a_0, omega_0, FWHM, Q) of one S_d "
      "over its seeds, or with --fit the family fits a_0 = C d^(1/2), a_0 = C d^beta and "
      "omega_0 vs d"};
  std::vector<std::string> inputs;
  std::string out;
  bool fit = false;
  Options opt;
  app.add_flag("--fit", fit, "fit mode: inputs are the LFO.h5 files of one family");
  app.add_option("--out", out, "output file (LFO.h5, or FIT.h5 with --fit)")->required();
  app.add_option("--segment", opt.segment, "Welch segment length [time units]")
      ->capture_default_str();
  app.add_option("--omega-lo", opt.omega_lo, "lower end of the peak search band [sqrt(g/d_1)]")
      ->capture_default_str();
  app.add_option("--omega-hi", opt.omega_hi,
                 "upper end of the peak search band [sqrt(g/d_1)] (default omega_d / 2)");
  app.add_option("inputs", inputs, "RUN.h5 files of one S_d (or LFO.h5 files with --fit)")
      ->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return io::run_stage("lfo",
                       [&] { return fit ? run_fit(inputs, out) : run_sd(inputs, out, opt); });
}
