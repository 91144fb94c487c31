// The low-frequency oscillation of one S_d over its seeds (the content of LFO.h5) and the family
// fits across diameters (the content of FIT.h5). Layouts and units: docs/FORMATS.md.
#pragma once
#include <cstdint>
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
};

// One line of a power-law fit a = C d^beta (beta_err = 0 when beta is fixed).
struct FitLine {
  double C = 0, C_err = 0, beta = 0, beta_err = 0, cov_lnC_beta = 0, chi2_dof = 0;
  std::int64_t dof = 0;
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
};

}  // namespace core
