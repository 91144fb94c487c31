#include "analysis/whittle.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/number_text.h"

namespace analysis::whittle {

namespace {

constexpr double pi = std::numbers::pi;

std::string num(double x) {
  return core::number_text(x, 6);
}

// e^a - 1 for a = x + i y from expm1(x) and exp(x), without the cancellation of exp(a) - 1 for
// small |a| (the triangle sums divide by 1 - q with q close to 1 near a sharp resonance).
cplx expm1c(double em1x, double ex, double y) {
  // one sine and cosine of y/2: cos y = 1 - 2 s^2, sin y = 2 s c
  const double s = std::sin(0.5 * y), c = std::cos(0.5 * y), s2 = 2 * s * s;
  return {em1x * (1 - s2) - s2, ex * 2 * s * c};
}

cplx expm1c(cplx a) {
  return expm1c(std::expm1(a.real()), std::exp(a.real()), a.imag());
}

// What a term's triangle sum needs that does not depend on the bin: with q = exp(r dt - i phi)
// and phi = 2 pi k / n, q^n = exp(r n dt), u = 1 - q^n.
struct RootParts {
  cplx A, r, u;
  double em1x = 0, ex = 0;
};

RootParts root_parts(const Exponential& e, double dt, std::size_t n) {
  const double x = (e.r * dt).real();
  return {e.A, e.r, -expm1c(e.r * (dt * static_cast<double>(n))), std::expm1(x), std::exp(x)};
}

// sum_{tau=0}^{n-1} (1 - tau/n) q^tau: with w = 1 - q the geometric and arithmetico-geometric
// series combine to 1/w - q u / (n w^2).
cplx triangle_sum(const RootParts& p, double dt, std::size_t n, double phi) {
  const cplx w = -expm1c(p.em1x, p.ex, (p.r * dt - cplx(0, phi)).imag());
  const cplx q = 1.0 - w;
  return 1.0 / w - q * p.u / (static_cast<double>(n) * w * w);
}

template <std::size_t J>
double unit_at(const std::array<RootParts, J>& parts, std::size_t count, double dt, std::size_t n,
               std::size_t k) {
  const double phi = 2 * pi * static_cast<double>(k) / static_cast<double>(n);
  cplx s = 0;
  for (std::size_t j = 0; j < count; ++j) s += parts[j].A * triangle_sum(parts[j], dt, n, phi);
  return dt / pi * (2 * s.real() - 1.0);
}

constexpr std::size_t kMaxTerms = 4;

std::array<RootParts, kMaxTerms> all_parts(std::span<const Exponential> terms, double dt,
                                           std::size_t n) {
  if (terms.size() > kMaxTerms)
    throw std::invalid_argument("whittle: a term of more than 4 exponentials");
  std::array<RootParts, kMaxTerms> parts{};
  for (std::size_t j = 0; j < terms.size(); ++j) parts[j] = root_parts(terms[j], dt, n);
  return parts;
}

[[noreturn]] void bad(const std::string& what, const std::string& message) {
  throw std::invalid_argument(what + ": " + message);
}

}  // namespace

std::array<Exponential, 2> resonance_terms(double omega_0, double gamma) {
  cplx l = std::sqrt(cplx(0.25 * gamma * gamma - omega_0 * omega_0, 0));
  if (std::abs(l) < 1e-7 * omega_0) l = cplx(1e-7 * omega_0, 0);
  const cplx b = gamma / (2.0 * l);
  return {{{0.5 * (1.0 + b), -0.5 * gamma + l}, {0.5 * (1.0 - b), -0.5 * gamma - l}}};
}

std::array<Exponential, 1> ou_terms(double nu) {
  return {{{1.0, -nu}}};
}

double expected_unit(std::span<const Exponential> terms, double dt, std::size_t n, std::size_t k) {
  return unit_at(all_parts(terms, dt, n), terms.size(), dt, n, k);
}

void expected_units(std::span<const Exponential> terms, double dt, std::size_t n,
                    std::span<const std::size_t> bins, std::span<double> out) {
  const auto parts = all_parts(terms, dt, n);
  for (std::size_t i = 0; i < bins.size(); ++i)
    out[i] = unit_at(parts, terms.size(), dt, n, bins[i]);
}

double window_fraction(std::span<const Exponential> terms, double dt, std::size_t n) {
  const auto parts = all_parts(terms, dt, n);
  cplx s = 0;
  for (std::size_t j = 0; j < terms.size(); ++j)
    s += parts[j].A * triangle_sum(parts[j], dt, n, 0.0);
  return 1 - (2 * s.real() - 1) / static_cast<double>(n);
}

namespace {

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

}  // namespace

Series prepare_series(std::span<const double> x, double dt, double omega_max,
                      const std::string& what) {
  const std::size_t n = x.size();
  if (!(dt > 0) || !std::isfinite(dt))
    bad(what, "sampling interval dt = " + num(dt) + "; need dt > 0");
  if (n < 64) bad(what, std::to_string(n) + " samples; need at least 64");
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]))
      bad(what,
          "sample " + std::to_string(i) + " is " + num(x[i]) + "; every sample must be finite");
    mean += x[i];
  }
  mean /= static_cast<double>(n);
  double V = 0;
  for (const double v : x) V += (v - mean) * (v - mean);
  V /= static_cast<double>(n - 1);
  if (!(std::sqrt(V) > 1e-12 * std::max(std::abs(mean), 1e-300)))
    bad(what, "the series is constant (mean " + num(mean) + "); nothing to fit");
  Series s;
  s.dt = dt;
  s.n = n;
  s.mean = mean;
  s.V = V;
  s.d_omega = 2 * pi / (static_cast<double>(n) * dt);
  const double w_hi = omega_max > 0 ? omega_max : 0.5 * pi / dt;
  if (!std::isfinite(w_hi) || w_hi > pi / dt)
    bad(what, "band top omega_max = " + num(w_hi) + " above the Nyquist frequency " + num(pi / dt));
  const auto k_hi = std::min(static_cast<std::size_t>(w_hi / s.d_omega), (n - 1) / 2);
  if (k_hi < 16)
    bad(what, "the band up to omega = " + num(w_hi) + " holds " + std::to_string(k_hi) +
                  " Fourier bins of the " + num(static_cast<double>(n) * dt) +
                  " time units; need at least 16 (a longer series or a wider band)");
  const auto I = periodogram(x, mean, dt, k_hi);
  for (std::size_t k = 1; k <= k_hi; ++k) {
    s.k.push_back(k);
    s.I.push_back(I[k]);
  }
  return s;
}

