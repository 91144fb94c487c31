#include "analysis/joint_oscillator.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "analysis/whittle.h"
#include "core/number_text.h"

namespace analysis {

namespace {

using whittle::cplx;
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// ln omega_0, ln gamma, ln var_osc, var_ou / V, ln nu, var_floor / V, var_res / V,
// ln(omega_s / omega_0), ln(gamma_s / omega_s)
constexpr int kParams = 9;
enum : int { kW, kG, kOsc, kOu, kNu, kFloor, kRes, kRatio, kQs };

std::string num(double x) {
  return core::number_text(x, 6);
}

[[noreturn]] void bad(const std::string& message) {
  throw std::invalid_argument("joint oscillator fit: " + message);
}

}  // namespace

double expected_periodogram(const JointModel& m, double dt, std::size_t n, std::size_t k) {
  return expected_periodogram(m.base, dt, n, k) +
         m.var_res *
             whittle::expected_unit(whittle::resonance_terms(m.omega_s, m.gamma_s), dt, n, k);
}

namespace {

// The exact step of x'' + gamma x' + omega^2 x = noise over dt: exp(A dt), A = [[0, 1],
// [-omega^2, -gamma]], as e^{-gamma dt/2} [cosh(l dt) I + sinh(l dt) / l (A + gamma/2 I)],
// l = sqrt(gamma^2/4 - omega^2) (complex when underdamped; sinh(l dt) / l -> dt at critical
// damping, taken from its series there).
Eigen::Matrix2d resonance_step(double omega, double gamma, double dt) {
  const cplx l = std::sqrt(cplx(0.25 * gamma * gamma - omega * omega, 0));
  const cplx z = l * dt;
  const cplx shl = std::abs(z) < 1e-4 ? dt * (1.0 + z * z / 6.0) : std::sinh(z) / l;
  const double e = std::exp(-0.5 * gamma * dt), ch = std::cosh(z).real(), sh = shl.real();
  Eigen::Matrix2d P;
  P << e * (ch + 0.5 * gamma * sh), e * sh, -omega * omega * e * sh, e * (ch - 0.5 * gamma * sh);
  return P;
}

// A lower-triangular L with L L^T = S for a symmetric S >= 0 (its negative round-off clipped).
Eigen::Matrix2d kick_factor(const Eigen::Matrix2d& S) {
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() == Eigen::Success) return llt.matrixL();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(S);
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

void add_resonance(double var, double omega, double gamma, double dt, core::Rng& rng,
                   std::vector<double>& x) {
  if (!(var > 0)) return;
  const Eigen::Matrix2d P = resonance_step(omega, gamma, dt);
  const Eigen::Matrix2d S = Eigen::Vector2d(var, omega * omega * var).asDiagonal();
  const Eigen::Matrix2d L = kick_factor(S - P * S * P.transpose());
  const double x0 = rng.normal(), v0 = rng.normal();  // in this order (determinism)
  Eigen::Vector2d y(std::sqrt(var) * x0, omega * std::sqrt(var) * v0);
  for (auto& xi : x) {
    xi += y(0);
    const double a = rng.normal(), b = rng.normal();
    y = P * y + L * Eigen::Vector2d(a, b);
  }
}

}  // namespace

std::vector<double> simulate_joint_model(const JointModel& m, double dt, std::size_t n,
                                         core::Rng& rng) {
  std::vector<double> x(n, 0.0);
  add_resonance(m.base.var_osc, m.base.omega_0, m.base.gamma, dt, rng, x);
  add_resonance(m.var_res, m.omega_s, m.gamma_s, dt, rng, x);
  if (m.base.var_slow > 0) {
    const double a = std::exp(-m.base.nu * dt), s = std::sqrt(m.base.var_slow);
    const double k = s * std::sqrt(-std::expm1(-2 * m.base.nu * dt));
    double v = s * rng.normal();
    for (auto& xi : x) {
      xi += v;
      v = a * v + k * rng.normal();
    }
  }
  if (m.base.var_floor > 0)
    for (auto& xi : x) xi += std::sqrt(m.base.var_floor) * rng.normal();
  return x;
}

namespace {

using Theta = Eigen::VectorXd;

// The seeds of one window length share the bins and E: one group, its periodograms summed.
struct Group {
  std::size_t n = 0;
  std::vector<std::size_t> k;
  std::vector<std::size_t> members;  // indices of the series
  Eigen::Index offset = 0;           // of its bins in the problem's
};

struct Problem {
  double dt = 0, V = 0, d_omega = 0, w_hi = 0;  // d_omega of the longest window
  std::vector<whittle::Series> series;
  std::vector<Group> groups;
  whittle::Data data;
};

Problem make_problem(std::span<const SeriesView> views, const JointOptions& opt) {
  if (views.empty()) bad("no series");
  Problem p;
  p.dt = views[0].dt;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const std::string what = "joint oscillator fit: series " + std::to_string(i + 1);
    if (i > 0 && !(std::abs(views[i].dt - p.dt) <= 1e-9 * std::abs(p.dt)))
      bad("series " + std::to_string(i + 1) + " is sampled every dt = " + num(views[i].dt) +
          ", series 1 every " + num(p.dt) + "; the seeds of one S_d share one sampling");
    p.series.push_back(whittle::prepare_series(views[i].x, p.dt, opt.omega_max, what));
  }
  std::vector<std::size_t> order(p.series.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p.series[a].n > p.series[b].n; });
  Eigen::Index bins = 0;
  for (const std::size_t i : order) {
    if (p.groups.empty() || p.groups.back().n != p.series[i].n) {
      p.groups.push_back({p.series[i].n, p.series[i].k, {}, bins});
      bins += static_cast<Eigen::Index>(p.series[i].k.size());
    }
    p.groups.back().members.push_back(i);
  }
  p.data.I = Eigen::VectorXd::Zero(bins);
  p.data.m = Eigen::VectorXd::Zero(bins);
  double V = 0;
  for (const auto& g : p.groups)
    for (const std::size_t i : g.members) {
      const auto N = static_cast<Eigen::Index>(g.k.size());
      p.data.I.segment(g.offset, N) += Eigen::Map<const Eigen::VectorXd>(p.series[i].I.data(), N);
      p.data.m.segment(g.offset, N).array() += 1;
      V += p.series[i].V;
    }
  p.V = V / static_cast<double>(p.series.size());
  p.d_omega = p.series[order.front()].d_omega;
  p.w_hi = 0;
  for (const auto& s : p.series)
    p.w_hi = std::max(p.w_hi, static_cast<double>(s.k.back()) * s.d_omega);
  return p;
}

