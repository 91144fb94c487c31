#include "analysis/powerlaw_fit.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "analysis/statistics.h"

namespace analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check_inputs(std::span<const double> x, std::span<const double> a,
                  std::span<const double> a_err, std::size_t n_min, const char* who) {
  if (x.size() != a.size() || a.size() != a_err.size())
    throw std::invalid_argument(std::string(who) + ": x, a and a_err differ in length");
  if (x.size() < n_min)
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(x.size()) +
                                " points; need at least " + std::to_string(n_min));
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !std::isfinite(x[i]) || !(a[i] > 0) || !std::isfinite(a[i]) ||
        !(a_err[i] > 0) || !std::isfinite(a_err[i]))
      throw std::invalid_argument(
          std::string(who) + ": point " + std::to_string(i) + " (x = " + std::to_string(x[i]) +
          ", a = " + std::to_string(a[i]) + ", a_err = " + std::to_string(a_err[i]) +
          "): need finite x > 0, a > 0, a_err > 0");
  }
}

void check_dofs(std::span<const double> dof, std::size_t n, const char* who) {
  if (dof.empty()) return;
  if (dof.size() != n)
    throw std::invalid_argument(std::string(who) + ": the errors' dof differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (!(dof[i] >= 1))
      throw std::invalid_argument(std::string(who) + ": point " + std::to_string(i) +
                                  ": an error's dof = " + std::to_string(dof[i]) + "; need >= 1");
}

// The dof of an estimate whose error contributions are `parts` (c_i s_i): n - p once the Birge
// ratio scales it, else the Welch-Satterthwaite dof of the points' errors (powerlaw_fit.h).
double error_dof(const std::vector<double>& parts, std::span<const double> dof, double err_scale,
                 int residual_dof) {
  if (err_scale > 1) return residual_dof;
  const std::vector<double> d =
      dof.empty() ? std::vector<double>(parts.size(), std::numeric_limits<double>::infinity())
                  : std::vector<double>(dof.begin(), dof.end());
  return combined_dof(parts, d);
}

// The parts w_i s_i / sum w of a weighted mean of values with errors s_i (w = 1 / s^2).
std::vector<double> mean_parts(const Eigen::VectorXd& w) {
  std::vector<double> parts;
  for (Eigen::Index i = 0; i < w.size(); ++i) parts.push_back(std::sqrt(w(i)) / w.sum());
  return parts;
}

}  // namespace

