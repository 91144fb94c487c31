#include "analysis/oscillator.h"

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "core/number_text.h"

namespace analysis {

namespace {

using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr int kParams = 6;  // ln omega_0, ln gamma, ln var_osc, var_slow / V, ln nu, var_floor / V

std::string num(double x) {
  return core::number_text(x, 6);
}

[[noreturn]] void bad(const std::string& message) {
  throw std::invalid_argument("oscillator fit: " + message);
}

// e^a - 1 without the cancellation of exp(a) - 1 for small |a| (the triangle sums below divide
// by 1 - q with q close to 1 near a sharp resonance).
cplx expm1c(cplx a) {
  const double s = std::sin(0.5 * a.imag());
  return {std::expm1(a.real()) * std::cos(a.imag()) - 2 * s * s,
          std::exp(a.real()) * std::sin(a.imag())};
}

// sum_{tau=0}^{n-1} (1 - tau/n) q^tau with q = exp(r dt - i phi), phi = 2 pi k / n, so that
// q^n = exp(r n dt). With w = 1 - q and u = 1 - q^n the geometric and arithmetico-geometric
// series combine to 1/w - q u / (n w^2).
cplx triangle_sum(cplx r, double dt, std::size_t n, double phi) {
  const cplx w = -expm1c(r * dt - cplx(0, phi));
  const cplx u = -expm1c(r * (dt * static_cast<double>(n)));
  const cplx q = 1.0 - w;
  return 1.0 / w - q * u / (static_cast<double>(n) * w * w);
}

// The oscillator's autocovariance for unit variance as sum_j A_j exp(r_j tau), tau >= 0:
// c(tau) = e^{-gamma tau/2} [cosh(l tau) + gamma/(2 l) sinh(l tau)], l = sqrt(gamma^2/4 -
// omega_0^2) (imaginary when underdamped), i.e. the two roots -gamma/2 +- l with weights
// (1 +- gamma / (2 l)) / 2. l is kept off zero (critical damping) to avoid 0/0.
std::array<std::pair<cplx, cplx>, 2> oscillator_terms(double omega_0, double gamma) {
  cplx l = std::sqrt(cplx(0.25 * gamma * gamma - omega_0 * omega_0, 0));
  if (std::abs(l) < 1e-7 * omega_0) l = cplx(1e-7 * omega_0, 0);
  const cplx b = gamma / (2.0 * l);
  return {{{0.5 * (1.0 + b), -0.5 * gamma + l}, {0.5 * (1.0 - b), -0.5 * gamma - l}}};
}

// E[I_k] of a unit-variance term from its exponentials: (dt/pi) [2 Re sum_j A_j T_j - c(0)].
template <std::size_t J>
double expected_unit(const std::array<std::pair<cplx, cplx>, J>& terms, double dt, std::size_t n,
                     std::size_t k) {
  const double phi = 2 * pi * static_cast<double>(k) / static_cast<double>(n);
  cplx s = 0;
  for (const auto& [A, r] : terms) s += A * triangle_sum(r, dt, n, phi);
  return dt / pi * (2 * s.real() - 1.0);
}

double osc_unit(double omega_0, double gamma, double dt, std::size_t n, std::size_t k) {
  return expected_unit(oscillator_terms(omega_0, gamma), dt, n, k);
}

double slow_unit(double nu, double dt, std::size_t n, std::size_t k) {
  const std::array<std::pair<cplx, cplx>, 1> t{{{1.0, -nu}}};
  return expected_unit(t, dt, n, k);
}

// The expected sample variance (1/n) over a window of n samples of a unit-variance term with
// these exponentials: c(0) - (1/n^2) sum_ij c(i - j) = 1 - (2 Re sum_j A_j T_j(phi = 0) - 1) / n.
// A term slower than the window shows only this part of its variance (a linear drift: the
// product s^2 nu, which is all the data determine).
template <std::size_t J>
double window_fraction(const std::array<std::pair<cplx, cplx>, J>& terms, double dt,
                       std::size_t n) {
  cplx s = 0;
  for (const auto& [A, r] : terms) s += A * triangle_sum(r, dt, n, 0.0);
  return 1 - (2 * s.real() - 1) / static_cast<double>(n);
}

double osc_window(double omega_0, double gamma, double dt, std::size_t n) {
  return window_fraction(oscillator_terms(omega_0, gamma), dt, n);
}

double slow_window(double nu, double dt, std::size_t n) {
  const std::array<std::pair<cplx, cplx>, 1> t{{{1.0, -nu}}};
  return window_fraction(t, dt, n);
}

}  // namespace

double oscillator_psd(const OscillatorModel& m, double w) {
  const double w0 = m.omega_0 * m.omega_0, d = w0 - w * w;
  return m.var_osc * (2 / pi) * m.gamma * w0 / (d * d + m.gamma * m.gamma * w * w);
}

double slow_psd(const OscillatorModel& m, double w) {
  return m.var_slow * (2 / pi) * m.nu / (w * w + m.nu * m.nu);
}

double model_autocovariance(const OscillatorModel& m, double tau, bool floor) {
  cplx c = 0;
  for (const auto& [A, r] : oscillator_terms(m.omega_0, m.gamma)) c += A * std::exp(r * tau);
  double v = m.var_osc * c.real() + m.var_slow * std::exp(-m.nu * tau);
  if (floor && tau == 0) v += m.var_floor;
  return v;
}

double expected_periodogram(const OscillatorModel& m, double dt, std::size_t n, std::size_t k) {
  return m.var_osc * osc_unit(m.omega_0, m.gamma, dt, n, k) +
         m.var_slow * slow_unit(m.nu, dt, n, k) + m.var_floor * dt / pi;
}

double leakage_band_top(double omega_0, double gamma, double T) {
  return omega_0 * std::max(3.0, std::sqrt(0.05 * gamma * T));
}

OscillatorStart start_from_peak(const Spectrum& s, const Peak& p) {
  // The Hann window widens a resonance by about its own resolution; never start below 2 bins.
  const double fwhm = std::isfinite(p.fwhm) ? p.fwhm : 4 * s.d_omega;
  return {p.omega0, std::max(fwhm - 1.44 * s.d_omega, 2 * s.d_omega)};
}

namespace {

// The periodogram of the band and everything the likelihood needs.
struct Problem {
  double dt = 0, V = 0, d_omega = 0;
  std::size_t n = 0;
  std::vector<std::size_t> k;  // Fourier bins of the band
  std::vector<double> I;       // periodogram at those bins
};

// I_k = dt |X_k|^2 / (pi n) of x - mean for the bins 1 <= k <= k_hi.
std::vector<double> periodogram(std::span<const double> x, double mean, double dt,
                                std::size_t k_hi) {
  const std::size_t n = x.size();
  double* in = fftw_alloc_real(n);
  fftw_complex* out = fftw_alloc_complex(n / 2 + 1);
  fftw_plan plan =
      in && out ? fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE) : nullptr;
  if (!plan) {
    fftw_free(in);
    fftw_free(out);
    throw std::runtime_error("FFTW: cannot plan a transform of " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) in[i] = x[i] - mean;
  fftw_execute(plan);
  std::vector<double> I(k_hi + 1, 0.0);
  for (std::size_t k = 1; k <= k_hi; ++k)
    I[k] = dt * (out[k][0] * out[k][0] + out[k][1] * out[k][1]) / (pi * static_cast<double>(n));
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return I;
}

Problem make_problem(std::span<const double> x, double dt, const OscillatorOptions& opt) {
  const std::size_t n = x.size();
  if (!(dt > 0) || !std::isfinite(dt)) bad("sampling interval dt = " + num(dt) + "; need dt > 0");
  if (n < 64) bad(std::to_string(n) + " samples; need at least 64");
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]))
      bad("sample " + std::to_string(i) + " is " + num(x[i]) + "; every sample must be finite");
    mean += x[i];
  }
  mean /= static_cast<double>(n);
  double V = 0;
  for (const double v : x) V += (v - mean) * (v - mean);
  V /= static_cast<double>(n - 1);
  if (!(std::sqrt(V) > 1e-12 * std::max(std::abs(mean), 1e-300)))
    bad("the series is constant (mean " + num(mean) + "); nothing to fit");
  Problem p;
  p.dt = dt;
  p.n = n;
  p.V = V;
  p.d_omega = 2 * pi / (static_cast<double>(n) * dt);
  const double w_hi = opt.omega_max > 0 ? opt.omega_max : 0.5 * pi / dt;
  if (!std::isfinite(w_hi) || w_hi > pi / dt)
    bad("band top omega_max = " + num(w_hi) + " above the Nyquist frequency " + num(pi / dt));
  const auto k_hi = std::min(static_cast<std::size_t>(w_hi / p.d_omega), (n - 1) / 2);
  if (k_hi < 16)
    bad("the band up to omega = " + num(w_hi) + " holds " + std::to_string(k_hi) +
        " Fourier bins of the " + num(static_cast<double>(n) * dt) +
        " time units; need at least 16 (a longer series or a wider band)");
  const auto I = periodogram(x, mean, dt, k_hi);
  for (std::size_t k = 1; k <= k_hi; ++k) {
    p.k.push_back(k);
    p.I.push_back(I[k]);
  }
  return p;
}