JointModel model_of(const Theta& t, double V) {
  JointModel m;
  m.base = {std::exp(t(kW)), std::exp(t(kG)),  std::exp(t(kOsc)),
            V * t(kOu),      std::exp(t(kNu)), V * t(kFloor)};
  m.var_res = V * t(kRes);
  m.omega_s = m.base.omega_0 * std::exp(t(kRatio));
  m.gamma_s = m.omega_s * std::exp(t(kQs));
  return m;
}

// E at every bin of every group and, with jacobian, d ln E / d theta. omega_s and gamma_s scale
// with omega_0 (and with the ratio): their derivatives enter kW and kRatio through both.
void expectation(const Problem& p, bool with_res, const Theta& t, bool jacobian, Eigen::VectorXd& E,
                 Eigen::MatrixXd& J) {
  const JointModel m = model_of(t, p.V);
  const auto bins = p.data.I.size();
  E.resize(bins);
  if (jacobian) J = Eigen::MatrixXd::Zero(bins, kParams);
  const double floor_unit = p.dt / pi;
  for (const auto& g : p.groups) {
    const auto N = static_cast<Eigen::Index>(g.k.size());
    const auto o = whittle::resonance_units(m.base.omega_0, m.base.gamma, p.dt, g.n, g.k, jacobian);
    const auto u = whittle::ou_units(m.base.nu, p.dt, g.n, g.k, jacobian);
    Eigen::VectorXd e = m.base.var_osc * o.u + m.base.var_slow * u.u +
                        Eigen::VectorXd::Constant(N, m.base.var_floor * floor_unit);
    whittle::ResonanceUnits r;
    if (with_res) {
      r = whittle::resonance_units(m.omega_s, m.gamma_s, p.dt, g.n, g.k, jacobian);
      e += m.var_res * r.u;
    }
    E.segment(g.offset, N) = e;
    if (!jacobian) continue;
    auto Jg = J.middleRows(g.offset, N);
    Jg.col(kW) = m.base.var_osc * o.d_ln_omega;
    Jg.col(kG) = m.base.var_osc * o.d_ln_gamma;
    Jg.col(kOsc) = m.base.var_osc * o.u;
    Jg.col(kOu) = p.V * u.u;
    Jg.col(kNu) = m.base.var_slow * u.d_ln_omega;
    Jg.col(kFloor).setConstant(p.V * floor_unit);
    if (with_res) {
      const Eigen::VectorXd scale = m.var_res * (r.d_ln_omega + r.d_ln_gamma);
      Jg.col(kW) += scale;
      Jg.col(kRes) = p.V * r.u;
      Jg.col(kRatio) = scale;
      Jg.col(kQs) = m.var_res * r.d_ln_gamma;
    }
    for (Eigen::Index c = 0; c < kParams; ++c) Jg.col(c) = Jg.col(c).cwiseQuotient(e);
  }
}

