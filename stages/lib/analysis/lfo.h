// The low-frequency oscillation of the bed's centre of mass (docs/PHYSICS.md section 4) and the
// family fits across diameters. Per run, over the measurement window t >= t_eq: a_0 = sample
// standard deviation of z_cm (n - 1 denominator); two estimators of the oscillation:
//   - the oscillator fit (oscillator.h): omega_0, gamma, Q = omega_0 / gamma, s_osc, s_slow,
//     with standard errors from the Fisher information, fitted up to the lower of omega_hi
//     (default omega_d / 2) and leakage_band_top, started from the peak of a pilot Welch PSD
//     of segments of LfoOptions::segment;
//   - the Welch peak (spectrum.h): omega_peak, FWHM and Q_peak = omega_peak / FWHM of the highest
//     local maximum in [omega_lo, omega_hi] (find_peak) of a Welch PSD whose segment is chosen
//     from the data (choose_welch_segment: the smallest fitted gamma over the seeds spans at
//     least 5 bins, but the shortest window holds at least 4 segments), one segment for all the
//     seeds of an S_d so that their spectra average;
// and the drift (mean of the window's last quarter minus its first's); over all the seeds at
// once the joint fit (joint_oscillator.h, joint_lfo below). Across seeds: means and
// standard errors (mean_over_replicas). The fitted values (omega_0, gamma, Q, s_osc, s_slow) are
// means over the seeds whose fit converged to an interior optimum only, NaN when fewer than
// min_converged_fits of them did; their errors are at least the pooled fit error
// sqrt(sum sigma_i^2) / R, so a single seed keeps its fit's error; with a single seed
// a_0_err comes from block averaging of (z - mean)^2 and the Welch values' errors are 0) and the
// mean spectrum. Family fits: a_0 = C d^(1/2), a_0 = C d^beta over all d and over d <= kSmallD,
// omega_0 as a weighted mean and as C_omega d^omega_slope, the same and the exponents of s_osc
// and s_slow from the joint fits (powerlaw_fit.h, every error with its degrees of freedom).
// Bad input throws std::invalid_argument with a message naming the file; no I/O here.
#pragma once
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "analysis/oscillator.h"
#include "analysis/spectrum.h"
#include "core/lfo_record.h"

namespace analysis {

// The family's small-d fit covers the diameters d <= kSmallD (the paper: "for d small enough";
// why 1/2: docs/CLAIMS.md, "Ranges of d").
inline constexpr double kSmallD = 0.5;

struct LfoOptions {
  double segment = 100;  // pilot Welch segment (starting values of the fit) [time units]
  double omega_lo = 2 * std::numbers::pi / 100;  // peak search band [sqrt(g/d_1)]
  double omega_hi = 0;                           // 0: omega_d / 2 (pi / dt if omega_d = 0)
  // The joint fit's test for a second resonance (joint_oscillator.h): bootstrap replicates B
  // (0: no test, one resonance kept), the sequential stop after 5 replicates reach T, its seed.
  // 39 replicates: (B + 1) alpha = 2 at alpha = 0.05, so the test is exact at its size.
  int bootstrap = 39;
  std::uint64_t bootstrap_seed = 1;
};

// One run's oscillation. file, family, seed, d, l, N identify it (set by the caller).
struct RunLfo {
  std::string file, family;
  std::uint64_t seed = 0;
  double d = 0, l = 0;
  std::int64_t N = 0;
  double omega_d = 0, dt = 0, z_mean = 0, t_window = 0;
  double a_0 = 0, a_0_err_blocked = 0;
  double drift = 0;  // z_cm mean of the window's last quarter minus its first quarter's
  double omega_hi = 0;
  std::vector<double> window;  // z_cm over t >= t_eq, for the Welch spectrum of reduce_lfo
  OscillatorStart start;       // from the pilot spectrum's peak
  OscillatorFit fit;
  Spectrum spectrum;               // the Welch PSD of the chosen segment (set by reduce_lfo)
  Peak peak;                       // its peak
  std::vector<std::string> notes;  // warnings and a one-line summary, for the log
};

// The top of an oscillator fit's band for a resonance (omega_0, gamma) over windows of t_window:
// below the window's end-leak limit (leakage_band_top), but wide enough for the 16 bins the fit
// needs (a short window of 100 time units leaks into a band that narrow, and its fit says so in
// chi2/dof; leaky then), and within omega_hi.
double lfo_band_top(double t_window, double dt, double omega_hi, const OscillatorStart& s,
                    bool& leaky);

// The joint fit of the S_d's seeds (joint_lfo.cpp, joint_oscillator.h) into o.joint,
// o.joint_half and o.resonance_test: started from the median of the converged per-seed fits
// (else the mean spectrum's peak), in the band lfo_band_top sets for its own one-resonance
// result over the shortest window (refitted until the band stays within 10 %), the second
// resonance kept where the test asks for it; then the same model over the first half of every
// seed's window. Needs o.a_0 and the mean spectrum's peak.
void joint_lfo(const std::vector<RunLfo>& runs, const LfoOptions& opt, core::LfoRecord& o,
               std::vector<std::string>& notes);

// The converged oscillator fits an S_d of `seeds` seeds needs for its fitted means: 2 (a
// seed-to-seed error needs two), 1 for a single seed.
std::size_t min_converged_fits(std::size_t seeds);

// "" when the options are usable, else the message naming the option.
std::string check_lfo_options(const LfoOptions& opt);

// The oscillation of the series z(t) over t >= t_eq of the run in `file`, driven at omega_d.
RunLfo analyse_run_lfo(const std::string& file, std::span<const double> t,
                       std::span<const double> z, double t_eq, double omega_d,
                       const LfoOptions& opt);

// The seeds of one S_d (checked to be one system with one sampling) reduced to its record
// (code_version left empty): chooses the Welch segment, computes each run's Welch spectrum and
// peak, averages over seeds. notes receives warnings and the segment choice.
core::LfoRecord reduce_lfo(std::vector<RunLfo> runs, const LfoOptions& opt,
                           std::vector<std::string>& notes);

// The family fits over the LFO records of one family's diameters (files: where each was read,
// for messages). Needs one family, no diameter twice, and a_0_err, omega_0_err > 0; with one
// diameter it writes the table and omega_mean only (power_laws_ok false: a law against d needs
// two). The table is sorted by decreasing d; notes receives warnings.
core::FitRecord fit_family(const std::vector<core::LfoRecord>& sds,
                           const std::vector<std::string>& files, std::vector<std::string>& notes);

}  // namespace analysis