using Theta = Eigen::Matrix<double, kParams, 1>;

OscillatorModel model_of(const Theta& t, double V) {
  return {std::exp(t(0)), std::exp(t(1)), std::exp(t(2)), V * t(3), std::exp(t(4)), V * t(5)};
}

// Expected periodogram at every bin of the band and optionally d ln E / d theta (central
// differences for the rates, exact for the variances, which enter linearly).
struct Evaluation {
  std::vector<double> E;
  Eigen::MatrixXd J;  // [bins][kParams]
  double ll = 0;
};

Evaluation evaluate(const Problem& p, const Theta& t, bool jacobian) {
  const OscillatorModel m = model_of(t, p.V);
  const std::size_t N = p.k.size();
  Evaluation e;
  e.E.resize(N);
  if (jacobian) e.J.resize(static_cast<Eigen::Index>(N), kParams);
  constexpr double h = 1e-5;
  const double floor_unit = p.dt / pi;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t k = p.k[i];
    const double o = osc_unit(m.omega_0, m.gamma, p.dt, p.n, k);
    const double s = slow_unit(m.nu, p.dt, p.n, k);
    const double E = m.var_osc * o + m.var_slow * s + m.var_floor * floor_unit;
    e.E[i] = E;
    e.ll -= std::log(E) + p.I[i] / E;
    if (!jacobian) continue;
    const auto row = static_cast<Eigen::Index>(i);
    const double eh = std::exp(h), emh = std::exp(-h);
    e.J(row, 0) = m.var_osc *
                  (osc_unit(m.omega_0 * eh, m.gamma, p.dt, p.n, k) -
                   osc_unit(m.omega_0 * emh, m.gamma, p.dt, p.n, k)) /
                  (2 * h * E);
    e.J(row, 1) = m.var_osc *
                  (osc_unit(m.omega_0, m.gamma * eh, p.dt, p.n, k) -
                   osc_unit(m.omega_0, m.gamma * emh, p.dt, p.n, k)) /
                  (2 * h * E);
    e.J(row, 2) = m.var_osc * o / E;
    e.J(row, 3) = p.V * s / E;
    e.J(row, 4) = m.var_slow *
                  (slow_unit(m.nu * eh, p.dt, p.n, k) - slow_unit(m.nu * emh, p.dt, p.n, k)) /
                  (2 * h * E);
    e.J(row, 5) = p.V * floor_unit / E;
  }
  if (!std::isfinite(e.ll)) e.ll = -std::numeric_limits<double>::infinity();
  return e;
}

