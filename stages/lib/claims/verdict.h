// The three verdicts and the kinds of test that give them (docs/CLAIMS.md, "Kinds of test"):
//   consistent-with-value  |x - v| <= k err                    -> supported, else not supported
//   inside-a-range R       x in R                              -> supported
//                          x outside R by more than k err      -> not supported
//                          otherwise (outside, but within errors) -> inconclusive
//   bounded (version 3)    |x| + k err <= B                    -> supported
//                          |x| > k err (and not inside)        -> not supported
//                          otherwise                           -> inconclusive
// with k the tolerance; every test is inconclusive when its error (or k) is not a finite number.
// A sign test (sign_verdict) is a range test with one infinite bound, inconclusive at exactly 0.
#pragma once
#include <string>
#include <vector>

#include "claims/criteria.h"

namespace claims {

enum class Verdict { supported, not_supported, inconclusive };

const char* verdict_name(Verdict v);

// The tolerance in standard errors of an error with `dof` degrees of freedom (NaN when version 2
// has no degree of freedom to go on: every test with it is inconclusive).
double tolerance(const Criteria& c, double dof);
// The tolerance as words: "2 standard errors" (version 1) or "t95(nu) standard errors".
std::string tolerance_text(const Criteria& c);

// |x - v| <= k err
Verdict consistent_with(double x, double err, double v, double k);
// The bounded test of version 3 for a quantity x expected near 0 (|x| <= bound): supported when
// the whole t95 interval lies inside, |x| + k err <= bound; otherwise not supported when x
// differs from 0 significantly (|x| > k err); otherwise inconclusive (the interval is too wide
// to tell). Inconclusive without a finite error or tolerance.
Verdict bounded_verdict(double x, double err, double k, double bound);
// x in [lo, hi] (either bound may be infinite)
Verdict inside(double x, double err, double lo, double hi, double k);
// The sign tests of a difference x (sign +1: x > 0 expected, -1: x < 0): x has the expected
// sign (supported), the other sign by more than k err (not supported); otherwise, and when x
// is exactly 0, inconclusive.
Verdict sign_verdict(double x, double err, int sign, double k);
std::string sign_criterion(const std::string& x, int sign, const Criteria& c);

// Version 1 and 2's steadiness of one S_d: |drift| <= kDriftMax or within k err of 0.
bool steady(double drift, double err, double k);

// Every verdict supported: supported; any not supported: not supported; else inconclusive.
Verdict all_of(const std::vector<Verdict>& v);

}  // namespace claims
