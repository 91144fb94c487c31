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

// The 97.5 % quantile of Student's t with `dof` degrees of freedom (dof >= 1, may be fractional
// or infinite: then the normal 1.95996): a standard error with dof degrees of freedom times this
// is the half-width of a two-sided 95 % interval (t = 12.71 for dof = 1, 4.30 for 2, 2.78 for 4).
// std::invalid_argument for dof < 1 or NaN.
double student_t95(double dof);

// The Welch-Satterthwaite degrees of freedom of the combined error sqrt(sum err_i^2) of
// independent errors err_i with dof_i degrees of freedom each (an infinite dof_i adds no
// uncertainty of its own): (sum err^2)^2 / sum (err^4 / dof). Infinite when every dof_i is.
double combined_dof(std::span<const double> err, std::span<const double> dof);

// Steadiness of a series: mean of its last quarter minus mean of its first quarter. A run still
// relaxing towards its steady state shows a drift larger than its fluctuations.
double quarter_drift(std::span<const double> x);

}  // namespace analysis
