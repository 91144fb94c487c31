// Power-law fits across a family of systems (docs/PHYSICS.md section 4):
// a_0 = C d^(1/2), a_0 = C d^beta, and omega_0 against d (weighted mean and log-log slope).
//
// Every fit is weighted least squares in log space: y_i = ln a_i with standard error
// s_i = a_err_i / a_i (first-order propagation), weight 1 / s_i^2, model ln a = ln C + beta ln x.
// Standard errors come from the covariance (A^T W A)^-1, multiplied by err_scale =
// max(1, sqrt(chi^2/dof)) (the Birge ratio; 1 when dof = 0): when the quoted errors do not explain
// the scatter about the model, the fit's errors grow with it instead of staying as small as the
// quoted ones; when they do, the quoted errors are kept (for Gaussian errors of the quoted size,
// beta lies within beta +- beta_err / err_scale 68% of the time). C_err = C sigma(ln C) (first
// order). Inputs must be finite with x > 0, a > 0, a_err > 0;
// otherwise std::invalid_argument.
//
// The degrees of freedom of an error (for Student's t of an interval): an estimate is a linear
// combination sum_i c_i ln a_i, its variance sum_i (c_i s_i)^2. While the Birge ratio is 1 the
// points' own errors set it, each with the dof of its own estimate (a_err_dof: n_seeds - 1 for
// a standard error over seeds, infinite for an error known from a Fisher information; empty: all
// infinite), and the error has their Welch-Satterthwaite dof
// (sum (c_i s_i)^2)^2 / sum (c_i s_i)^4 / dof_i (statistics.h, combined_dof). Once the scatter
// about the model sets it (Birge ratio > 1), it is a residual variance with n - p dof.
#pragma once
#include <cstddef>
#include <span>

namespace analysis {

struct PowerLawFit {
  double C = 0, C_err = 0;  // prefactor and its standard error
  double lnC = 0, lnC_err = 0;
  double beta = 0, beta_err = 0;             // exponent (beta_err = 0 when it was fixed)
  double cov_lnC_beta = 0;                   // covariance of ln C and beta (0 when beta was fixed)
  double chi2 = 0;                           // sum of ((ln a - model) / s)^2
  int dof = 0;                               // n - number of fitted parameters
  double chi2_dof = 0;                       // chi2 / dof (NaN when dof = 0)
  double err_scale = 1;                      // max(1, sqrt(chi2_dof)), included in the errors above
  double lnC_err_dof = 0, beta_err_dof = 0;  // degrees of freedom of lnC_err (C_err), beta_err
  std::size_t n = 0;
};

// a = C x^beta with beta fixed: one parameter, needs n >= 1.
PowerLawFit fit_power_law_fixed(std::span<const double> x, std::span<const double> a,
                                std::span<const double> a_err, double beta,
                                std::span<const double> a_err_dof = {});
// a = C x^beta, both free: needs n >= 2 with at least two distinct x.
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> a,
                          std::span<const double> a_err, std::span<const double> a_err_dof = {});

// Inverse-variance weighted mean of y (errors y_err > 0), with its standard error
// err_scale / sqrt(sum w) and chi^2/dof (dof = n - 1; NaN when n = 1) of the constant model;
// err_scale = max(1, sqrt(chi^2/dof)) as for the fits.
struct WeightedMean {
  double value = 0, err = 0;
  double chi2 = 0;
  int dof = 0;
  double chi2_dof = 0;
  double err_scale = 1;
  double err_dof = 0;  // degrees of freedom of err (as a fit's)
};

// max(1, sqrt(chi2_dof)); 1 when chi2_dof is NaN (no degree of freedom).
double birge_ratio(double chi2_dof);
WeightedMean weighted_mean(std::span<const double> y, std::span<const double> y_err,
                           std::span<const double> y_err_dof = {});

}  // namespace analysis