whittle::Model model_for(const Problem& p, bool with_res) {
  return [&p, with_res](const Theta& t, bool jac, Eigen::VectorXd& E, Eigen::MatrixXd& J) {
    expectation(p, with_res, t, jac, E, J);
  };
}

double ll_at(const Problem& p, bool with_res, const Theta& t) {
  Eigen::VectorXd E;
  Eigen::MatrixXd J;
  expectation(p, with_res, t, false, E, J);
  return whittle::log_likelihood(p.data, E);
}

whittle::Bounds make_bounds(const Problem& p, const JointStart& s, const JointOptions& opt) {
  const double dw = p.d_omega, V = p.V;
  whittle::Bounds b;
  b.lo.resize(kParams);
  b.hi.resize(kParams);
  // As oscillator.cpp for the first six; the second resonance: omega_s / omega_0 from a tenth
  // of the resolution over the band's top up to max_ratio, Q_s in [1/sqrt(2), Q_s_max].
  b.lo << std::log(dw), std::log(0.01 * dw), std::log(1e-12 * V), 0, std::log(0.1 * dw), 0, 0,
      std::log(0.1 * dw / p.w_hi), -std::log(opt.Q_s_max);
  b.hi << std::log(p.w_hi), std::log(4 * p.w_hi), std::log(100 * V), 100,
      std::log(std::max(0.5 * s.omega_0, dw)), 100, 100, std::log(opt.max_ratio),
      std::log(std::sqrt(2.0));
  b.fixed.assign(kParams, false);
  b.fixed[kRes] = b.fixed[kRatio] = b.fixed[kQs] = !opt.second_resonance;
  b.gate.assign(kParams, -1);
  b.gate[kNu] = kOu;
  b.gate[kRatio] = b.gate[kQs] = kRes;
  return b;
}

// The floor's level from the top tenth of the band of the longest group, where the resonances
// have fallen off, as a fraction of V (at most 0.1).
double floor_start(const Problem& p) {
  const auto& g = p.groups.front();
  const std::size_t N = g.k.size(), top = std::max<std::size_t>(1, N / 10);
  double level = 0;
  for (std::size_t i = N - top; i < N; ++i) {
    const auto b = g.offset + static_cast<Eigen::Index>(i);
    level += p.data.I(b) / p.data.m(b);
  }
  level /= static_cast<double>(top);
  return std::min(0.5 * level * pi / p.dt / p.V, 0.1);
}

// A start of the one-resonance model at (omega_0, gamma), the rest as oscillator.cpp's.
Theta start_one(const Problem& p, const whittle::Bounds& b, double omega_0, double gamma) {
  Theta t = Theta::Zero(kParams);
  t(kW) = std::log(omega_0);
  t(kG) = std::log(gamma);
  t(kOsc) = std::log(0.8 * p.V);
  t(kOu) = 0.05;
  t(kNu) = 0.5 * (b.lo(kNu) + b.hi(kNu));
  t(kFloor) = floor_start(p);
  t(kRatio) = std::log(0.2);
  t(kQs) = 0;
  return whittle::clamp(t, b);
}

// A start of the two-resonance model from the one-resonance optimum `one`: the oscillation at
// omega_0 (Q 2), the second resonance at omega_s (Q_s 1) with a third of the variance.
Theta start_two(const Problem& p, const whittle::Bounds& b, const Theta& one, double omega_0,
                double omega_s) {
  Theta t = one;
  t(kW) = std::log(omega_0);
  t(kG) = std::log(0.5 * omega_0);
  t(kOsc) = std::log(0.5 * p.V);
  t(kRes) = 0.3;
  t(kRatio) = std::log(omega_s / omega_0);
  t(kQs) = 0;
  return whittle::clamp(t, b);
}