struct Bounds {
  Theta lo, hi;
  std::array<bool, kParams> fixed{};
};

Bounds make_bounds(const Problem& p, const OscillatorStart& s, const OscillatorOptions& opt) {
  const double w_hi = static_cast<double>(p.k.back()) * p.d_omega;
  Bounds b;
  // nu below omega_0 / 2 keeps the slow term a background, not a second resonance; above a
  // tenth of the window's resolution it still differs from a constant.
  b.lo << std::log(p.d_omega), std::log(0.01 * p.d_omega), std::log(1e-12 * p.V), 0,
      std::log(0.1 * p.d_omega), 0;
  b.hi << std::log(w_hi), std::log(4 * w_hi), std::log(100 * p.V), 100,
      std::log(std::max(0.5 * s.omega_0, p.d_omega)), 100;
  b.fixed[3] = b.fixed[4] = !opt.slow;
  b.fixed[5] = !opt.floor;
  return b;
}

Theta clamp(const Theta& t, const Bounds& b) {
  return t.cwiseMax(b.lo).cwiseMin(b.hi);
}

Theta start_theta(const Problem& p, const OscillatorStart& s, const OscillatorOptions& opt,
                  const Bounds& b) {
  if (!(s.omega_0 > 0) || !std::isfinite(s.omega_0) || !(s.gamma > 0) || !std::isfinite(s.gamma))
    bad("starting values omega_0 = " + num(s.omega_0) + ", gamma = " + num(s.gamma) +
        "; need both > 0");
  // The floor from the top tenth of the band, where the oscillator has fallen off.
  const std::size_t N = p.I.size(), top = std::max<std::size_t>(1, N / 10);
  double level = 0;
  for (std::size_t i = N - top; i < N; ++i) level += p.I[i];
  level /= static_cast<double>(top);
  Theta t;
  t << std::log(s.omega_0), std::log(s.gamma), std::log(0.8 * p.V), opt.slow ? 0.05 : 0, 0,
      opt.floor ? std::min(0.5 * level * pi / p.dt / p.V, 0.1) : 0;
  t(4) = 0.5 * (b.lo(4) + b.hi(4));
  return clamp(t, b);
}

