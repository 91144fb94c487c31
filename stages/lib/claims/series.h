// A quantity across the diameters of a family: points with their errors and degrees of
// freedom, the steps between neighbouring S_d, trends, variations and local slopes.
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "claims/criteria.h"
#include "claims/verdict.h"

namespace claims {

struct Point {  // a value with its error (of dof degrees of freedom) at one diameter
  double d = 0, value = 0, err = 0;
  double dof = std::numeric_limits<double>::quiet_NaN();
};

// The tolerance of the difference b - a of two independent points (Welch-Satterthwaite dof).
double step_tolerance(const Criteria& c, const Point& a, const Point& b);

// "<name> = a ± err (d = a.d) -> b ± err (d = b.d)": a quantity at two diameters.
std::string largest_to_smallest(const std::string& name, const Point& a, const Point& b,
                                int digits = 4);

// Distances ordered by decreasing d (the smallest d, the reference, excluded). Supported when
// every step towards smaller d does not grow by more than the tolerance of its combined error;
// inconclusive with fewer than two distances, or a step without a finite tolerance. *worst (if
// given) describes the largest growth.
Verdict converges(const std::vector<Point>& dist, const Criteria& crit,
                  std::string* worst = nullptr);

// The trend of q(d) towards small d over points ordered by decreasing d (sign +1: q rises as
// d -> 0, -1: falls), by (a) the log-log slope b of the weighted fit q = C d^b (Birge-scaled,
// dof n - 2), expected of sign -sign, and (b) every step to the next smaller d, none against the
// trend by more than its tolerance. Supported: (a) significant and (b) holds; not supported: the
// slope significant the other way, or a step against the trend beyond its tolerance; otherwise
// inconclusive, also with fewer than 3 points or values that are not > 0.
struct Trend {
  Verdict verdict = Verdict::inconclusive;
  double slope = std::numeric_limits<double>::quiet_NaN(), slope_err = slope, chi2_dof = slope;
  std::string text;  // the slope and the worst step, for the report
};
Trend trend(const std::vector<Point>& p, int sign, const Criteria& crit);

// Variation (max - min) / mean over d and its error sqrt(err_max^2 + err_min^2) / mean.
struct Variation {
  double value = std::numeric_limits<double>::quiet_NaN(), err = value;
  double dof = value;           // of err (Welch-Satterthwaite over the two points)
  double d_max = 0, d_min = 0;  // the diameters of the largest and the smallest value
};
Variation variation(const std::vector<Point>& p);

// The difference (smallest d) - (largest d) of a quantity and its error.
Point change_to_small_d(const std::vector<Point>& p);

// A number compared between two S_d: its value, standard error and the t95 of that error.
struct Estimate {
  double value = 0, err = 0, t95 = std::numeric_limits<double>::quiet_NaN();
};
// t95 of the difference of two independent points under the current criteria (step_tolerance:
// Welch-Satterthwaite dof; NaN when either point has none).
double pair_t95(const Point& a, const Point& b);
// The log-log slope from a to b, d ln x / d ln d, with its first-order error.
Estimate local_slope(const Point& a, const Point& b);
// "x ± err [lo, hi]" with the t95 interval in brackets
std::string interval_text(const Estimate& s, int digits = 3);

// ---- version 4 ---------------------------------------------------------------------------------

// The weighted log-log fit q = C d^b over points with value > 0 and err > 0 (analysis::
// fit_power_law: relative errors, Birge-scaled), with the degrees of freedom of its slope's error
// by the rule of version 4 (fit_error_dof).
struct LogFit {
  bool ok = false;
  std::string why;  // when not ok
  double slope = std::numeric_limits<double>::quiet_NaN(), slope_err = slope, chi2_dof = slope;
  double err_scale = 1;  // the Birge ratio included in slope_err
  double dof = slope;    // of slope_err
  int n = 0;
};
LogFit log_fit(const std::vector<Point>& p);

// The degrees of freedom of a weighted log-log fit's slope error (docs/CLAIMS.md, version 4):
// while chi2/dof <= 1 (Birge ratio 1) those of the points' errors, combined by Welch-
// Satterthwaite with the fit's weights: the slope is sum_i c_i ln q_i with c_i = w_i (x_i -
// xbar) / S_xx (x = ln d, w = 1 / s^2, s the relative error), so nu = (sum c_i^2 s_i^2)^2 /
// sum (c_i^2 s_i^2)^2 / nu_i; once chi2/dof > 1, n - 2. NaN when a point has no degree of
// freedom (dof < 1) while its error sets the fit's, or when the fit cannot be made.
double fit_error_dof(const std::vector<Point>& p);

// The slope of ln q against ln d from an unweighted fit whose error is the scatter about it
// (dof n - 2; the points' own errors are not used), for a quantity whose variation over d is its
// uncertainty (the continuum's model error). Needs 3 points with values > 0.
LogFit scatter_fit(const std::vector<Point>& p);

// The relative standard deviation s / mean over the points (s with n - 1), its error to first
// order from the points' errors and its Welch-Satterthwaite degrees of freedom (value NaN with
// fewer than 2 points or a mean that is not > 0).
Point rms_deviation(const std::vector<Point>& p);
// (max - min) / mean over the points, without errors (a measure beside a verdict).
double range_over_mean(const std::vector<Point>& p);

}  // namespace claims
