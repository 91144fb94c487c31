// The debiased Whittle likelihood's machinery, shared by the oscillator fit of one series
// (oscillator.h, which states the likelihood and why it is used) and the joint fit of several
// (joint_oscillator.h): the exact expectation of the periodogram of a term whose autocovariance is
// a sum of exponentials, the periodogram of a band, and the maximiser (Fisher scoring with
// Levenberg-Marquardt damping inside simple bounds) with the inverse Fisher information.
//
// The likelihood of a problem: bins b with periodogram I_b and multiplicity m_b (the sum of the
// periodograms of m_b series of one length, which share E_b: the log likelihood of m independent
// exponential bins of one mean E depends on their sum only),
//   l = -sum_b [m_b ln E_b + I_b / E_b],
// score sum_b g_b (I_b / E_b - m_b), Fisher information sum_b m_b g_b g_b^T, g_b = d ln E_b / d
// theta. No I/O here; bad input throws std::invalid_argument.
#pragma once
#include <array>
#include <complex>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace analysis::whittle {

using cplx = std::complex<double>;

// One term A e^{r tau} (tau >= 0) of an autocovariance, which is the real part of a sum of them.
struct Exponential {
  cplx A, r;
};

// A damped oscillator of unit variance, c(tau) = e^{-gamma tau/2} [cosh(l tau) + gamma/(2 l)
// sinh(l tau)], l = sqrt(gamma^2/4 - omega_0^2): the roots -gamma/2 +- l with weights
// (1 +- gamma / (2 l)) / 2 (l kept off zero, critical damping, to avoid 0/0).
std::array<Exponential, 2> resonance_terms(double omega_0, double gamma);
// An Ornstein-Uhlenbeck term of unit variance and rate nu: c(tau) = e^{-nu tau}.
std::array<Exponential, 1> ou_terms(double nu);

// E[I_k] of a unit-variance term at the Fourier bin k of n samples every dt (definition of I_k:
// oscillator.h), exact: (dt/pi) [2 Re sum_j A_j T_j - c(0)], T_j the triangle-weighted sum of
// q_j^tau, q_j = exp(r_j dt - 2 pi i k / n).
double expected_unit(std::span<const Exponential> terms, double dt, std::size_t n, std::size_t k);
// The same at every bin of `bins` (one evaluation of what does not depend on k); out[i] for
// bins[i], bit-identical to expected_unit.
void expected_units(std::span<const Exponential> terms, double dt, std::size_t n,
                    std::span<const std::size_t> bins, std::span<double> out);
// The expected sample variance (1/n) over the window of a unit-variance term: a term slower than
// the window shows only this part of its variance.
double window_fraction(std::span<const Exponential> terms, double dt, std::size_t n);

// A checked series and the periodogram of its band: I_k = dt |X_k|^2 / (pi n) of x - mean for
// the bins 1 <= k <= k_hi = min(omega_max / d_omega, (n - 1) / 2). Throws (the message starting
// with `what`) for dt <= 0, fewer than 64 samples, a non-finite sample, a constant series, a band
// above the Nyquist frequency or of fewer than 16 bins. omega_max 0: half the Nyquist frequency.
struct Series {
  double dt = 0, mean = 0, V = 0, d_omega = 0;  // V: sample variance (n - 1)
  std::size_t n = 0;
  std::vector<std::size_t> k;  // the band's bins, 1 .. k_hi
  std::vector<double> I;       // the periodogram at those bins
};
Series prepare_series(std::span<const double> x, double dt, double omega_max,
                      const std::string& what);

// The bins of a problem: I summed over the series that share them, m how many.
struct Data {
  Eigen::VectorXd I, m;
};

// The model at theta: E at every bin and, with jacobian, J = d ln E / d theta [bins][params].
using Model = std::function<void(const Eigen::VectorXd& theta, bool jacobian, Eigen::VectorXd& E,
                                 Eigen::MatrixXd& J)>;

// Simple bounds; fixed parameters do not move; gate[i] >= 0: parameter i is free only while
// theta(gate[i]) > 0 (a rate whose term's variance is 0 is not identified).
struct Bounds {
  Eigen::VectorXd lo, hi;
  std::vector<bool> fixed;
  std::vector<int> gate;
};
Eigen::VectorXd clamp(const Eigen::VectorXd& t, const Bounds& b);

// -inf when not finite.
double log_likelihood(const Data& d, const Eigen::VectorXd& E);

struct Optimum {
  Eigen::VectorXd t;
  int iterations = 0;
  bool converged = false;
  std::string reason;
};

