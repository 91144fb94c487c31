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

}  // namespace claims
