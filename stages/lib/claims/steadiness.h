// Each S_d's steadiness judged alone by the current criterion of the steady_state claim
// (docs/CLAIMS.md, version 4): (a) the mean z_cm drift over seeds, in a_0, inside the band
// kDriftBound, and (b) the relative change of I_d and of T*_tot between the window's halves
// inside kHalvesBound, each by the equivalence rule at t95; and what keeps an S_d from steady:
// a window cut for the budget, a significant drift, or too few seeds.
#pragma once
#include <string>

#include "claims/model.h"
#include "claims/series.h"
#include "claims/verdict.h"

namespace claims {

// One part of the test: the tested number with its error and t95, and its verdict.
struct SteadinessPart {
  Estimate x;
  Verdict verdict = Verdict::inconclusive;
  std::string text;  // "x ± err [lo, hi]" or why it is missing
};

struct SdSteadiness {
  Verdict verdict = Verdict::inconclusive;  // of (a) and (b) together
  SteadinessPart drift;                     // (a), in a_0
  double upper = 0;                         // |drift| + t95 err, the upper end of its interval
  SteadinessPart I_d, T_tot;                // (b), relative changes between the halves
};
// Under version 4 (crit.halves) both parts; under version 3 the drift alone (bounded_verdict).
SdSteadiness sd_steadiness(const Sd& sd, const Criteria& crit = kCurrent);

// The relative change (X_2 - X_1) / ((X_1 + X_2) / 2) between the halves with its error: the
// paired change's where recorded, else the halves' errors combined as independent (the mean in
// the denominator taken as exact: its error is second order in a small change).
Estimate halves_change(const HalfTotals& h);

// The fewest seeds that would bring a drift measured from n seeds inside the band at t95, if
// the seeds' scatter (err sqrt(n)) stayed what it is; 0 when no number up to max_seeds would
// (|drift| at or beyond the band, or the band needing more seeds than a study can afford).
int seeds_for_band(double drift, double err, int n, double bound, int max_seeds = 64);

// Why an S_d is not shown steady, from what the steadiness table holds: a window cut below the
// relaxation rule's for the budget (cut, with t_eq / tau), a significant drift (t_eq too short),
// or too few seeds for the band at the measured scatter. Empty for a steady S_d.
std::string steadiness_reason(Verdict v, const Value& drift, int seeds, bool cut,
                              double t_eq_in_tau);

// Why the halves keep an S_d from steady ("" when both are inside their band): a change beyond
// the band, a change too uncertain to tell, or no halves in FIELDS.h5.
std::string halves_reason(const SdSteadiness& s);

}  // namespace claims
