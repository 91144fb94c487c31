#include "analysis/statistics.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace analysis {

double mean(std::span<const double> x) {
  if (x.empty()) return 0;
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double variance(std::span<const double> x) {
  if (x.size() < 2) return 0;
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size() - 1);
}

Estimate mean_over_replicas(std::span<const double> x) {
  const double n = static_cast<double>(x.size());
  return {mean(x), x.size() > 1 ? std::sqrt(variance(x) / n) : 0.0};
}

Estimate mean_blocked(std::span<const double> x) {
  Estimate out{mean(x), 0};
  std::vector<double> level(x.begin(), x.end());
  double best = 0;
  while (level.size() >= 8) {
    const double err = std::sqrt(variance(level) / static_cast<double>(level.size()));
    best = std::max(best, err);
    std::vector<double> next(level.size() / 2);
    for (std::size_t i = 0; i < next.size(); ++i) next[i] = 0.5 * (level[2 * i] + level[2 * i + 1]);
    level = std::move(next);
  }
  out.err = best;
  return out;
}

double quarter_drift(std::span<const double> x) {
  const std::size_t q = x.size() / 4;
  if (q == 0) throw std::invalid_argument("quarter_drift needs at least 4 values");
  return mean(x.subspan(x.size() - q)) - mean(x.first(q));
}

double student_t95(double dof) {
  if (!(dof >= 1))
    throw std::invalid_argument("student_t95: dof = " + std::to_string(dof) + ": need >= 1");
  // Beyond 1e7 degrees of freedom t and the normal quantile agree to 1e-7.
  if (dof > 1e7) return 1.959963984540054;
  return boost::math::quantile(boost::math::students_t(dof), 0.975);
}

double combined_dof(std::span<const double> err, std::span<const double> dof) {
  if (err.size() != dof.size())
    throw std::invalid_argument("combined_dof: err and dof differ in length");
  double var = 0, den = 0;
  for (std::size_t i = 0; i < err.size(); ++i) {
    const double e2 = err[i] * err[i];
    var += e2;
    if (std::isfinite(dof[i])) den += e2 * e2 / dof[i];
  }
  return den > 0 ? var * var / den : std::numeric_limits<double>::infinity();
}

}  // namespace analysis
