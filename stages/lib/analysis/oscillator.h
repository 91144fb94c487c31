// An oscillator model of the low-frequency oscillation (docs/PHYSICS.md section 4): a uniformly
// sampled series x_j = x(j dt) is modelled as the sum of
//   - a damped harmonic oscillator driven by white noise, x'' + gamma x' + omega_0^2 x = noise,
//     of stationary variance s_osc^2;
//   - a slow background, an Ornstein-Uhlenbeck process of rate nu and variance s_slow^2 (a
//     Lorentzian centred on zero frequency);
//   - a white floor of variance s_floor^2 per sample.
// One-sided PSD in angular frequency, normalised so that its integral over [0, inf) is the
// variance (the convention of spectrum.h):
//   S_osc(w)  = s_osc^2 (2/pi) gamma omega_0^2 / ((omega_0^2 - w^2)^2 + gamma^2 w^2),
//   S_slow(w) = s_slow^2 (2/pi) nu / (w^2 + nu^2),
//   S_floor   = s_floor^2 dt / pi (flat up to the Nyquist frequency pi / dt).
//
// The fit maximises the Whittle likelihood of the raw periodogram of the whole window,
//   l = -sum_k [ln E_k + I_k / E_k],  I_k = dt |X_k|^2 / (pi n),  X_k = DFT of x - mean,
// over the Fourier bins k >= 1 up to omega_max, with E_k the exact expectation of I_k for the
// sampled, finite series (the "debiased" Whittle likelihood): E_k is computed from the model's
// autocovariance at the sample lags, c_tau = c(tau dt), weighted by the triangle (1 - |tau|/n)
// of a window of n samples, so that it contains both the aliasing of the sampled process and
// the leakage of the finite window. Why this and not the Welch PSD: the raw periodogram's bins
// are close to independent, each I_k / E_k exponential with mean 1, so the Fisher information
// sum_k grad ln E_k grad ln E_k^T is an honest inverse covariance (bins of a Welch PSD with
// overlapping Hann segments are correlated across segments and across neighbouring bins, which
// a chi^2 likelihood would ignore); and the expectation of the periodogram is known in closed
// form for this model, so neither the steep w^-4 fall of the oscillator nor the Nyquist
// frequency biases the fit (a plain Whittle fit to S(w) sees the window's leakage above the
// peak as a broader resonance). What the expectation cannot fix: the mismatch of the window's
// ends leaks power falling as w^-2 into every bin, shared by all of them, while the oscillator
// falls as w^-4; the leak's share of a bin is about w^2 / (gamma T omega_0^2), and where it is
// large the bins are neither independent nor exponential (chi2_dof grows, s_osc is biased
// low). Keep the band below leakage_band_top (a share of 5 %). The periodogram at the Fourier
// frequencies k >= 1 does not depend on the mean, so subtracting the sample mean costs nothing.
//
// The optimisation is Fisher scoring (Gauss-Newton for the Whittle likelihood) with
// Levenberg-Marquardt damping and simple bounds, from several starting points (the caller's and
// a grid of omega_0 over the band); the highest likelihood wins. A maximum on a bound (omega_0
// at an edge of the band, gamma or s_osc at a bound) is flagged at_bound and not converged.
// Parameters: ln omega_0, ln gamma, ln s_osc^2, s_slow^2, ln nu, s_floor^2; the slow and floor
// variances are linear so that they can reach zero (a series without them), where nu is no longer
// identified and is held fixed. Standard errors are the square roots of the diagonal of the inverse
// Fisher information at the optimum (asymptotic, for a Gaussian series);
// tests/analysis/test_oscillator.cpp checks their coverage on exactly simulated oscillators. Bad
// input throws std::invalid_argument with a message naming the problem. No I/O here. The
// likelihood's machinery (expectations, periodogram, optimiser) lives in whittle.h, shared with
// the joint fit over several seeds (joint_oscillator.h).
#pragma once
#include <cstddef>
#include <span>
#include <string>

#include "analysis/spectrum.h"

