// The measurements and verdicts of the claims that version 4 of the criteria judges by a new
// statistic (docs/CLAIMS.md, version 4). Each fills the claim made by claims.cpp (its id, the
// paper's words and its criterion): its range, measured text, tested value and verdict.
#pragma once
#include "claims/claims.h"
#include "claims/model.h"

namespace claims {

// profiles_converge over the family's S_d of the range: the successive distances' rate p of
// D ~ d^p, for phi and T*, each supported when p > 0 beyond t95 err.
void judge_successive(Claim& c, const Family& f, const Criteria& crit);
// quasi_elastic_converges_faster: the two families' path lengths (sums of successive
// distances) over the d they share, the dissipative one larger beyond t95 err in both fields.
void judge_path_length(Claim& c, const Family& diss, const Family& qe, const Criteria& crit);
// omega0_constant: every S_d of the paper's range with ln(omega_0 / omega_bar) inside
// +-kOmegaLevelBound (equivalence rule), the chi2 about the weighted mean beside.
void judge_omega_band(Claim& c, const Family& f, const Criteria& crit);
// I_d_over_d_variation: the rms deviation s / mean of I_d/d over d in [lo, hi] (interval rule),
// the other statistics and the floor's restitution beside.
void judge_id_rms(Claim& c, const Family& f, double lo, double hi, const Criteria& crit);
// approaches_continuum: the plateau of the continuum distance, its level and spread over d and
// the slope of ln D against ln d with the scatter's error.
void judge_plateau(Claim& c, const Family& f, const Criteria& crit);
// steady_state: every S_d steady by its drift and its halves (claims/steadiness.h).
void judge_steady_halves(Claim& c, const Family& f, const Criteria& crit);

}  // namespace claims
