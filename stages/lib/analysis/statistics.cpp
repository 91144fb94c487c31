#include "analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

}  // namespace analysis
