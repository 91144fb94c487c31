// Each S_d's steadiness judged alone by the current criterion of the steady_state claim (the
// mean z_cm drift over seeds, in a_0, inside the band kDriftBound at t95), and what keeps an
// S_d from steady: a window cut for the budget, a significant drift, or too few seeds.
#pragma once
#include <string>

#include "claims/model.h"
#include "claims/verdict.h"

namespace claims {

struct SdSteadiness {
  Verdict verdict = Verdict::inconclusive;
  double t95 = 0;    // of the drift's error (NaN without degrees of freedom)
  double upper = 0;  // |drift| + t95 err, the upper end of its interval
};
SdSteadiness sd_steadiness(const Sd& sd);

// The fewest seeds that would bring a drift measured from n seeds inside the band at t95, if
// the seeds' scatter (err sqrt(n)) stayed what it is; 0 when no number up to max_seeds would
// (|drift| at or beyond the band, or the band needing more seeds than a study can afford).
int seeds_for_band(double drift, double err, int n, double bound, int max_seeds = 64);

// Why an S_d is not shown steady, from what the steadiness table holds: a window cut below the
// relaxation rule's for the budget (cut, with t_eq / tau), a significant drift (t_eq too short),
// or too few seeds for the band at the measured scatter. Empty for a steady S_d.
std::string steadiness_reason(Verdict v, const Value& drift, int seeds, bool cut,
                              double t_eq_in_tau);

}  // namespace claims