// The parameters free to move: not fixed, not pressed against a bound, and nu only while the
// slow term exists (with s_slow = 0 its rate does not change the likelihood).
std::vector<int> free_set(const Theta& t, const Eigen::VectorXd& score, const Bounds& b) {
  std::vector<int> f;
  for (int i = 0; i < kParams; ++i) {
    if (b.fixed[static_cast<std::size_t>(i)]) continue;
    if (i == 4 && !(t(3) > 0)) continue;
    if (t(i) <= b.lo(i) && score(i) <= 0) continue;
    if (t(i) >= b.hi(i) && score(i) >= 0) continue;
    f.push_back(i);
  }
  return f;
}

Eigen::MatrixXd sub(const Eigen::MatrixXd& F, const std::vector<int>& f) {
  const auto m = static_cast<Eigen::Index>(f.size());
  Eigen::MatrixXd S(m, m);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      S(i, j) = F(f[static_cast<std::size_t>(i)], f[static_cast<std::size_t>(j)]);
  return S;
}

Eigen::VectorXd sub(const Eigen::VectorXd& v, const std::vector<int>& f) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) s(static_cast<Eigen::Index>(i)) = v(f[i]);
  return s;
}

// Score and Fisher information of the Whittle likelihood: d l / d theta = sum_k g_k (r_k - 1),
// F = sum_k g_k g_k^T with g_k = d ln E_k / d theta and r_k = I_k / E_k.
void score_fisher(const Problem& p, const Evaluation& e, Eigen::VectorXd& score,
                  Eigen::MatrixXd& F) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(p.I.size()));
  for (std::size_t i = 0; i < p.I.size(); ++i)
    w(static_cast<Eigen::Index>(i)) = p.I[i] / e.E[i] - 1;
  score = e.J.transpose() * w;
  F = e.J.transpose() * e.J;
}