// Fisher scoring with Levenberg-Marquardt damping (Marquardt's diagonal scaling) inside the
// bounds from t; converged when the Newton decrement s^T F^-1 s (twice the likelihood still to
// gain) falls below 1e-8, far below the likelihood's statistical scale of 1.
Optimum maximise(const Data& d, const Model& model, Eigen::VectorXd t, const Bounds& b,
                 int max_iterations);

// The inverse Fisher information over every parameter that is fitted (not fixed, not gated
// off; those on a bound included), in `set`'s order. False when it is singular.
bool covariance(const Data& d, const Model& model, const Eigen::VectorXd& t, const Bounds& b,
                Eigen::MatrixXd& cov, std::vector<int>& set);

// The unit expectations of a damped oscillator at the bins of a window and, with derivatives,
// their derivatives in ln omega_0 and ln gamma (central differences of step 1e-5).
struct ResonanceUnits {
  Eigen::VectorXd u, d_ln_omega, d_ln_gamma;
};
ResonanceUnits resonance_units(double omega_0, double gamma, double dt, std::size_t n,
                               std::span<const std::size_t> bins, bool derivatives);
// The same for an Ornstein-Uhlenbeck term of rate nu (d_ln_omega holds d / d ln nu).
ResonanceUnits ou_units(double nu, double dt, std::size_t n, std::span<const std::size_t> bins,
                        bool derivatives);

// The best of several maxima of one likelihood: the highest among the interior converged ones
// when one of them is within kBoundaryLikelihood of the highest overall, else the highest
// overall (then on a bound or unconverged, and flagged so by the caller). Why not always the
// highest: over a short window the largest of some 50 exponential periodogram bins is an outlier
// of about ln 50 ~ 4 times its mean, and a line narrower than the window's resolution (gamma on
// its lower bound) that fits it alone gains about 1.5 to 3 in log likelihood over the broad
// resonance. A gain below 3, half the 95 % point 5.99 of chi^2 with the 2 degrees of freedom
// (omega_0, gamma) in which the two maxima differ, is not evidence for the boundary solution,
// which is no measurement anyway.
inline constexpr double kBoundaryLikelihood = 3.0;
struct Candidate {
  Optimum optimum;
  double ll = 0;
  bool interior = false;  // converged, and no parameter that matters on a bound
};
// The index of the candidate chosen (candidates not empty).
std::size_t select_optimum(std::span<const Candidate> candidates);

// Standard errors sqrt(diag(G C G^T)) of the functions f(theta) (the delta method; G by central
// differences of step 1e-6 in the parameters of `set`, C = cov over `set`).
std::vector<double> delta_errors(
    const std::function<std::vector<double>(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& t,
    const Eigen::MatrixXd& cov, const std::vector<int>& set);

// Goodness of fit from the ratios I_k / E_k of one series: the sum over blocks of m consecutive
// bins (about 32 blocks) of m (mean_b - 1)^2 (chi2, blocks of them), and the deviance
// 2 sum (r - ln r - 1) (OscillatorFit explains both).
struct BlockChi2 {
  double chi2 = 0, deviance = 0;
  std::size_t blocks = 0, bins = 0;
};
BlockChi2 block_chi2(std::span<const double> ratios);

// ---- resonance fits (oscillator.h, joint_oscillator.h): parameter 0 is ln omega_0, 1 ln gamma,
// 2 ln var_osc of the resonance.

// Starting frequencies: a geometric grid of `grid` points from 2 bins (2 d_omega) to 0.7 of
// the band's top. A broad peak over a short window leaves the likelihood with several maxima
// (the oscillator taking the slow band, or pressed against an edge of the band), and one start
// from a Welch peak that sits in the slow band finds the wrong one.
std::vector<double> resonance_grid(double d_omega, double omega_top, int grid);

// Why an optimum is not a measurement of the resonance: omega_0 or gamma on a bound, or its
// variance at its floor (no oscillation left); "" when none is.
std::string resonance_bound_reason(const Eigen::VectorXd& t, const Bounds& b, double d_omega);

// omega_0, gamma, Q = omega_0 / gamma and their errors from the covariance c of (ln omega_0,
// ln gamma) (Q's by the delta method).
void fill_resonance(double omega_0, double gamma, const Eigen::Matrix2d& c, double& w,
                    double& w_err, double& g, double& g_err, double& Q, double& Q_err);

// Flags an optimum whose resonance rests on a bound (why non-empty): at_bound, the reason, and
// not converged, except a converged line narrower than the window's resolution (gamma on its
// lower bound, omega_0 inside the band): its omega_0 is measured, only gamma and Q are not.
void flag_bound(const std::string& why, bool& converged, bool& at_bound, std::string& reason);

// sqrt(v) and its upper 1-sigma step sqrt(v + sv) - sqrt(v) for a variance v >= 0 with error sv.
std::pair<double, double> std_of(double v, double sv);

}  // namespace analysis::whittle