namespace analysis {

// The model's parameters (variances, rates in 1/time, frequencies in rad/time).
struct OscillatorModel {
  double omega_0 = 1, gamma = 0.3, var_osc = 1, var_slow = 0, nu = 0.01, var_floor = 0;
};

// One-sided PSD of the continuous-time oscillator and slow terms at w (the floor excluded: it
// exists only for a sampled series, S_floor = var_floor dt / pi).
double oscillator_psd(const OscillatorModel& m, double omega);
double slow_psd(const OscillatorModel& m, double omega);

// The autocovariance of the model at lag tau >= 0 (the floor contributes only at tau = 0,
// pass floor = false to leave it out).
double model_autocovariance(const OscillatorModel& m, double tau, bool floor = true);

// The expectation of the one-sided periodogram I_k (definition above) of n samples every dt at
// the Fourier frequency omega_k = 2 pi k / (n dt), 1 <= k < n / 2, exact for the model.
double expected_periodogram(const OscillatorModel& m, double dt, std::size_t n, std::size_t k);

// Starting values (from a Welch peak: omega_0 at the peak, gamma from its FWHM, which for a
// resonance with Q >~ 2 is gamma plus the Hann window's resolution of about 1.44 d_omega).
struct OscillatorStart {
  double omega_0 = 0, gamma = 0;
};
OscillatorStart start_from_peak(const Spectrum& spectrum, const Peak& peak);

// The top of a fit band where the window's end leak stays below 5 % of the oscillator's
// spectrum: omega_0 sqrt(0.05 gamma T), but at least 3 omega_0 (the band must hold the peak's
// upper flank).
double leakage_band_top(double omega_0, double gamma, double T);

struct OscillatorOptions {
  double omega_max = 0;  // top of the fit band [rad/time]; 0: half the Nyquist frequency
  bool slow = true;      // fit the slow (Ornstein-Uhlenbeck) term
  bool floor = true;     // fit the white floor
  int max_iterations = 300;
  int grid_starts = 5;  // starts on a grid of omega_0 over the band beside the caller's
};

struct OscillatorFit {
  double omega_0 = 0, omega_0_err = 0;  // [rad/time]
  double gamma = 0, gamma_err = 0;      // [1/time]
  double Q = 0, Q_err = 0;              // omega_0 / gamma (error by the delta method)
  double cov_ln_omega_gamma = 0;        // covariance of ln omega_0 and ln gamma
  // The three terms' parts of a_0 [units of x]: the square roots of their expected variances
  // within the window (sample variance about the window's mean), so that a_0^2 ~ s_osc^2 +
  // s_slow^2 + s_floor^2. For a slow term this is what the window determines: a background
  // slower than the window (a drift) shows only part of its stationary variance, set by
  // s_slow^2 nu alone. Errors by the delta method from the inverse Fisher information;
  // s_slow_err and s_floor_err are the upper 1-sigma steps sqrt(v + sigma_v) - sqrt(v) of the
  // variance v, finite at v = 0 (for v >> sigma_v the delta-method sigma_v / (2 sqrt v)).
  double s_osc = 0, s_osc_err = 0, s_slow = 0, s_slow_err = 0, s_floor = 0, s_floor_err = 0;
  // The slow term's rate [1/time]; nu_err NaN when s_slow = 0 (nu not identified).
  double nu = 0, nu_err = 0;
  // Goodness of fit. chi2_dof: the ratios I_k / E_k averaged over blocks of m consecutive bins
  // (about 32 blocks), sum_b m (mean_b - 1)^2 / (blocks - free parameters), ~1 for a good fit
  // (each ratio is exponential, variance 1); it sees a systematic misfit of the spectrum's
  // shape that the bin-to-bin scatter would hide. deviance_per_bin: 2 sum (r - ln r - 1) / bins,
  // whose expectation for a correct model is 2 * 0.5772 = 1.154.
  double chi2_dof = 0, deviance_per_bin = 0;
  double log_likelihood = 0;
  double omega_fit_lo = 0, omega_fit_hi = 0;  // the band fitted [rad/time]
  std::size_t bins = 0, blocks = 0, free_parameters = 0;
  int iterations = 0;  // of the start that won
  int starts = 0;      // starting points tried (the caller's and the grid's)
  // converged: a maximum (the Newton decrement below tolerance) with omega_0 inside the band
  // and s_osc off its floor. at_bound: the best maximum lies on a bound (reason says which);
  // a converged fit at_bound has gamma on its lower bound, a line narrower than the window's
  // resolution: omega_0 is measured, gamma and Q are not.
  bool converged = false, at_bound = false;
  std::string reason;  // why not converged ("" when converged)
};

// Fits the model to x (sampled every dt; the whole span is the window). Throws
// std::invalid_argument for fewer than 64 samples, a band of fewer than 16 bins, a non-finite
// sample, a constant series, dt <= 0, or unusable starting values.
OscillatorFit fit_oscillator(std::span<const double> x, double dt, const OscillatorStart& start,
                             const OscillatorOptions& opt = {});

// The Welch segment for the Welch-peak estimator: long enough that the peak of width gamma is
// resolved by at least `bins_per_width` bins (d_omega = 2 pi / (M dt) <= gamma / bins_per_width),
// but short enough that a window of n samples holds at least 4 half-overlapping segments.
struct SegmentChoice {
  std::size_t samples = 0, segments = 0;
  double bins_per_gamma = 0;  // gamma / d_omega with the chosen segment
  bool capped = false;        // the 4-segment rule won: fewer bins than wanted
  std::string reason;
};
SegmentChoice choose_welch_segment(double gamma, double dt, std::size_t n,
                                   double bins_per_width = 5);

}  // namespace analysis
