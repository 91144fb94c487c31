#include "analysis/oscillator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "analysis/whittle.h"
#include "core/number_text.h"

namespace analysis {

namespace {

using whittle::cplx;
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr int kParams = 6;  // ln omega_0, ln gamma, ln var_osc, var_slow / V, ln nu, var_floor / V

std::string num(double x) {
  return core::number_text(x, 6);
}

double osc_unit(double omega_0, double gamma, double dt, std::size_t n, std::size_t k) {
  return whittle::expected_unit(whittle::resonance_terms(omega_0, gamma), dt, n, k);
}

double slow_unit(double nu, double dt, std::size_t n, std::size_t k) {
  return whittle::expected_unit(whittle::ou_terms(nu), dt, n, k);
}

// The expected sample variance (1/n) within the window of the unit-variance terms. A term slower
// than the window shows only this part of its variance (a linear drift: the product s^2 nu,
// which is all the data determine).
double osc_window(double omega_0, double gamma, double dt, std::size_t n) {
  return whittle::window_fraction(whittle::resonance_terms(omega_0, gamma), dt, n);
}

double slow_window(double nu, double dt, std::size_t n) {
  return whittle::window_fraction(whittle::ou_terms(nu), dt, n);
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
  for (const auto& [A, r] : whittle::resonance_terms(m.omega_0, m.gamma))
    c += A * std::exp(r * tau);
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

using Theta = Eigen::VectorXd;

// The band's periodogram and the likelihood's data (one series: each bin once).
struct Problem {
  whittle::Series s;
  whittle::Data data;
  double w_hi = 0;  // the top bin's frequency
};

Problem make_problem(std::span<const double> x, double dt, const OscillatorOptions& opt) {
  Problem p;
  p.s = whittle::prepare_series(x, dt, opt.omega_max, "oscillator fit");
  const auto N = static_cast<Eigen::Index>(p.s.I.size());
  p.data.I = Eigen::Map<const Eigen::VectorXd>(p.s.I.data(), N);
  p.data.m = Eigen::VectorXd::Ones(N);
  p.w_hi = static_cast<double>(p.s.k.back()) * p.s.d_omega;
  return p;
}

OscillatorModel model_of(const Theta& t, double V) {
  return {std::exp(t(0)), std::exp(t(1)), std::exp(t(2)), V * t(3), std::exp(t(4)), V * t(5)};
}

// The expected periodogram at every bin of the band and optionally d ln E / d theta (central
// differences for the rates, exact for the variances, which enter linearly).
void expectation(const whittle::Series& s, const Theta& t, bool jacobian, Eigen::VectorXd& E,
                 Eigen::MatrixXd& J) {
  const OscillatorModel m = model_of(t, s.V);
  const auto o = whittle::resonance_units(m.omega_0, m.gamma, s.dt, s.n, s.k, jacobian);
  const auto u = whittle::ou_units(m.nu, s.dt, s.n, s.k, jacobian);
  const double floor_unit = s.dt / pi;
  E = m.var_osc * o.u + m.var_slow * u.u +
      Eigen::VectorXd::Constant(o.u.size(), m.var_floor * floor_unit);
  if (!jacobian) return;
  J.resize(E.size(), kParams);
  J.col(0) = m.var_osc * o.d_ln_omega.cwiseQuotient(E);
  J.col(1) = m.var_osc * o.d_ln_gamma.cwiseQuotient(E);
  J.col(2) = m.var_osc * o.u.cwiseQuotient(E);
  J.col(3) = s.V * u.u.cwiseQuotient(E);
  J.col(4) = m.var_slow * u.d_ln_omega.cwiseQuotient(E);
  J.col(5) = (s.V * floor_unit) * E.cwiseInverse();
}

whittle::Model model_for(const Problem& p) {
  return [&p](const Theta& t, bool jac, Eigen::VectorXd& E, Eigen::MatrixXd& J) {
    expectation(p.s, t, jac, E, J);
  };
}

double ll_at(const Problem& p, const Theta& t) {
  Eigen::VectorXd E;
  Eigen::MatrixXd J;
  expectation(p.s, t, false, E, J);
  return whittle::log_likelihood(p.data, E);
}

whittle::Bounds make_bounds(const Problem& p, const OscillatorStart& s,
                            const OscillatorOptions& opt) {
  const double d_omega = p.s.d_omega, V = p.s.V;
  whittle::Bounds b;
  b.lo.resize(kParams);
  b.hi.resize(kParams);
  // nu below omega_0 / 2 keeps the slow term a background, not a second resonance; above a
  // tenth of the window's resolution it still differs from a constant.
  b.lo << std::log(d_omega), std::log(0.01 * d_omega), std::log(1e-12 * V), 0,
      std::log(0.1 * d_omega), 0;
  b.hi << std::log(p.w_hi), std::log(4 * p.w_hi), std::log(100 * V), 100,
      std::log(std::max(0.5 * s.omega_0, d_omega)), 100;
  b.fixed.assign(kParams, false);
  b.fixed[3] = b.fixed[4] = !opt.slow;
  b.fixed[5] = !opt.floor;
  b.gate.assign(kParams, -1);
  b.gate[4] = 3;  // nu only while the slow term exists
  return b;
}

Theta start_theta(const Problem& p, const OscillatorStart& s, const OscillatorOptions& opt,
                  const whittle::Bounds& b) {
  if (!(s.omega_0 > 0) || !std::isfinite(s.omega_0) || !(s.gamma > 0) || !std::isfinite(s.gamma))
    throw std::invalid_argument("oscillator fit: starting values omega_0 = " + num(s.omega_0) +
                                ", gamma = " + num(s.gamma) + "; need both > 0");
  // The floor from the top tenth of the band, where the oscillator has fallen off.
  const std::size_t N = p.s.I.size(), top = std::max<std::size_t>(1, N / 10);
  double level = 0;
  for (std::size_t i = N - top; i < N; ++i) level += p.s.I[i];
  level /= static_cast<double>(top);
  Theta t(kParams);
  t << std::log(s.omega_0), std::log(s.gamma), std::log(0.8 * p.s.V), opt.slow ? 0.05 : 0, 0,
      opt.floor ? std::min(0.5 * level * pi / p.s.dt / p.s.V, 0.1) : 0;
  t(4) = 0.5 * (b.lo(4) + b.hi(4));
  return whittle::clamp(t, b);
}

// The three terms' expected variances within the window (their parts of a_0^2) as functions of
// theta, for the delta method.
std::vector<double> window_variances(const Problem& p, const Theta& t) {
  const OscillatorModel m = model_of(t, p.s.V);
  const std::size_t n = p.s.n;
  const double f = 1 - 1 / static_cast<double>(n);
  return {m.var_osc * osc_window(m.omega_0, m.gamma, p.s.dt, n),
          m.var_slow * slow_window(m.nu, p.s.dt, n), m.var_floor * f};
}

void fill_values(const Problem& p, const Theta& t, const Eigen::MatrixXd& cov,
                 const std::vector<int>& set, OscillatorFit& r) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(kParams, kParams, nan);
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = 0; j < set.size(); ++j)
      c(set[i], set[j]) = cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  const OscillatorModel m = model_of(t, p.s.V);
  whittle::fill_resonance(m.omega_0, m.gamma, c.topLeftCorner(2, 2), r.omega_0, r.omega_0_err,
                          r.gamma, r.gamma_err, r.Q, r.Q_err);
  r.cov_ln_omega_gamma = c(0, 1);
  const auto f = [&p](const Theta& x) { return window_variances(p, x); };
  const auto v = f(t);
  const auto e = whittle::delta_errors(f, t, cov, set);
  r.s_osc = std::sqrt(v[0]);
  r.s_osc_err = e[0] / (2 * r.s_osc);
  std::tie(r.s_slow, r.s_slow_err) = whittle::std_of(v[1], e[1]);
  std::tie(r.s_floor, r.s_floor_err) = whittle::std_of(v[2], e[2]);
  r.nu = m.nu;
  r.nu_err = m.nu * std::sqrt(c(4, 4));
}

// chi2_dof over blocks of ratios and the deviance per bin (OscillatorFit).
void goodness(const Problem& p, const Theta& t, OscillatorFit& r) {
  Eigen::VectorXd E;
  Eigen::MatrixXd J;
  expectation(p.s, t, false, E, J);
  const Eigen::VectorXd ratio = p.data.I.cwiseQuotient(E);
  const auto g = whittle::block_chi2({ratio.data(), static_cast<std::size_t>(ratio.size())});
  r.log_likelihood = whittle::log_likelihood(p.data, E);
  r.bins = g.bins;
  r.blocks = g.blocks;
  r.deviance_per_bin = g.deviance / static_cast<double>(g.bins);
  r.chi2_dof = g.blocks > r.free_parameters
                   ? g.chi2 / static_cast<double>(g.blocks - r.free_parameters)
                   : nan;
}

// The starting points: the caller's (from a Welch peak) and a geometric grid of omega_0 over the
// band (resonance_grid).
std::vector<OscillatorStart> starting_points(const Problem& p, const OscillatorStart& s, int grid) {
  std::vector<OscillatorStart> out{s};
  for (const double w : whittle::resonance_grid(p.s.d_omega, p.w_hi, grid))
    out.push_back({w, 0.5 * w});
  return out;
}

whittle::Optimum best_optimum(const Problem& p, const OscillatorStart& start,
                              const OscillatorOptions& opt, const whittle::Bounds& b, int& starts) {
  const auto points = starting_points(p, start, opt.grid_starts);
  starts = static_cast<int>(points.size());
  const auto model = model_for(p);
  std::vector<whittle::Candidate> c;
  for (const auto& point : points) {
    // The caller's start is checked (bad input throws); a grid start is valid by construction.
    auto o = whittle::maximise(p.data, model, start_theta(p, point, opt, b), b, opt.max_iterations);
    const double ll = ll_at(p, o.t);
    const bool interior =
        o.converged && whittle::resonance_bound_reason(o.t, b, p.s.d_omega).empty();
    c.push_back({std::move(o), ll, interior});
  }
  return c[whittle::select_optimum(c)].optimum;
}

}  // namespace

OscillatorFit fit_oscillator(std::span<const double> x, double dt, const OscillatorStart& start,
                             const OscillatorOptions& opt) {
  const Problem p = make_problem(x, dt, opt);
  const whittle::Bounds b = make_bounds(p, start, opt);
  OscillatorFit r;
  const whittle::Optimum o = best_optimum(p, start, opt, b, r.starts);
  r.iterations = o.iterations;
  r.converged = o.converged;
  r.reason = o.reason;
  r.omega_fit_lo = p.s.d_omega;
  r.omega_fit_hi = p.w_hi;
  Eigen::MatrixXd cov;
  std::vector<int> set;
  if (whittle::covariance(p.data, model_for(p), o.t, b, cov, set)) {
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
  // an interior maximum and their errors mean nothing (lfo leaves gamma and Q of a narrow line
  // out of the means).
  whittle::flag_bound(whittle::resonance_bound_reason(o.t, b, p.s.d_omega), r.converged, r.at_bound,
                      r.reason);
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
