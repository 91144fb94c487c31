// The paper's claims as tests fixed in advance (docs/CLAIMS.md): each claim quotes the sentence
// it tests, states its criterion with the constants of claims/criteria.h, and turns the study's
// numbers (claims/model.h) into a verdict, under every version of the criteria. No I/O.
#pragma once
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "claims/criteria.h"
#include "claims/model.h"
#include "claims/verdict.h"

namespace claims {

struct Claim {
  std::string id;        // short key, e.g. "beta_half"
  std::string family;    // "" when the claim spans families
  std::string title;     // a few words for the summary
  std::string sentence;  // the paper's words
  std::string criterion;
  std::string range;                                        // the diameters it is tested over
  std::string measured;                                     // the numbers, as text
  double value = std::numeric_limits<double>::quiet_NaN();  // the tested number (JSON summary)
  Verdict verdict = Verdict::inconclusive;  // under the current version (kCurrentVersion)
  // true where the current version counts it as a check of the pipeline (true by construction
  // or bookkeeping), not a claim of the paper: the report lists it apart
  bool check = false;
  // The same numbers under the earlier versions: earlier[v - 1] is version v's verdict and the
  // number it tests, for v = 1 .. kCurrentVersion - 1.
  struct Earlier {
    Verdict verdict = Verdict::inconclusive;
    double value = std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<Earlier> earlier;
};

// A claim with its fixed text, not yet measured (verdict inconclusive, value NaN).
inline Claim make_claim(std::string id, std::string title, std::string family, std::string sentence,
                        std::string criterion) {
  Claim c;
  c.id = std::move(id);
  c.family = std::move(family);
  c.title = std::move(title);
  c.sentence = std::move(sentence);
  c.criterion = std::move(criterion);
  return c;
}

// ---- each claim under one version of the criteria ---------------------------------------------
// Every claim is make_claim(id, title, family, the paper's words, the criterion) plus its range
// and the measurement: the text `measured`, the tested `value` and the `verdict`.

Claim claim_convergence(const Family& whole, const Criteria& crit);
// diss, qe: the two families (nullptr when the study lacks one: inconclusive).
Claim claim_qe_faster(const Family* diss, const Family* qe, const Criteria& crit);
Claim claim_id_variation(const Family& f, bool dissipative, const Criteria& crit);
Claim claim_variation_order(const Family* diss, const Family* qe, const Criteria& crit);
Claim claim_beta(const Family& f, const Criteria& crit);
Claim claim_omega(const Family& f, const Criteria& crit);
Claim claim_decades(const Family& f, const Criteria& crit);
Claim claim_steady(const Family& f, const Criteria& crit);
Claim claim_approaches_continuum(const Family& f, const Criteria& crit);
Claim claim_closure(const Family& f, const Criteria& crit);
Claim claim_peaks_sharpen(const Family& f, const Criteria& crit);
Claim claim_T_rises(const Family& f, const Criteria& crit);
Claim claim_phi_max_decreases(const Family& f, const Criteria& crit);

// Every claim under one version of the criteria, in the order of the report. Families other
// than the two of the paper get the per-family claims with the quasi-elastic band for I_d/d
// only when named quasi_elastic. A claim that compares diameters is inconclusive in a family of
// one S_d, saying why.
std::vector<Claim> evaluate_claims(const std::vector<Family>& families, const Criteria& crit);
// The claims under the current criteria (the last of kCriteria), each with the verdicts of the
// earlier versions beside (Claim::earlier).
std::vector<Claim> evaluate_claims(const std::vector<Family>& families);

}  // namespace claims