// The second resonance's state, "" when it is inside its bounds.
std::string second_bound_reason(const Theta& t, const whittle::Bounds& b) {
  if (!(t(kRes) > 0)) return "the second resonance vanished (s_res = 0)";
  if (t(kQs) <= b.lo(kQs) || t(kQs) >= b.hi(kQs))
    return "the second resonance's Q_s = " + num(std::exp(-t(kQs))) + " at a bound of [" +
           num(std::exp(-b.hi(kQs))) + ", " + num(std::exp(-b.lo(kQs))) + "]";
  if (t(kRatio) <= b.lo(kRatio) || t(kRatio) >= b.hi(kRatio))
    return "the second resonance's omega_s / omega_0 = " + num(std::exp(t(kRatio))) + " at a bound";
  return "";
}

struct Choice {
  whittle::Optimum optimum;
  int starts = 0;
};

Choice best_of(const Problem& p, bool with_res, const whittle::Bounds& b,
               const std::vector<Theta>& starts, int max_iterations) {
  const auto model = model_for(p, with_res);
  std::vector<whittle::Candidate> c;
  for (const auto& t0 : starts) {
    auto o = whittle::maximise(p.data, model, t0, b, max_iterations);
    const double ll = ll_at(p, with_res, o.t);
    const bool interior = o.converged && whittle::resonance_bound_reason(o.t, b, p.d_omega).empty();
    c.push_back({std::move(o), ll, interior});
  }
  return {c[whittle::select_optimum(c)].optimum, static_cast<int>(starts.size())};
}

void check_start(const JointStart& s) {
  if (!(s.omega_0 > 0) || !std::isfinite(s.omega_0) || !(s.gamma > 0) || !std::isfinite(s.gamma))
    bad("starting values omega_0 = " + num(s.omega_0) + ", gamma = " + num(s.gamma) +
        "; need both > 0");
}

// The one-resonance optimum: the caller's start and the grid (oscillator.cpp's starts).
Choice fit_one(const Problem& p, const JointStart& s, const JointOptions& opt,
               const whittle::Bounds& b) {
  std::vector<Theta> starts{start_one(p, b, s.omega_0, s.gamma)};
  for (const double w : whittle::resonance_grid(p.d_omega, p.w_hi, opt.grid_starts))
    starts.push_back(start_one(p, b, w, 0.5 * w));
  return best_of(p, false, b, starts, opt.max_iterations);
}

// The two-resonance optimum from the one-resonance optimum `one` (at omega_1): the oscillation
// kept at omega_1 with the second resonance at 0.15 and 0.35 of it (one found the oscillation),
// and the oscillation at every grid point above omega_1 / max_ratio with the second resonance at
// omega_1 (one's single resonance took the slow band).
Choice fit_two(const Problem& p, const Theta& one, const JointOptions& opt,
               const whittle::Bounds& b) {
  const double w1 = std::exp(one(kW));
  std::vector<Theta> starts;
  for (const double ratio : {0.15, 0.35}) starts.push_back(start_two(p, b, one, w1, ratio * w1));
  for (const double w : whittle::resonance_grid(p.d_omega, p.w_hi, opt.grid_starts))
    if (w * opt.max_ratio > w1) starts.push_back(start_two(p, b, one, w, w1));
  return best_of(p, true, b, starts, opt.max_iterations);
}

// The components' window variances averaged over the series: osc, OU, resonance, floor, and
// the slow band (OU + resonance).
std::vector<double> window_variances(const Problem& p, const Theta& t) {
  const JointModel m = model_of(t, p.V);
  std::vector<double> v(5, 0.0);
  for (const auto& s : p.series) {
    const double w = 1 / static_cast<double>(p.series.size());
    const double osc =
        m.base.var_osc *
        whittle::window_fraction(whittle::resonance_terms(m.base.omega_0, m.base.gamma), p.dt, s.n);
    const double ou =
        m.base.var_slow * whittle::window_fraction(whittle::ou_terms(m.base.nu), p.dt, s.n);
    const double res =
        m.var_res > 0 ? m.var_res * whittle::window_fraction(
                                        whittle::resonance_terms(m.omega_s, m.gamma_s), p.dt, s.n)
                      : 0.0;
    v[0] += w * osc;
    v[1] += w * ou;
    v[2] += w * res;
    v[3] += w * m.base.var_floor * (1 - 1 / static_cast<double>(s.n));
    v[4] += w * (ou + res);
  }
  return v;
}