struct Optimum {
  Theta t;
  int iterations = 0;
  bool converged = false;
  std::string reason;
};

// Fisher scoring with Levenberg-Marquardt damping (Marquardt's diagonal scaling) inside the
// bounds; converged when the Newton decrement s^T F^-1 s (twice the likelihood still to gain)
// falls below 1e-8, far below the likelihood's statistical scale of 1.
Optimum maximise(const Problem& p, Theta t, const Bounds& b, int max_iterations) {
  Optimum o;
  double lambda = 1e-3;
  Evaluation e = evaluate(p, t, true);
  if (!std::isfinite(e.ll)) {
    o.t = t;
    o.reason = "the likelihood is not finite at the starting values";
    return o;
  }
  for (o.iterations = 0; o.iterations < max_iterations; ++o.iterations) {
    Eigen::VectorXd score;
    Eigen::MatrixXd F;
    score_fisher(p, e, score, F);
    const auto f = free_set(t, score, b);
    const Eigen::MatrixXd Ff = sub(F, f);
    const Eigen::VectorXd sf = sub(score, f);
    const double decrement = f.empty() ? 0.0 : sf.dot(Ff.ldlt().solve(sf));
    if (std::isfinite(decrement) && decrement < 1e-8) {
      o.t = t;
      o.converged = true;
      return o;
    }
    bool accepted = false;
    while (!accepted && lambda < 1e12) {
      Eigen::MatrixXd A = Ff;
      A.diagonal() += lambda * Ff.diagonal().cwiseMax(1e-300);
      const Eigen::VectorXd step = A.ldlt().solve(sf);
      Theta trial = t;
      for (std::size_t i = 0; i < f.size(); ++i) trial(f[i]) += step(static_cast<Eigen::Index>(i));
      trial = clamp(trial, b);
      const Evaluation et = evaluate(p, trial, false);
      if (et.ll > e.ll) {
        accepted = true;
        t = trial;
        e = evaluate(p, t, true);
        lambda = std::max(lambda / 3, 1e-12);
      } else {
        lambda *= 4;
      }
    }
    if (!accepted) {
      o.t = t;
      o.converged = decrement < 1e-4;  // the damped steps gain less than round-off can resolve
      if (!o.converged)
        o.reason =
            "the likelihood stopped improving with the Newton decrement at " + num(decrement);
      return o;
    }
  }
  o.t = t;
  o.reason = "no convergence in " + std::to_string(max_iterations) + " iterations";
  return o;
}

}  // namespace