PowerLawFit fit_power_law_fixed(std::span<const double> x, std::span<const double> a,
                                std::span<const double> a_err, double beta,
                                std::span<const double> a_err_dof) {
  check_inputs(x, a, a_err, 1, "fit_power_law_fixed");
  check_dofs(a_err_dof, x.size(), "fit_power_law_fixed");
  const auto n = static_cast<Eigen::Index>(x.size());
  // One column: ln a - beta ln x = ln C.
  Eigen::VectorXd y(n), w(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(i);
    y(i) = std::log(a[j]) - beta * std::log(x[j]);
    const double s = a_err[j] / a[j];
    w(i) = 1 / (s * s);
  }
  PowerLawFit f;
  f.n = x.size();
  f.lnC = w.dot(y) / w.sum();
  f.lnC_err = 1 / std::sqrt(w.sum());
  f.beta = beta;
  f.chi2 = (w.array() * (y.array() - f.lnC).square()).sum();
  f.dof = static_cast<int>(n) - 1;
  f.chi2_dof = f.dof > 0 ? f.chi2 / f.dof : nan;
  f.err_scale = birge_ratio(f.chi2_dof);
  f.lnC_err *= f.err_scale;
  f.C = std::exp(f.lnC);
  f.C_err = f.C * f.lnC_err;
  f.lnC_err_dof = error_dof(mean_parts(w), a_err_dof, f.err_scale, f.dof);
  f.beta_err_dof = nan;  // beta is fixed
  return f;
}

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> a,
                          std::span<const double> a_err, std::span<const double> a_err_dof) {
  check_inputs(x, a, a_err, 2, "fit_power_law");
  check_dofs(a_err_dof, x.size(), "fit_power_law");
  const auto n = static_cast<Eigen::Index>(x.size());
  // Whitened design: rows (1, ln x_i) / s_i, right-hand side ln a_i / s_i.
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd b(n);
  bool distinct = false;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(i);
    const double s = a_err[j] / a[j];
    A(i, 0) = 1 / s;
    A(i, 1) = std::log(x[j]) / s;
    b(i) = std::log(a[j]) / s;
    if (x[j] != x[0]) distinct = true;
  }
  if (!distinct)
    throw std::invalid_argument("fit_power_law: all x are equal; need two distinct values");
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(b);
  const Eigen::Matrix2d cov = (A.transpose() * A).inverse();
  PowerLawFit f;
  f.n = x.size();
  f.lnC = c(0);
  f.beta = c(1);
  f.chi2 = (A * c - b).squaredNorm();
  f.dof = static_cast<int>(n) - 2;
  f.chi2_dof = f.dof > 0 ? f.chi2 / f.dof : nan;
  f.err_scale = birge_ratio(f.chi2_dof);
  f.lnC_err = f.err_scale * std::sqrt(cov(0, 0));
  f.beta_err = f.err_scale * std::sqrt(cov(1, 1));
  f.cov_lnC_beta = f.err_scale * f.err_scale * cov(0, 1);
  f.C = std::exp(f.lnC);
  f.C_err = f.C * f.lnC_err;
  // the estimates are M b with M = (A^T A)^-1 A^T and b_i = ln a_i / s_i: point i's part of
  // their error is |M_ji| (its error s_i times its coefficient M_ji / s_i)
  const Eigen::MatrixXd M = cov * A.transpose();
  std::vector<double> p0, p1;
  for (Eigen::Index i = 0; i < n; ++i)
    p0.push_back(std::abs(M(0, i))), p1.push_back(std::abs(M(1, i)));
  f.lnC_err_dof = error_dof(p0, a_err_dof, f.err_scale, f.dof);
  f.beta_err_dof = error_dof(p1, a_err_dof, f.err_scale, f.dof);
  return f;
}

WeightedMean weighted_mean(std::span<const double> y, std::span<const double> y_err,
                           std::span<const double> y_err_dof) {
  if (y.size() != y_err.size())
    throw std::invalid_argument("weighted_mean: y and y_err differ in length");
  if (y.empty()) throw std::invalid_argument("weighted_mean: no values");
  check_dofs(y_err_dof, y.size(), "weighted_mean");
  double sw = 0, swy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i]) || !(y_err[i] > 0) || !std::isfinite(y_err[i]))
      throw std::invalid_argument("weighted_mean: value " + std::to_string(i) + " (" +
                                  std::to_string(y[i]) + " +- " + std::to_string(y_err[i]) +
                                  "): need finite values and errors > 0");
    const double w = 1 / (y_err[i] * y_err[i]);
    sw += w;
    swy += w * y[i];
  }
  WeightedMean m;
  m.value = swy / sw;
  m.err = 1 / std::sqrt(sw);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double r = (y[i] - m.value) / y_err[i];
    m.chi2 += r * r;
  }
  m.dof = static_cast<int>(y.size()) - 1;
  m.chi2_dof = m.dof > 0 ? m.chi2 / m.dof : nan;
  m.err_scale = birge_ratio(m.chi2_dof);
  m.err *= m.err_scale;
  Eigen::VectorXd w(static_cast<Eigen::Index>(y.size()));
  for (std::size_t i = 0; i < y.size(); ++i)
    w(static_cast<Eigen::Index>(i)) = 1 / (y_err[i] * y_err[i]);
  m.err_dof = error_dof(mean_parts(w), y_err_dof, m.err_scale, m.dof);
  return m;
}

double birge_ratio(double chi2_dof) {
  return chi2_dof > 1 ? std::sqrt(chi2_dof) : 1.0;
}

}  // namespace analysis
