// The low-frequency oscillation of one S_d over its seeds (the content of LFO.h5) and the family
// fits across diameters (the content of FIT.h5). Layouts and units: docs/FORMATS.md.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace core {

struct ValueErr {
  double value = 0, err = 0;
};

// One seed's oscillation (LFO.h5 runs/*): the oscillator fit (analysis/oscillator.h) and the
// Welch peak (analysis/spectrum.h) of its z_cm.
struct LfoRun {
  std::string file;
  std::int64_t seed = 0;
  double a_0 = 0, a_0_err_blocked = 0;
  // the oscillator fit: omega_0, gamma, Q = omega_0 / gamma, the terms' standard deviations
  double omega_0 = 0, omega_0_err = 0, gamma = 0, gamma_err = 0, Q = 0, Q_err = 0;
  double s_osc = 0, s_osc_err = 0, s_slow = 0, s_slow_err = 0, s_floor = 0, nu = 0;
  double fit_chi2_dof = 0, fit_deviance_per_bin = 0;
  std::int64_t converged = 0;  // 0/1: an interior maximum (only these enter the S_d's means)
  std::int64_t at_bound = 0;   // 0/1: the best maximum lies on a bound of the fit
  std::string fit_reason;      // why not converged, "" when converged
  // the Welch peak: omega_peak, its FWHM and Q_peak = omega_peak / fwhm
  double omega_peak = 0, fwhm = 0, Q_peak = 0, psd_peak = 0;
  double z_mean = 0, t_window = 0, drift = 0;
  std::int64_t resolved = 0, interpolated = 0;  // 0/1 (analysis::Peak)
};

// The joint fit of one S_d (analysis/joint_oscillator.h): one debiased Whittle likelihood summed
// over all its seeds' periodograms, every spectral parameter shared by the seeds (replicas of
// one stationary process). The model: the oscillation (omega_0, gamma, s_osc), the slow band as
// an Ornstein-Uhlenbeck term (rate nu) plus, where the likelihood-ratio test keeps it, a second
// low-Q resonance below omega_0 (omega_s, gamma_s), and a white floor. Values NaN (errors NaN)
// where a component is absent (the second resonance when not kept, nu when the OU term is 0).
// Units: frequencies and rates in sqrt(g/d_1), amplitudes in d_1. In LFO.h5: root attributes
// joint_<field> (and joint_<field>_err for a ValueErr), joint_half_<field> for the first half
// of the window; the test's as lr_<field> (docs/FORMATS.md).
struct LfoJointFit {
  double t_window = 0;         // the window fitted, per seed (the shortest seed's when they differ)
  ValueErr omega_0, gamma, Q;  // the oscillation: shared frequency and damping, Q = omega_0/gamma
  // a_0's parts: square roots of the components' expected variances within the window (as in
  // analysis/oscillator.h), a_0^2 ~ s_osc^2 + s_slow^2 + s_floor^2. s_slow is the whole slow
  // band (OU and second resonance together), s_ou and s_res its two parts (s_res 0 without
  // the second resonance); the upper 1-sigma steps of the variance as errors, finite at 0.
  ValueErr s_osc, s_slow, s_ou, s_res, s_floor;
  ValueErr nu;                                // the OU term's rate
  ValueErr omega_s, gamma_s, Q_s;             // the second resonance (NaN when not kept)
  ValueErr a_0;                               // mean over seeds of this window's a_0 (seed error)
  double log_likelihood = 0;                  // summed over seeds, at the optimum
  double chi2_dof = 0, deviance_per_bin = 0;  // over all seeds' bins (OscillatorFit's)
  double chi2_dof_max = 0;                    // the largest of the seeds' own chi2_dof
  double omega_fit_hi = 0;                    // top of the fitted band
  std::int64_t bins = 0, free_parameters = 0, iterations = 0;
  std::int64_t converged = 0, at_bound = 0;  // 0/1, as for the per-seed fits
  std::string reason;                        // why not converged ("" when converged)
};

// The likelihood-ratio test for the second resonance (nested: one resonance + OU + floor
// against two resonances + OU + floor) and the model kept.
struct LfoResonanceTest {
  double statistic = 0;  // 2 (l_two - l_one) >= 0
  double p_value = 0;    // from a parametric bootstrap of the one-resonance fit
  double alpha = 0.05;   // the test's size: the second resonance is kept when p_value <= alpha
  std::int64_t replicates = 0;        // bootstrap replicates (0: no test, e.g. too few bins)
  std::int64_t bootstrap_seed = 0;    // the bootstrap's seed (deterministic)
  std::int64_t second_resonance = 0;  // 0/1: the model kept has a second resonance
  double log_likelihood_one = 0, log_likelihood_two = 0;
  ValueErr omega_0_one;   // omega_0 of the one-resonance fit (the model the test rejects or keeps)
  std::string reference;  // the reference distribution, in words
};