void fill_values(const Problem& p, const Theta& t, const Eigen::MatrixXd& cov,
                 const std::vector<int>& set, JointFit& r) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(kParams, kParams, nan);
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = 0; j < set.size(); ++j)
      c(set[i], set[j]) = cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  const JointModel m = model_of(t, p.V);
  r.model = m;
  whittle::fill_resonance(m.base.omega_0, m.base.gamma, c.topLeftCorner(2, 2), r.omega_0,
                          r.omega_0_err, r.gamma, r.gamma_err, r.Q, r.Q_err);
  r.cov_ln_omega_gamma = c(kW, kG);
  const auto f = [&p](const Theta& x) { return window_variances(p, x); };
  const auto v = f(t);
  const auto e = whittle::delta_errors(f, t, cov, set);
  r.s_osc = std::sqrt(v[0]);
  r.s_osc_err = e[0] / (2 * r.s_osc);
  std::tie(r.s_ou, r.s_ou_err) = whittle::std_of(v[1], e[1]);
  std::tie(r.s_res, r.s_res_err) = whittle::std_of(v[2], e[2]);
  std::tie(r.s_floor, r.s_floor_err) = whittle::std_of(v[3], e[3]);
  std::tie(r.s_slow, r.s_slow_err) = whittle::std_of(v[4], e[4]);
  r.nu = m.base.nu;
  r.nu_err = m.base.nu * std::sqrt(c(kNu, kNu));
  r.omega_s = r.omega_s_err = r.gamma_s = r.gamma_s_err = r.Q_s = r.Q_s_err = nan;
  if (r.second_resonance && m.var_res > 0) {
    // ln omega_s = t_W + t_ratio, ln gamma_s = t_W + t_ratio + t_Qs
    Eigen::Matrix<double, 2, 3> A;
    A << 1, 1, 0, 1, 1, 1;
    Eigen::Matrix3d c3;
    const int idx[3] = {kW, kRatio, kQs};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c3(i, j) = c(idx[i], idx[j]);
    const Eigen::Matrix2d cs = A * c3 * A.transpose();
    whittle::fill_resonance(m.omega_s, m.gamma_s, cs, r.omega_s, r.omega_s_err, r.gamma_s,
                            r.gamma_s_err, r.Q_s, r.Q_s_err);
  }
}

// chi2_dof and deviance over every series' bins, and the largest series' own chi2_dof.
void goodness(const Problem& p, bool with_res, const Theta& t, JointFit& r) {
  Eigen::VectorXd E;
  Eigen::MatrixXd J;
  expectation(p, with_res, t, false, E, J);
  r.log_likelihood = whittle::log_likelihood(p.data, E);
  double chi2 = 0, dev = 0;
  r.bins = r.blocks = 0;
  r.chi2_dof_max = 0;
  const double share =
      static_cast<double>(r.free_parameters) / static_cast<double>(p.series.size());
  for (const auto& g : p.groups)
    for (const std::size_t i : g.members) {
      const auto& s = p.series[i];
      std::vector<double> ratio(s.I.size());
      for (std::size_t k = 0; k < ratio.size(); ++k)
        ratio[k] = s.I[k] / E(g.offset + static_cast<Eigen::Index>(k));
      const auto b = whittle::block_chi2(ratio);
      chi2 += b.chi2;
      dev += b.deviance;
      r.bins += b.bins;
      r.blocks += b.blocks;
      const double dof = static_cast<double>(b.blocks) - share;
      r.chi2_dof_max = std::max(r.chi2_dof_max, dof > 0 ? b.chi2 / dof : nan);
    }
  r.deviance_per_bin = dev / static_cast<double>(r.bins);
  r.chi2_dof =
      r.blocks > r.free_parameters ? chi2 / static_cast<double>(r.blocks - r.free_parameters) : nan;
}

JointFit finish(const Problem& p, bool with_res, const whittle::Bounds& b, const Choice& choice) {
  const auto& o = choice.optimum;
  JointFit r;
  r.second_resonance = with_res;
  r.series = p.series.size();
  r.starts = choice.starts;
  r.iterations = o.iterations;
  r.converged = o.converged;
  r.reason = o.reason;
  r.omega_fit_lo = p.d_omega;
  r.omega_fit_hi = p.w_hi;
  Eigen::MatrixXd cov;
  std::vector<int> set;
  if (!whittle::covariance(p.data, model_for(p, with_res), o.t, b, cov, set)) {
    cov = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(set.size()),
                                    static_cast<Eigen::Index>(set.size()), nan);
    r.converged = false;
    if (r.reason.empty()) r.reason = "the Fisher information is singular: no standard errors";
  }
  fill_values(p, o.t, cov, set, r);
  r.free_parameters = set.size();
  goodness(p, with_res, o.t, r);
  whittle::flag_bound(whittle::resonance_bound_reason(o.t, b, p.d_omega), r.converged, r.at_bound,
                      r.reason);
  if (with_res)
    if (const std::string why = second_bound_reason(o.t, b); !why.empty()) {
      r.at_bound = true;
      r.reason = r.reason.empty() ? why : r.reason + "; " + why;
    }
  return r;
}

