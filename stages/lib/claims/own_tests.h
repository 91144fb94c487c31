// Beyond the paper: our own tests (docs/CLAIMS.md, "Tests of our own").
// - The three smallest diameters of each family: does a_0 ~ d^1/2 hold over them, does omega_0
//   settle, does the dissipative downturn of T*_tot and I_d/d continue. Each test compares
//   neighbouring S_d with the seeds' errors, at t95 of the Welch-Satterthwaite degrees of
//   freedom of the two; version 4 judges their bands by the equivalence rule, and the version-3
//   verdict is kept beside.
// - The frequency's theory: omega_0 of every S_d of the paper's range against sqrt(g rho_g /
//   m_s) and against a dense-gas spring, each from the measured phi(z) (FIELDS.h5).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "claims/model.h"
#include "claims/series.h"
#include "claims/verdict.h"

namespace claims {

struct OwnTest {
  std::string family, diameters, question, criterion, measured;
  Verdict verdict = Verdict::inconclusive;   // under the current criteria
  std::optional<Verdict> v3 = std::nullopt;  // under version 3, where the test existed then
};

// a_0 ~ d^1/2 over the points p of the three smallest d: both local exponents inside 1/2 +-
// kBetaBound at t95.
OwnTest test_a0_local(const Family& f, const std::vector<Point>& p);
// omega_0 settles: its local log-log slope over the last step inside +-kOmegaSlopeBound at t95.
OwnTest test_omega_settles(const Family& f, const std::vector<Point>& p);
// The downturn continues: X(smallest d) - X(next) < 0 beyond t95 for X = T*_tot and I_d/d.
OwnTest test_downturn(const Family& f);
// The three smallest S_d of a family (the family's S_d run from large to small d), or fewer.
Family smallest_three(const Family& f);
// The tests of each family (the downturn for the dissipative one only): inconclusive, saying
// why, for a family with fewer than three diameters or an S_d without an oscillator mean.
std::vector<OwnTest> smallest_d_tests(const std::vector<Family>& families);

// omega_0 against one estimate of its theory over the family's S_d of the paper's range: every
// S_d's ln(omega_0 / omega_t) inside +-kTheoryBound by the equivalence rule.
OwnTest test_frequency_theory(const Family& f, Value FrequencyTheory::*estimate,
                              const std::string& name);
// Both estimates for every family.
std::vector<OwnTest> frequency_theory_tests(const std::vector<Family>& families);

}  // namespace claims