namespace {

// The covariance of the reported parameters: the inverse Fisher information over every
// parameter that is fitted (including those resting on a bound, whose errors then are those of
// a free parameter), without nu while s_slow = 0. Returns false when it is singular.
bool covariance(const Problem& p, const Theta& t, const Bounds& b, Eigen::MatrixXd& cov,
                std::vector<int>& set) {
  const Evaluation e = evaluate(p, t, true);
  Eigen::VectorXd score;
  Eigen::MatrixXd F;
  score_fisher(p, e, score, F);
  set.clear();
  for (int i = 0; i < kParams; ++i)
    if (!b.fixed[static_cast<std::size_t>(i)] && !(i == 4 && !(t(3) > 0))) set.push_back(i);
  const Eigen::MatrixXd Fs = sub(F, set);
  // Scale to unit diagonal so that the rank test does not depend on the parameters' units.
  const Eigen::VectorXd d = Fs.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd C = d.asDiagonal() * Fs * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  if (!(eig.eigenvalues().minCoeff() > 1e-13 * eig.eigenvalues().maxCoeff())) return false;
  cov = d.asDiagonal() * C.inverse() * d.asDiagonal();
  return true;
}

// sqrt(v) and its upper 1-sigma step for a variance v >= 0 with error sv.
std::pair<double, double> std_of(double v, double sv) {
  const double s = std::sqrt(std::max(v, 0.0));
  return {s, std::sqrt(std::max(v, 0.0) + sv) - s};
}

// The three terms' expected variances within the window (their parts of a_0^2) as functions of
// theta, for the delta method.
std::array<double, 3> window_variances(const Problem& p, const Theta& t) {
  const OscillatorModel m = model_of(t, p.V);
  const double f = 1 - 1 / static_cast<double>(p.n);
  return {m.var_osc * osc_window(m.omega_0, m.gamma, p.dt, p.n),
          m.var_slow * slow_window(m.nu, p.dt, p.n), m.var_floor * f};
}

// The window variances and their standard errors sqrt(g^T C g) over the fitted set.
void window_errors(const Problem& p, const Theta& t, const Eigen::MatrixXd& cov,
                   const std::vector<int>& set, std::array<double, 3>& v,
                   std::array<double, 3>& err) {
  v = window_variances(p, t);
  constexpr double h = 1e-6;
  Eigen::MatrixXd G(3, static_cast<Eigen::Index>(set.size()));
  for (std::size_t j = 0; j < set.size(); ++j) {
    Theta tp = t, tm = t;
    tp(set[j]) += h;
    tm(set[j]) -= h;
    const auto vp = window_variances(p, tp), vm = window_variances(p, tm);
    for (Eigen::Index i = 0; i < 3; ++i)
      G(i, static_cast<Eigen::Index>(j)) =
          (vp[static_cast<std::size_t>(i)] - vm[static_cast<std::size_t>(i)]) / (2 * h);
  }
  const Eigen::MatrixXd C = G * cov * G.transpose();
  for (std::size_t i = 0; i < 3; ++i)
    err[i] =
        std::sqrt(std::max(C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)), 0.0));
}

void fill_values(const Problem& p, const Theta& t, const Eigen::MatrixXd& cov,
                 const std::vector<int>& set, OscillatorFit& r) {
  Eigen::Matrix<double, kParams, kParams> c;
  c.setConstant(nan);
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = 0; j < set.size(); ++j)
      c(set[i], set[j]) = cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  const OscillatorModel m = model_of(t, p.V);
  r.omega_0 = m.omega_0;
  r.omega_0_err = m.omega_0 * std::sqrt(c(0, 0));
  r.gamma = m.gamma;
  r.gamma_err = m.gamma * std::sqrt(c(1, 1));
  r.Q = m.omega_0 / m.gamma;
  r.cov_ln_omega_gamma = c(0, 1);
  r.Q_err = r.Q * std::sqrt(std::max(c(0, 0) + c(1, 1) - 2 * c(0, 1), 0.0));
  std::array<double, 3> v{}, e{};
  window_errors(p, t, cov, set, v, e);
  r.s_osc = std::sqrt(v[0]);
  r.s_osc_err = e[0] / (2 * r.s_osc);
  std::tie(r.s_slow, r.s_slow_err) = std_of(v[1], e[1]);
  std::tie(r.s_floor, r.s_floor_err) = std_of(v[2], e[2]);
  r.nu = m.nu;
  r.nu_err = m.nu * std::sqrt(c(4, 4));
}