// Both fits of one data set (the observed or a bootstrap replicate).
std::pair<JointFit, JointFit> fit_both(const Problem& p, const JointStart& s,
                                       const JointOptions& opt) {
  JointOptions o1 = opt, o2 = opt;
  o1.second_resonance = false;
  o2.second_resonance = true;
  const auto b1 = make_bounds(p, s, o1), b2 = make_bounds(p, s, o2);
  const Choice one = fit_one(p, s, o1, b1);
  const Choice two = fit_two(p, one.optimum.t, o2, b2);
  return {finish(p, false, b1, one), finish(p, true, b2, two)};
}

}  // namespace

JointFit fit_joint_oscillator(std::span<const SeriesView> series, const JointStart& start,
                              const JointOptions& opt) {
  const Problem p = make_problem(series, opt);
  check_start(start);
  const auto b = make_bounds(p, start, opt);
  if (!opt.second_resonance) return finish(p, false, b, fit_one(p, start, opt, b));
  JointOptions o1 = opt;
  o1.second_resonance = false;
  const auto b1 = make_bounds(p, start, o1);
  const Choice one = fit_one(p, start, o1, b1);
  return finish(p, true, b, fit_two(p, one.optimum.t, opt, b));
}

ResonanceTest test_second_resonance(std::span<const SeriesView> series, const JointStart& start,
                                    const JointOptions& opt, const ResonanceTestOptions& test) {
  if (test.replicates < 0 || test.exceedances < 1 || !(test.alpha > 0 && test.alpha < 1))
    bad("resonance test: replicates = " + std::to_string(test.replicates) +
        ", exceedances = " + std::to_string(test.exceedances) + ", alpha = " + num(test.alpha) +
        "; need replicates >= 0, exceedances >= 1, 0 < alpha < 1");
  const Problem p = make_problem(series, opt);
  check_start(start);
  ResonanceTest r;
  std::tie(r.one, r.two) = fit_both(p, start, opt);
  r.statistic = std::max(0.0, 2 * (r.two.log_likelihood - r.one.log_likelihood));
  if (test.replicates == 0) {
    r.p_value = nan;
    r.reference = "no test (0 bootstrap replicates): the one-resonance fit kept";
    return r;
  }
  core::Rng rng(test.seed, core::RngStream::bootstrap);
  int exceed = 0;
  bool stopped = false;
  for (r.replicates = 1; r.replicates <= test.replicates; ++r.replicates) {
    std::vector<std::vector<double>> xs;
    std::vector<SeriesView> views;
    for (const auto& s : p.series) xs.push_back(simulate_joint_model(r.one.model, p.dt, s.n, rng));
    for (const auto& x : xs) views.push_back({x, p.dt});
    const auto [one, two] = fit_both(make_problem(views, opt), start, opt);
    if (2 * (two.log_likelihood - one.log_likelihood) >= r.statistic) ++exceed;
    if (exceed >= test.exceedances) {
      stopped = true;
      break;
    }
  }
  const std::string head =
      "parametric bootstrap of the one-resonance fit (seed " + std::to_string(test.seed) + "): ";
  if (stopped) {
    r.p_value = static_cast<double>(exceed) / static_cast<double>(r.replicates);
    r.reference = head + "stopped when " + std::to_string(exceed) + " of " +
                  std::to_string(r.replicates) + " replicates reached T, p = h / L";
  } else {
    r.replicates = test.replicates;
    r.p_value = (1.0 + exceed) / (1.0 + test.replicates);
    r.reference = head + std::to_string(exceed) + " of " + std::to_string(test.replicates) +
                  " replicates reached T, p = (1 + #{T_b >= T}) / (B + 1)";
  }
  r.second_resonance = r.p_value <= test.alpha;
  return r;
}

}  // namespace analysis