struct LfoRecord {
  std::string family, code_version, error_kind;
  double d = 0, l = 0, omega_d = 0;
  std::int64_t N = 0, n_seeds = 0;
  // the Welch segment chosen from the data (segment_choice says why), and the --segment of the
  // spectrum that gave the fit its starting values
  double segment = 0, segment_pilot = 0, bins_per_gamma = 0;
  std::string segment_choice;
  double dt = 0, d_omega = 0, omega_lo = 0, omega_hi = 0;
  std::int64_t segment_samples = 0, segments = 0;
  // Means over seeds and their standard errors. omega_0, gamma, Q, s_osc, s_slow: the
  // oscillator fit; omega_peak, fwhm, Q_peak: the Welch peak.
  ValueErr a_0, omega_0, fwhm, Q;
  ValueErr gamma, s_osc, s_slow, omega_peak, Q_peak;
  double a_0_err_within = 0, omega_0_err_floor = 0, omega_peak_err_floor = 0;
  double omega_0_mean_spectrum = 0, fwhm_mean_spectrum = 0, Q_mean_spectrum = 0;
  std::int64_t peaks_resolved = 0, fits_converged = 0;
  double fit_chi2_dof_max = 0;
  ValueErr drift_over_a0;  // err NaN with one seed
  double drift_max_over_a0 = 0;
  std::vector<std::string> inputs;
  std::vector<double> omega, psd, psd_err;  // [B]
  std::vector<double> psd_runs;             // [R][B], row-major
  std::vector<LfoRun> runs;
  // The joint fit over all seeds (the model the test kept) on the whole window and, with the
  // same model, on the first half of every seed's window (a_0 and its parts against the
  // window's length); the test for the second resonance.
  LfoJointFit joint, joint_half;
  LfoResonanceTest resonance_test;
};

// One line of a power-law fit a = C d^beta (beta_err = 0 when beta is fixed). dof = n - p. The
// errors' degrees of freedom (for Student's t): while the Birge ratio is 1 (chi2_dof <= 1) the
// points' own errors set the fit's error and C_err_dof, beta_err_dof are the Welch-Satterthwaite
// dof of the points' errors (each with its own dof: n_seeds - 1 for a seed error, infinite for
// a Fisher-information error); once the scatter about the fit sets it (Birge ratio > 1) both are
// n - p. Infinite is written as inf.
struct FitLine {
  double C = 0, C_err = 0, beta = 0, beta_err = 0, cov_lnC_beta = 0, chi2_dof = 0;
  std::int64_t dof = 0;
  // NaN until fitted (a line that cannot be made keeps them so)
  double C_err_dof = std::numeric_limits<double>::quiet_NaN(), beta_err_dof = C_err_dof;
};

struct FitRecord {
  std::string family, code_version;
  std::vector<std::string> inputs;  // the LFO.h5 files, sorted by decreasing d
  // table/* [D], sorted by decreasing d
  std::vector<double> d, N, n_seeds, a_0, a_0_err, omega_0, omega_0_err, Q, Q_err, gamma, gamma_err;
  std::int64_t peaks_unresolved = 0;
  // false for a family of one diameter: no law against d, every FitLine below NaN and
  // power_laws_why saying so (the table and omega_mean still hold its values)
  bool power_laws_ok = true;
  std::string power_laws_why;
  FitLine half;         // a_0 = C d^(1/2)
  FitLine free;         // a_0 = C d^beta over every d
  ValueErr omega_mean;  // weighted mean of omega_0
  double omega_mean_chi2_dof = 0;
  double omega_mean_err_dof = 0;  // the degrees of freedom of its error (FitLine's rule)
  // table/* [D]: the degrees of freedom of a_0_err and omega_0_err (n_seeds - 1; a_0 of one
  // seed: the blocks of its blocked error, written inf)
  std::vector<double> a_0_err_dof, omega_0_err_dof;
  // omega_0 = C_omega d^omega_slope; the weighted mean and this fit are over the S_d with a
  // converged oscillator mean (omega_0 finite) and omega_ok false, omega_why saying why, when
  // they cannot be made
  FitLine omega;
  bool omega_ok = false;
  std::string omega_why;
  // gamma = C_gamma d^gamma_slope, the oscillator's damping rate (gamma_ok false, gamma_why
  // saying why, when some S_d has no positive gamma with a positive error)
  FitLine damping;
  bool gamma_ok = false;
  std::string gamma_why;
  // a_0 = C d^beta over the diameters d <= small_d_max (needs two); small_d_why says why not.
  double small_d_max = 0;
  bool small_d_ok = false;
  std::string small_d_why;
  std::vector<double> small_d_diameters;
  FitLine small_d;
  // The joint oscillator fits (LfoRecord::joint) per S_d, table/joint_* [D] (NaN where that
  // S_d's joint fit did not converge; errors from the joint Fisher information, infinite dof),
  // joint_second_resonance 0/1 as the S_d's test kept it.
  std::vector<double> joint_omega_0, joint_omega_0_err, joint_gamma, joint_gamma_err;
  std::vector<double> joint_s_osc, joint_s_osc_err, joint_s_slow, joint_s_slow_err;
  std::vector<double> joint_converged, joint_second_resonance;
  // Their laws against d over the S_d whose joint fit converged (and, for s_slow, whose slow
  // band is > 0): omega_0 = C d^beta and its weighted mean with chi2/dof; s_osc = C d^beta and
  // s_slow = C d^beta (the d exponents of a_0's two parts). *_ok false, *_why saying why, when
  // a fit cannot be made. In FIT.h5: joint_omega_amp, joint_omega_slope (+ _err, _err_dof,
  // _chi2_dof, _dof), joint_s_osc_C, joint_s_osc_beta, joint_s_slow_C, joint_s_slow_beta likewise;
  // every existing line's errors get <C or beta>_err_dof beside them (docs/FORMATS.md).
  FitLine joint_omega, joint_s_osc_law, joint_s_slow_law;
  ValueErr joint_omega_mean;
  double joint_omega_mean_chi2_dof = 0, joint_omega_mean_err_dof = 0;
  bool joint_omega_ok = false, joint_s_osc_ok = false, joint_s_slow_ok = false;
  std::string joint_omega_why, joint_s_osc_why, joint_s_slow_why;
};

}  // namespace core