// chi2_dof over blocks of ratios and the deviance per bin (OscillatorFit).
void goodness(const Problem& p, const Theta& t, OscillatorFit& r) {
  const Evaluation e = evaluate(p, t, false);
  const std::size_t N = p.I.size(), m = std::max<std::size_t>(1, N / 32), B = N / m;
  double chi2 = 0, dev = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double q = p.I[i] / e.E[i];
    dev += 2 * (q - std::log(q) - 1);
  }
  for (std::size_t blk = 0; blk < B; ++blk) {
    double mean = 0;
    for (std::size_t i = blk * m; i < (blk + 1) * m; ++i) mean += p.I[i] / e.E[i];
    mean /= static_cast<double>(m);
    chi2 += static_cast<double>(m) * (mean - 1) * (mean - 1);
  }
  r.log_likelihood = e.ll;
  r.bins = N;
  r.blocks = B;
  r.deviance_per_bin = dev / static_cast<double>(N);
  r.chi2_dof = B > r.free_parameters ? chi2 / static_cast<double>(B - r.free_parameters) : nan;
}

// Why a converged optimum is still not a measurement: omega_0 or gamma on a bound, or the
// oscillator's variance at its floor (no oscillation left to measure).
std::string bound_reason(const Theta& t, const Bounds& b, const Problem& p) {
  if (t(0) <= b.lo(0) || t(0) >= b.hi(0))
    return "omega_0 = " + num(std::exp(t(0))) + " at the edge of the fit band";
  if (t(2) <= b.lo(2)) return "s_osc at its lower bound: no oscillator left in the fit";
  if (t(1) <= b.lo(1))
    return "gamma at its lower bound " + num(std::exp(b.lo(1))) +
           ": the line is narrower than the window's resolution 2 pi / T = " + num(p.d_omega);
  if (t(1) >= b.hi(1)) return "gamma at its upper bound " + num(std::exp(b.hi(1)));
  return "";
}

}  // namespace

namespace {

// The starting points: the caller's (from a Welch peak) and a geometric grid of omega_0 over the
// band, from 2 bins to 0.7 of its top, each with Q = 2 (the middle of the study's Q of 1 to 20):
// a broad peak over a short window leaves the likelihood with several maxima (the oscillator
// taking the slow band, or pressed against an edge of the band), and one start from a Welch
// peak that sits in the slow band finds the wrong one.
std::vector<OscillatorStart> starting_points(const Problem& p, const OscillatorStart& s, int grid) {
  std::vector<OscillatorStart> out{s};
  const double lo = 2 * p.d_omega, hi = 0.7 * static_cast<double>(p.k.back()) * p.d_omega;
  for (int i = 0; i < grid && hi > lo; ++i) {
    const double w = lo * std::pow(hi / lo, grid > 1 ? i / (grid - 1.0) : 0.5);
    out.push_back({w, 0.5 * w});
  }
  return out;
}

// The best of the starts: the highest likelihood among the interior converged maxima when one
// of them is within kBoundaryLikelihood of the highest overall, else the highest overall (then
// on a bound or unconverged, and flagged so). Why not always the highest: over a short window
// the largest of some 50 exponential periodogram bins is an outlier of about ln 50 ~ 4 times its
// mean, and a line narrower than the window's resolution (gamma on its lower bound) that fits
// it alone gains about 1.5 to 3 in log likelihood over the broad resonance. A gain below 3, half
// the 95 % point 5.99 of chi^2 with the 2 degrees of freedom (omega_0, gamma) in which the two
// maxima differ, is not evidence for the boundary solution, which is no measurement anyway.
constexpr double kBoundaryLikelihood = 3.0;

Optimum best_optimum(const Problem& p, const OscillatorStart& start, const OscillatorOptions& opt,
                     const Bounds& b, int& starts) {
  Optimum best, best_interior;
  double best_ll = -std::numeric_limits<double>::infinity(), interior_ll = best_ll;
  const auto points = starting_points(p, start, opt.grid_starts);
  starts = static_cast<int>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // The caller's start is checked (bad input throws); a grid start is valid by construction.
    const Optimum o = maximise(p, start_theta(p, points[i], opt, b), b, opt.max_iterations);
    const double ll = evaluate(p, o.t, false).ll;
    if (i == 0 || ll > best_ll) best = o, best_ll = ll;
    if (o.converged && bound_reason(o.t, b, p).empty() && ll > interior_ll)
      best_interior = o, interior_ll = ll;
  }
  return interior_ll >= best_ll - kBoundaryLikelihood ? best_interior : best;
}

}  // namespace

