// The three verdicts and the kinds of test that give them (docs/CLAIMS.md, "Kinds of test"):
//   consistent-with-value  |x - v| <= k err                    -> supported, else not supported
//   inside-a-range R       x in R                              -> supported
//                          x outside R by more than k err      -> not supported
//                          otherwise (outside, but within errors) -> inconclusive
//   bounded (version 3)    |x| + k err <= B                    -> supported
//                          |x| > k err (and not inside)        -> not supported
//                          otherwise                           -> inconclusive
//   equivalence (v4)       |x| + k err <= B                    -> supported
//                          |x| - k err > B                     -> not supported
//                          otherwise                           -> inconclusive
//   interval (v4)          [x - k err, x + k err] inside R     -> supported
//                          ... wholly outside R                -> not supported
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
// The equivalence test of version 4 (two one-sided tests) for x expected within |x| <= bound:
// supported when |x| + k err <= bound, not supported when |x| - k err > bound, otherwise
// inconclusive (also without a finite error or tolerance).
Verdict equivalence_verdict(double x, double err, double k, double bound);
// The range test of version 4: supported when the t95 interval [x - k err, x + k err] lies in
// [lo, hi], not supported when it lies wholly outside, otherwise inconclusive (either bound may
// be infinite; a sign claim x > 0 is the range (0, inf)).
Verdict interval_verdict(double x, double err, double lo, double hi, double k);
// The band and the range tests of a version of the criteria: version 4's equivalence and
// interval tests, version 3's bounded test and versions 1-3's inside.
Verdict band_verdict(const Criteria& c, double x, double err, double k, double bound);
Verdict range_verdict(const Criteria& c, double x, double err, double lo, double hi, double k);
// The sign tests of a difference x (sign +1: x > 0 expected, -1: x < 0): x has the expected
// sign (supported), the other sign by more than k err (not supported); otherwise, and when x
// is exactly 0, inconclusive.
// Version 4 needs the whole interval on the expected side (interval_verdict).
Verdict sign_verdict(const Criteria& c, double x, double err, int sign, double k);
std::string sign_criterion(const std::string& x, int sign, const Criteria& c);

// Version 1 and 2's steadiness of one S_d: |drift| <= kDriftMax or within k err of 0.
bool steady(double drift, double err, double k);

// Every verdict supported: supported; any not supported: not supported; else inconclusive.
Verdict all_of(const std::vector<Verdict>& v);

}  // namespace claims
