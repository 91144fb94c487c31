// Beyond the paper: what the three smallest diameters of a family say about the questions the
// paper leaves open (docs/CLAIMS.md, "Tests of our own", "The three smallest diameters"): does
// a_0 ~ d^1/2 hold over them, does omega_0 settle, does the dissipative downturn of T*_tot and
// I_d/d continue. Each test compares neighbouring S_d with the seeds' errors, at t95 of the
// Welch-Satterthwaite degrees of freedom of the two.
#pragma once
#include <string>
#include <vector>

#include "claims/model.h"
#include "claims/series.h"
#include "claims/verdict.h"

namespace claims {

struct SmallestDTest {
  std::string family, diameters, question, criterion, measured;
  Verdict verdict = Verdict::inconclusive;
};

// a_0 ~ d^1/2 over the points p of the three smallest d: both local exponents inside 1/2 +-
// kBetaBound at t95.
SmallestDTest test_a0_local(const Family& f, const std::vector<Point>& p);
// omega_0 settles: its local log-log slope over the last step inside +-kOmegaSlopeBound at t95.
SmallestDTest test_omega_settles(const Family& f, const std::vector<Point>& p);
// The downturn continues: X(smallest d) - X(next) < 0 beyond t95 for X = T*_tot and I_d/d.
SmallestDTest test_downturn(const Family& f);
// The three smallest S_d of a family (the family's S_d run from large to small d), or fewer.
Family smallest_three(const Family& f);
// The tests of each family (the downturn for the dissipative one only): inconclusive, saying
// why, for a family with fewer than three diameters or an S_d without an oscillator mean.
std::vector<SmallestDTest> smallest_d_tests(const std::vector<Family>& families);

}  // namespace claims