OscillatorFit fit_oscillator(std::span<const double> x, double dt, const OscillatorStart& start,
                             const OscillatorOptions& opt) {
  const Problem p = make_problem(x, dt, opt);
  const Bounds b = make_bounds(p, start, opt);
  OscillatorFit r;
  const Optimum o = best_optimum(p, start, opt, b, r.starts);
  r.iterations = o.iterations;
  r.converged = o.converged;
  r.reason = o.reason;
  r.omega_fit_lo = p.d_omega;
  r.omega_fit_hi = static_cast<double>(p.k.back()) * p.d_omega;
  Eigen::MatrixXd cov;
  std::vector<int> set;
  if (covariance(p, o.t, b, cov, set)) {
    fill_values(p, o.t, cov, set, r);
  } else {
    fill_values(p, o.t,
                Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(set.size()),
                                          static_cast<Eigen::Index>(set.size()), nan),
                set, r);
    r.converged = false;
    if (r.reason.empty()) r.reason = "the Fisher information is singular: no standard errors";
  }
  r.free_parameters = set.size();
  goodness(p, o.t, r);
  // An optimum on a bound is flagged as such, converged or not: its values are not those of
  // an interior maximum and their errors mean nothing.
  // One exception: a converged line narrower than the window's resolution (gamma on its lower
  // bound, omega_0 inside the band) has a measured omega_0 but only an upper limit on gamma; it
  // stays converged, flagged at_bound, and its gamma and Q are no measurement (lfo leaves them
  // out of the means).
  if (const std::string why = bound_reason(o.t, b, p); !why.empty()) {
    const bool narrow_line = r.converged && why.rfind("gamma at its lower bound", 0) == 0;
    r.at_bound = true;
    r.reason = r.converged || r.reason.empty() ? why : r.reason + "; " + why;
    r.converged = narrow_line;
  }
  return r;
}

SegmentChoice choose_welch_segment(double gamma, double dt, std::size_t n, double bins_per_width) {
  if (!(gamma > 0) || !std::isfinite(gamma) || !(dt > 0) || !(bins_per_width > 0))
    throw std::invalid_argument("choose_welch_segment: gamma = " + num(gamma) +
                                ", dt = " + num(dt) + "; need both > 0");
  if (n < 10)
    throw std::invalid_argument("choose_welch_segment: " + std::to_string(n) +
                                " samples cannot hold 4 segments of at least 4");
  const auto segments = [n](std::size_t M) { return (n - M) / (M / 2) + 1; };
  std::size_t M_max = std::min(n, static_cast<std::size_t>(static_cast<double>(n) / 2.5) + 2);
  while (M_max > 4 && segments(M_max) < 4) --M_max;
  const double want = std::ceil(bins_per_width * 2 * pi / (gamma * dt));
  SegmentChoice c;
  c.capped = !(want <= static_cast<double>(M_max));
  c.samples = c.capped ? M_max : std::max<std::size_t>(4, static_cast<std::size_t>(want));
  c.segments = segments(c.samples);
  c.bins_per_gamma = gamma * static_cast<double>(c.samples) * dt / (2 * pi);
  c.reason = c.capped ? "capped at " + std::to_string(c.segments) +
                            " segments of the window: gamma spans " + num(c.bins_per_gamma) +
                            " bins, not the " + num(bins_per_width) + " wanted"
                      : "gamma spans " + num(c.bins_per_gamma) + " bins (at least " +
                            num(bins_per_width) + "), " + std::to_string(c.segments) + " segments";
  return c;
}

}  // namespace analysis
