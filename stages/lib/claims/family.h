// A family's numbers as the claims use them: its points across d, the distances of its
// profiles, its sub-ranges of d and its small-d fit.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "claims/criteria.h"
#include "claims/model.h"
#include "claims/profile.h"
#include "claims/series.h"

namespace claims {

struct SdDistance {
  double d = 0;
  Distance phi, T;
};

// Distances of every S_d but the smallest from the smallest d's profiles (decreasing d).
std::vector<SdDistance> convergence(const Family& f);

// The family without its S_d smaller than d_min.
Family down_to(const Family& f, double d_min);
// The family without its S_d larger than d_max.
Family down_to_max(const Family& f, double d_max);

// Each S_d's distance from its own continuum solution (CONTINUUM.h5), per converged mode.
struct ContinuumDistance {
  double d = 0;
  std::string mode;
  double T_floor = 0;
  Distance phi, T;
};
std::vector<ContinuumDistance> continuum_distances(const Family& f);

// a_0 = C d^beta over the small diameters, as the fit stage wrote it in FIT.h5.
const SmallDFit& small_d_fit(const Family& f);
// The small-d fit over d <= d_max: FIT.h5's when it is over that range; otherwise (the earlier
// criteria's range, for the report's comparison) the same weighted fit of the S_d's a_0
// (analysis::fit_power_law, as the fit stage does it).
SmallDFit small_d_fit(const Family& f, double d_max);

// The S_d of a family whose LFO peak was not resolved in every seed ("" if none).
std::string unresolved_peaks(const Family& f);

// "d = 1 (2/3), ...": the S_d where some run's oscillator fit did not converge, with converged /
// seeds ("" if none).
std::string converged_counts(const Family& f);

// A quantity of every S_d as points.
std::vector<Point> points(const Family& f, Value Sd::*q);

// "2, 1, 0.5": the family's diameters; all_d: "all d (2, 1, 0.5)".
std::string d_list(const Family& f);
std::string all_d(const Family& f);

// The error a criterion uses: a fit's with its Birge ratio (version 2) or without (version 1).
double err_of(const Value& v, const Criteria& c);

// The degrees of freedom of a profile's errors: the seeds coarsegrain reduced, less one.
double profile_dof(const Sd& s);

// Distances of every S_d of the range from the range's smallest d (decreasing d); each
// distance's dof is that of the fewer seeds of the two profiles.
std::vector<Point> distance_points(const Family& f, bool of_phi);
// " 0.1 ± 0.01 (d=2) ...": the distances as text.
std::string distance_text(const std::vector<Point>& p);

// The common reference of the two families: the larger of their smallest d, if both have it
// (0 otherwise).
double shared_reference(const Family* diss, const Family* qe);

// The log-log slope of the Welch peak's omega_peak against d (Birge-scaled, dof n - 2); NaN when
// it cannot be fitted.
Value peak_slope(const Family& f);

// ---- version 4 ---------------------------------------------------------------------------------

// The distances between neighbouring S_d: each S_d and the next smaller d of the family, on the
// smaller d's slabs (T* only where both phi >= kPhiMinForT), noise-corrected.
struct PairDistance {
  double d_hi = 0, d_lo = 0;  // the pair's diameters, the larger first
  Distance phi, T;
};
std::vector<PairDistance> neighbour_distances(const Family& f);
// The same as points of one field: d is the pair's geometric mean, dof that of the fewer seeds
// of the two. pairs (if given) receives each pair's diameters (the larger, the smaller).
std::vector<Point> successive_distances(const Family& f, bool of_phi,
                                        std::vector<std::pair<double, double>>* pairs = nullptr);

// The family's S_d within [d_min, d_max].
Family within(const Family& f, double d_min, double d_max);

// omega_0 of an S_d as version 4 reads it: the joint fit's or the mean over converged fits
// (kOmega0Source), and its name for the report.
const Value& omega_0_v4(const Sd& sd);
const char* omega_0_v4_source();
// The family's mean omega_0 from the same source as omega_0_v4.
const Value& omega_mean_v4(const Fit& fit);

// "r_w = r_d at every d (d = 2: r = 0.4899, r_w = 0.4899)": the floor's restitution against the
// pairs', at the family's largest d (where the floor's free volume, ~ d, matters most).
std::string floor_restitution(const Family& f);

// The family of that name, or nullptr.
const Family* find_family(const std::vector<Family>& families, const std::string& name);

}  // namespace claims