Eigen::VectorXd clamp(const Eigen::VectorXd& t, const Bounds& b) {
  return t.cwiseMax(b.lo).cwiseMin(b.hi);
}

double log_likelihood(const Data& d, const Eigen::VectorXd& E) {
  double ll = 0;
  for (Eigen::Index i = 0; i < E.size(); ++i) ll -= d.m(i) * std::log(E(i)) + d.I(i) / E(i);
  return std::isfinite(ll) ? ll : -std::numeric_limits<double>::infinity();
}

namespace {

bool gated_off(const Eigen::VectorXd& t, const Bounds& b, int i) {
  const int g = b.gate[static_cast<std::size_t>(i)];
  return g >= 0 && !(t(g) > 0);
}

// The parameters free to move: not fixed, not gated off, not pressed against a bound.
std::vector<int> free_set(const Eigen::VectorXd& t, const Eigen::VectorXd& score, const Bounds& b) {
  std::vector<int> f;
  for (int i = 0; i < static_cast<int>(t.size()); ++i) {
    if (b.fixed[static_cast<std::size_t>(i)] || gated_off(t, b, i)) continue;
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

struct Evaluation {
  Eigen::VectorXd E;
  Eigen::MatrixXd J;
  double ll = 0;
};

Evaluation evaluate(const Data& d, const Model& model, const Eigen::VectorXd& t, bool jacobian) {
  Evaluation e;
  model(t, jacobian, e.E, e.J);
  e.ll = log_likelihood(d, e.E);
  return e;
}

void score_fisher(const Data& d, const Evaluation& e, Eigen::VectorXd& score, Eigen::MatrixXd& F) {
  const Eigen::VectorXd w = d.I.cwiseQuotient(e.E) - d.m;
  score = e.J.transpose() * w;
  F = e.J.transpose() * (d.m.asDiagonal() * e.J);
}

// How far a step reverses the previous one, rho = -(s . p) / (p . p) when that exceeds 0.3, else
// 0. Fisher scoring steps with the expected information; where the observed curvature along a
// direction is c times it (1 < c < 2: residuals large along it), the steps overshoot, each
// reversing the last by rho = c - 1, and the iteration creeps to the maximum as rho^k (0.97 per
// step seen in joint fits); the step divided by 1 + rho = c is the Newton step along it.
double reversal(const Eigen::VectorXd& s, const Eigen::VectorXd& p) {
  const double pp = p.squaredNorm();
  if (!(pp > 0)) return 0;
  const double rho = -s.dot(p) / pp;
  return rho > 0.3 && rho < 1 ? rho : 0;
}

}  // namespace

Optimum maximise(const Data& d, const Model& model, Eigen::VectorXd t, const Bounds& b,
                 int max_iterations) {
  Optimum o;
  double lambda = 1e-3;
  Evaluation e = evaluate(d, model, t, true);
  double decrement = std::numeric_limits<double>::infinity();
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(t.size());
  if (!std::isfinite(e.ll)) {
    o.t = t;
    o.reason = "the likelihood is not finite at the starting values";
    return o;
  }
  for (o.iterations = 0; o.iterations < max_iterations; ++o.iterations) {
    Eigen::VectorXd score;
    Eigen::MatrixXd F;
    score_fisher(d, e, score, F);
    const auto f = free_set(t, score, b);
    const Eigen::MatrixXd Ff = sub(F, f);
    const Eigen::VectorXd sf = sub(score, f);
    decrement = f.empty() ? 0.0 : sf.dot(Ff.ldlt().solve(sf));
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
      Eigen::VectorXd full = Eigen::VectorXd::Zero(t.size());
      for (std::size_t i = 0; i < f.size(); ++i) full(f[i]) = step(static_cast<Eigen::Index>(i));
      full /= 1 + reversal(full, previous);
      const Eigen::VectorXd trial = clamp(t + full, b);
      const Evaluation et = evaluate(d, model, trial, false);
      if (et.ll > e.ll) {
        accepted = true;
        previous = trial - t;
        t = trial;
        e = evaluate(d, model, t, true);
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
  o.reason = "no convergence in " + std::to_string(max_iterations) +
             " iterations (Newton decrement " + num(decrement) + ")";
  return o;
}

bool covariance(const Data& d, const Model& model, const Eigen::VectorXd& t, const Bounds& b,
                Eigen::MatrixXd& cov, std::vector<int>& set) {
  const Evaluation e = evaluate(d, model, t, true);
  Eigen::VectorXd score;
  Eigen::MatrixXd F;
  score_fisher(d, e, score, F);
  set.clear();
  for (int i = 0; i < static_cast<int>(t.size()); ++i)
    if (!b.fixed[static_cast<std::size_t>(i)] && !gated_off(t, b, i)) set.push_back(i);
  if (set.empty()) return false;
  const Eigen::MatrixXd Fs = sub(F, set);
  // Scale to unit diagonal so that the rank test does not depend on the parameters' units.
  const Eigen::VectorXd s = Fs.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd C = s.asDiagonal() * Fs * s.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  if (!(eig.eigenvalues().minCoeff() > 1e-13 * eig.eigenvalues().maxCoeff())) return false;
  cov = s.asDiagonal() * C.inverse() * s.asDiagonal();
  return true;
}

namespace {

// T and its derivative in the root r: with dq/dr = dt q, dw/dr = -dt q, du/dr = -n dt (1 - u),
// dT/dr = (dt q / w^2) [2 - u - u/n - 2 q u / (n w)].
void triangle_sum_d(const RootParts& p, double dt, std::size_t n, double phi, cplx& T, cplx& dT) {
  const cplx w = -expm1c(p.em1x, p.ex, (p.r * dt - cplx(0, phi)).imag());
  const cplx q = 1.0 - w;
  const double nn = static_cast<double>(n);
  T = 1.0 / w - q * p.u / (nn * w * w);
  dT = dt * q / (w * w) * (2.0 - p.u - p.u / nn - 2.0 * q * p.u / (nn * w));
}

// The unit expectation and its derivatives in P parameters at every bin, d[p][j] holding
// (dA_j, dr_j) of root j per unit change of parameter p.
template <std::size_t J, std::size_t P>
ResonanceUnits units_analytic(const std::array<Exponential, J>& terms,
                              const std::array<std::array<Exponential, J>, P>& d, double dt,
                              std::size_t n, std::span<const std::size_t> bins) {
  std::array<RootParts, J> parts;
  for (std::size_t j = 0; j < J; ++j) parts[j] = root_parts(terms[j], dt, n);
  const auto N = static_cast<Eigen::Index>(bins.size());
  ResonanceUnits r;
  r.u.resize(N);
  r.d_ln_omega.resize(N);
  if (P > 1) r.d_ln_gamma.resize(N);
  for (Eigen::Index i = 0; i < N; ++i) {
    const double phi =
        2 * pi * static_cast<double>(bins[static_cast<std::size_t>(i)]) / static_cast<double>(n);
    cplx s = 0;
    std::array<cplx, P> ds{};
    for (std::size_t j = 0; j < J; ++j) {
      cplx T, dT;
      triangle_sum_d(parts[j], dt, n, phi, T, dT);
      s += terms[j].A * T;
      for (std::size_t k = 0; k < P; ++k) ds[k] += d[k][j].A * T + terms[j].A * dT * d[k][j].r;
    }
    r.u(i) = dt / pi * (2 * s.real() - 1.0);
    r.d_ln_omega(i) = dt / pi * 2 * ds[0].real();
    if constexpr (P > 1) r.d_ln_gamma(i) = dt / pi * 2 * ds[1].real();
  }
  return r;
}

// Near critical damping (l -> 0) the two roots' weights grow as 1 / l and their derivatives as
// 1 / l^3, cancelling in the sum: there the derivatives are central differences of step 1e-5.
ResonanceUnits resonance_units_by_differences(double omega_0, double gamma, double dt,
                                              std::size_t n, std::span<const std::size_t> bins) {
  constexpr double h = 1e-5;
  const auto N = static_cast<Eigen::Index>(bins.size());
  const auto unit = [&](double w, double g) {
    Eigen::VectorXd v(N);
    expected_units(resonance_terms(w, g), dt, n, bins, {v.data(), bins.size()});
    return v;
  };
  const double eh = std::exp(h), emh = std::exp(-h);
  return {unit(omega_0, gamma), (unit(omega_0 * eh, gamma) - unit(omega_0 * emh, gamma)) / (2 * h),
          (unit(omega_0, gamma * eh) - unit(omega_0, gamma * emh)) / (2 * h)};
}

}  // namespace

ResonanceUnits resonance_units(double omega_0, double gamma, double dt, std::size_t n,
                               std::span<const std::size_t> bins, bool derivatives) {
  const auto terms = resonance_terms(omega_0, gamma);
  if (!derivatives) {
    ResonanceUnits r;
    r.u.resize(static_cast<Eigen::Index>(bins.size()));
    expected_units(terms, dt, n, bins, {r.u.data(), bins.size()});
    return r;
  }
  const cplx l = terms[0].r + 0.5 * gamma;
  if (std::abs(l) < 1e-3 * omega_0)
    return resonance_units_by_differences(omega_0, gamma, dt, n, bins);
  // r = -gamma/2 +- l, A = (1 +- gamma / (2 l)) / 2, l = sqrt(gamma^2/4 - omega_0^2):
  // d/d ln omega_0: dr = -+ omega_0^2 / l, dA = +- gamma omega_0^2 / (4 l^3);
  // d/d ln gamma: dr = -gamma/2 +- gamma^2 / (4 l), dA = +- (gamma / (4 l) - gamma^3 / (16 l^3)).
  const double w2 = omega_0 * omega_0, g = gamma;
  const cplx l3 = l * l * l;
  const cplx drw = -w2 / l, dAw = g * w2 / (4.0 * l3);
  const cplx drg = g * g / (4.0 * l), dAg = g / (4.0 * l) - g * g * g / (16.0 * l3);
  const std::array<std::array<Exponential, 2>, 2> d{
      {{{{dAw, drw}, {-dAw, -drw}}}, {{{dAg, -0.5 * g + drg}, {-dAg, -0.5 * g - drg}}}}};
  return units_analytic(terms, d, dt, n, bins);
}

ResonanceUnits ou_units(double nu, double dt, std::size_t n, std::span<const std::size_t> bins,
                        bool derivatives) {
  const auto terms = ou_terms(nu);
  if (!derivatives) {
    ResonanceUnits r;
    r.u.resize(static_cast<Eigen::Index>(bins.size()));
    expected_units(terms, dt, n, bins, {r.u.data(), bins.size()});
    return r;
  }
  const std::array<std::array<Exponential, 1>, 1> d{{{{{0.0, -nu}}}}};
  return units_analytic(terms, d, dt, n, bins);
}

std::size_t select_optimum(std::span<const Candidate> c) {
  std::size_t best = 0, interior = c.size();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].ll > c[best].ll) best = i;
    if (c[i].interior && (interior == c.size() || c[i].ll > c[interior].ll)) interior = i;
  }
  return interior < c.size() && c[interior].ll >= c[best].ll - kBoundaryLikelihood ? interior
                                                                                   : best;
}

std::vector<double> delta_errors(
    const std::function<std::vector<double>(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& t,
    const Eigen::MatrixXd& cov, const std::vector<int>& set) {
  constexpr double h = 1e-6;
  const std::size_t n = f(t).size();
  Eigen::MatrixXd G(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(set.size()));
  for (std::size_t j = 0; j < set.size(); ++j) {
    Eigen::VectorXd tp = t, tm = t;
    tp(set[j]) += h;
    tm(set[j]) -= h;
    const auto vp = f(tp), vm = f(tm);
    for (std::size_t i = 0; i < n; ++i)
      G(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (vp[i] - vm[i]) / (2 * h);
  }
  const Eigen::MatrixXd C = G * cov * G.transpose();
  std::vector<double> err(n);
  for (std::size_t i = 0; i < n; ++i)
    err[i] =
        std::sqrt(std::max(C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)), 0.0));
  return err;
}

BlockChi2 block_chi2(std::span<const double> ratios) {
  BlockChi2 g;
  const std::size_t N = ratios.size(), m = std::max<std::size_t>(1, N / 32), B = N / m;
  for (const double q : ratios) g.deviance += 2 * (q - std::log(q) - 1);
  for (std::size_t blk = 0; blk < B; ++blk) {
    double mean = 0;
    for (std::size_t i = blk * m; i < (blk + 1) * m; ++i) mean += ratios[i];
    mean /= static_cast<double>(m);
    g.chi2 += static_cast<double>(m) * (mean - 1) * (mean - 1);
  }
  g.blocks = B;
  g.bins = N;
  return g;
}

std::vector<double> resonance_grid(double d_omega, double omega_top, int grid) {
  std::vector<double> out;
  const double lo = 2 * d_omega, hi = 0.7 * omega_top;
  for (int i = 0; i < grid && hi > lo; ++i)
    out.push_back(lo * std::pow(hi / lo, grid > 1 ? i / (grid - 1.0) : 0.5));
  return out;
}

std::string resonance_bound_reason(const Eigen::VectorXd& t, const whittle::Bounds& b,
                                   double d_omega) {
  if (t(0) <= b.lo(0) || t(0) >= b.hi(0))
    return "omega_0 = " + num(std::exp(t(0))) + " at the edge of the fit band";
  if (t(2) <= b.lo(2)) return "s_osc at its lower bound: no oscillator left in the fit";
  if (t(1) <= b.lo(1))
    return "gamma at its lower bound " + num(std::exp(b.lo(1))) +
           ": the line is narrower than the window's resolution 2 pi / T = " + num(d_omega);
  if (t(1) >= b.hi(1)) return "gamma at its upper bound " + num(std::exp(b.hi(1)));
  return "";
}

void fill_resonance(double omega_0, double gamma, const Eigen::Matrix2d& c, double& w,
                    double& w_err, double& g, double& g_err, double& Q, double& Q_err) {
  w = omega_0;
  w_err = omega_0 * std::sqrt(c(0, 0));
  g = gamma;
  g_err = gamma * std::sqrt(c(1, 1));
  Q = omega_0 / gamma;
  Q_err = Q * std::sqrt(std::max(c(0, 0) + c(1, 1) - 2 * c(0, 1), 0.0));
}

void flag_bound(const std::string& why, bool& converged, bool& at_bound, std::string& reason) {
  if (why.empty()) return;
  // One exception: a converged line narrower than the window's resolution (gamma on its lower
  // bound, omega_0 inside the band) has a measured omega_0 but only an upper limit on gamma; it
  // stays converged, flagged at_bound, and its gamma and Q are no measurement.
  const bool narrow_line = converged && why.rfind("gamma at its lower bound", 0) == 0;
  at_bound = true;
  reason = converged || reason.empty() ? why : reason + "; " + why;
  converged = narrow_line;
}

std::pair<double, double> std_of(double v, double sv) {
  const double s = std::sqrt(std::max(v, 0.0));
  return {s, std::sqrt(std::max(v, 0.0) + sv) - s};
}

}  // namespace analysis::whittle
