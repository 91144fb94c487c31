// Means and honest standard errors, shared by the analysis stages.
#pragma once
#include <span>
#include <vector>

namespace analysis {

struct Estimate {
  double value = 0;
  double err = 0;  // standard error of `value`
};

double mean(std::span<const double> x);
// Unbiased sample variance (n - 1 in the denominator); 0 for fewer than two samples.
double variance(std::span<const double> x);
// Mean and standard error of independent replicas (e.g. one value per seed).
Estimate mean_over_replicas(std::span<const double> x);
// Mean of a correlated series with the standard error from block averaging
// (Flyvbjerg & Petersen 1989): blocks are doubled until the error estimate stops growing;
// the returned error is the largest plateau value seen over blocking levels with >= 8 blocks.
Estimate mean_blocked(std::span<const double> x);

// Steadiness of a series: mean of its last quarter minus mean of its first quarter. A run still
// relaxing towards its steady state shows a drift larger than its fluctuations.
double quarter_drift(std::span<const double> x);

}  // namespace analysis
