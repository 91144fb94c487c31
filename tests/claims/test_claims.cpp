// The claims' criteria (the claims library, stages/lib/claims/) on constructed numbers: each
// verdict rule, the profile distance against closed forms, and the claim functions on families
// built in memory.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "analysis/lfo.h"
#include "claims/claims.h"
#include "claims/family.h"
#include "claims/own_tests.h"
#include "claims/records.h"
#include "claims/series.h"
#include "claims/steadiness.h"
#include "families.h"

namespace {

using claims::kCriteriaV1;
using claims::kCriteriaV2;
using claims::Verdict;
using claims_test::family;
using claims_test::line;

TEST(Claims, ConsistentWithValue) {
  EXPECT_EQ(claims::consistent_with(0.5, 0.1, 0.5, 2), Verdict::supported);
  EXPECT_EQ(claims::consistent_with(0.69, 0.1, 0.5, 2), Verdict::supported);      // 1.9 sigma
  EXPECT_EQ(claims::consistent_with(0.71, 0.1, 0.5, 2), Verdict::not_supported);  // 2.1 sigma
  EXPECT_EQ(claims::consistent_with(1.0, 0.0, 0.5, 2), Verdict::inconclusive);    // no error
  EXPECT_EQ(claims::consistent_with(NAN, 0.1, 0.5, 2), Verdict::inconclusive);
  EXPECT_EQ(claims::consistent_with(0.5, 0.1, 0.5, NAN), Verdict::inconclusive);  // no dof
}

TEST(Claims, InsideRange) {
  EXPECT_EQ(claims::inside(0.2, 0.5, 0.1, 0.4, 2), Verdict::supported);
  EXPECT_EQ(claims::inside(0.45, 0.03, 0.1, 0.4, 2), Verdict::inconclusive);   // 1.7 sigma out
  EXPECT_EQ(claims::inside(0.47, 0.03, 0.1, 0.4, 2), Verdict::not_supported);  // 2.3 sigma out
  EXPECT_EQ(claims::inside(0.0, 0.0, 0.1, 0.4, 2), Verdict::not_supported);
  EXPECT_EQ(claims::inside(-5, 1, 0, INFINITY, 2), Verdict::not_supported);
  EXPECT_EQ(claims::inside(5, 1, 0, INFINITY, 2), Verdict::supported);
  EXPECT_EQ(claims::inside(0.47, 0.03, 0.1, 0.4, NAN), Verdict::inconclusive);
}

TEST(Claims, ToleranceIsStudentsForTheDegreesOfFreedom) {
  // Version 2: t95(nu); version 1: 2 whatever nu; nu < 1 leaves version 2 without a tolerance.
  EXPECT_NEAR(claims::tolerance(kCriteriaV2, 2), 4.3027, 1e-4);
  EXPECT_NEAR(claims::tolerance(kCriteriaV2, INFINITY), 1.95996, 1e-5);
  EXPECT_TRUE(std::isnan(claims::tolerance(kCriteriaV2, 0)));
  EXPECT_EQ(claims::tolerance(kCriteriaV1, 2), 2.0);
  EXPECT_EQ(claims::tolerance(kCriteriaV1, 0), 2.0);
  // 3 seeds: a 3-sigma deviation is significant for version 1, not for version 2 (t95(2) = 4.30).
  EXPECT_EQ(claims::consistent_with(0.8, 0.1, 0.5, claims::tolerance(kCriteriaV1, 2)),
            Verdict::not_supported);
  EXPECT_EQ(claims::consistent_with(0.8, 0.1, 0.5, claims::tolerance(kCriteriaV2, 2)),
            Verdict::supported);
}

TEST(Claims, TrendOverEveryDiameter) {
  using P = claims::Point;
  const double inf = INFINITY;
  // q = d^-0.2 (rises as d -> 0) with 1 % errors of many dof: supported, slope -0.2.
  std::vector<P> rising;
  for (double d : {2.0, 1.0, 0.5, 0.25, 0.125})
    rising.push_back({d, std::pow(d, -0.2), 0.01 * std::pow(d, -0.2), inf});
  auto t = claims::trend(rising, +1, kCriteriaV2);
  EXPECT_EQ(t.verdict, Verdict::supported) << t.text;
  EXPECT_NEAR(t.slope, -0.2, 1e-12);
  EXPECT_EQ(claims::trend(rising, -1, kCriteriaV2).verdict, Verdict::not_supported);
  // Rises down to d = 1/4, then falls by 10 errors: the end points still rise (version 1's
  // test), but the last step goes against the trend beyond its tolerance.
  auto downturn = rising;
  downturn.back().value = rising[3].value - 10 * std::hypot(0.01 * rising[3].value, rising[4].err);
  t = claims::trend(downturn, +1, kCriteriaV2);
  EXPECT_EQ(t.verdict, Verdict::not_supported) << t.text;
  EXPECT_NE(t.text.find("d = 0.25 -> 0.125"), std::string::npos) << t.text;
  const auto ch = claims::change_to_small_d(downturn);
  EXPECT_GT(ch.value, 2 * ch.err);
  // Flat within errors: inconclusive; two diameters: inconclusive.
  std::vector<P> flat = {{2, 1, 0.05, inf}, {1, 1.01, 0.05, inf}, {0.5, 0.99, 0.05, inf}};
  EXPECT_EQ(claims::trend(flat, +1, kCriteriaV2).verdict, Verdict::inconclusive);
  flat.pop_back();
  EXPECT_EQ(claims::trend(flat, +1, kCriteriaV2).verdict, Verdict::inconclusive);
}

TEST(Claims, ProfileDistanceClosedForms) {
  // a constant offset c on a constant profile 1: relative L2 = c, max = c
  const auto ref = line(100, 0, 0), a = line(100, 0.1, 0);
  auto d = claims::profile_distance(a, ref);
  EXPECT_NEAR(d.l2, 0.1, 1e-12);
  EXPECT_NEAR(d.l2_raw, 0.1, 1e-12);
  EXPECT_NEAR(d.max, 0.1, 1e-12);
  EXPECT_EQ(d.points, 100);
  // errors e on both: the noise floor sqrt(2) e is removed in quadrature
  const auto refe = line(100, 0, 0.05), ae = line(100, 0.1, 0.05);
  d = claims::profile_distance(ae, refe);
  EXPECT_NEAR(d.noise, std::sqrt(2.0) * 0.05, 1e-12);
  EXPECT_NEAR(d.l2, std::sqrt(0.01 - 0.005), 1e-12);
  EXPECT_GT(d.l2_err, 0);
  // identical profiles: distance 0
  d = claims::profile_distance(refe, refe);
  EXPECT_EQ(d.l2, 0);
  // a shorter profile is 0 above its column: half missing -> distance sqrt(1/2)
  d = claims::profile_distance(line(50, 0, 0), ref);
  EXPECT_NEAR(d.l2, std::sqrt(0.5), 1e-12);
  // the mask restricts the sum
  std::vector<bool> m(100, false);
  for (int k = 0; k < 50; ++k) m[static_cast<std::size_t>(k)] = true;
  d = claims::profile_distance(line(50, 0, 0), ref, &m);
  EXPECT_EQ(d.l2, 0);
  EXPECT_EQ(d.points, 50);
}

TEST(Claims, Converges) {
  using P = claims::Point;
  EXPECT_EQ(claims::converges({{2, 0.4, 0.01}, {1, 0.1, 0.01}, {0.5, 0.05, 0.01}}, kCriteriaV1),
            Verdict::supported);
  // growth within two combined errors still counts as converging (version 1)
  EXPECT_EQ(claims::converges({P{2, 0.10, 0.01}, P{1, 0.12, 0.01}}, kCriteriaV1),
            Verdict::supported);
  EXPECT_EQ(claims::converges({P{2, 0.10, 0.01}, P{1, 0.13, 0.01}}, kCriteriaV1),
            Verdict::not_supported);
  EXPECT_EQ(claims::converges({P{2, 0.1, 0.01}}, kCriteriaV1), Verdict::inconclusive);
  // version 2, 2 seeds each (nu = 1 each, combined nu = 2: t95 = 4.30): a 3-sigma growth is
  // within the tolerance; without degrees of freedom it is inconclusive
  EXPECT_EQ(claims::converges({P{2, 0.10, 0.01, 1}, P{1, 0.14, 0.01, 1}}, kCriteriaV2),
            Verdict::supported);
  EXPECT_EQ(claims::converges({P{2, 0.10, 0.01, 1}, P{1, 0.17, 0.01, 1}}, kCriteriaV2),
            Verdict::not_supported);
  EXPECT_EQ(claims::converges({P{2, 0.10, 0.01}, P{1, 0.12, 0.01}}, kCriteriaV2),
            Verdict::inconclusive);
}

TEST(Claims, Variation) {
  const auto v = claims::variation({{2, 20, 0.3}, {1, 22, 0.1}, {0.5, 24, 0.4}});
  EXPECT_NEAR(v.value, 4.0 / 22, 1e-15);
  EXPECT_NEAR(v.err, 0.5 / 22, 1e-15);
  EXPECT_EQ(v.d_max, 0.5);
  EXPECT_EQ(v.d_min, 2);
}

TEST(Claims, QuasiElasticFasterFlipsWithTheDistances) {
  const auto close = family("quasi_elastic", {2, 1, 0.5}, [](double d) { return 0.5 + 0.01 * d; });
  const auto far = family("dissipative", {2, 1, 0.5}, [](double d) { return 0.5 + 0.1 * d; });
  EXPECT_EQ(claims::claim_qe_faster(&far, &close, kCriteriaV1).verdict, Verdict::supported);
  EXPECT_EQ(claims::claim_qe_faster(&close, &far, kCriteriaV1).verdict, Verdict::not_supported);
  EXPECT_EQ(claims::claim_qe_faster(&far, nullptr, kCriteriaV1).verdict, Verdict::inconclusive);
  // Different smallest d: both measured from the smallest d they share (here 0.5), so the
  // extra quasi-elastic S_0.1 (far off) does not enter.
  const auto close_deeper = family("quasi_elastic", {2, 1, 0.5, 0.1},
                                   [](double d) { return d < 0.2 ? 0.9 : 0.5 + 0.01 * d; });
  const auto c = claims::claim_qe_faster(&far, &close_deeper, kCriteriaV1);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  EXPECT_NE(c.measured.find("reference d = 0.5"), std::string::npos) << c.measured;
  EXPECT_EQ(claims::claim_qe_faster(&close_deeper, &far, kCriteriaV1).verdict,
            Verdict::not_supported);
  // no shared smallest d: inconclusive
  const auto other = family("quasi_elastic", {2, 1, 0.3}, [](double d) { return 0.5 + 0.01 * d; });
  EXPECT_EQ(claims::claim_qe_faster(&far, &other, kCriteriaV1).verdict, Verdict::inconclusive);
  EXPECT_EQ(claims::claim_convergence(far, kCriteriaV1).verdict, Verdict::supported);
  // distances from d = 1/4 (phi 0.575): 0.025, 0.075, 0.025: growing from d = 2 to d = 1
  const auto growing = family("dissipative", {2, 1, 0.5, 0.25},
                              [](double d) { return 0.5 + 0.1 * std::abs(d - 1); });
  EXPECT_EQ(claims::claim_convergence(growing, kCriteriaV1).verdict, Verdict::not_supported);
  EXPECT_EQ(claims::claim_convergence(family("x", {2, 1}, [](double) { return 0.5; }), kCriteriaV1)
                .verdict,
            Verdict::inconclusive);
}

// The family's fits as the fit stage makes them (FIT.h5) from its S_d's a_0.
void fit_family(claims::Family& f) {
  std::vector<core::LfoRecord> sds;
  std::vector<std::string> files, notes;
  for (const auto& s : f.sds) {
    core::LfoRecord r;
    r.family = f.name;
    r.d = s.d;
    r.a_0 = {s.a_0.v, s.a_0.err};
    r.omega_0 = {1, 0.01};
    sds.push_back(r);
    files.push_back("d" + std::to_string(s.d));
  }
  f.fit = claims::fit_of(analysis::fit_family(sds, files, notes));
}

TEST(Claims, BetaOverSmallDiameters) {
  auto f = family("dissipative", {2, 1, 0.5, 0.25}, [](double) { return 0.5; });
  f.sds[0].a_0.v *= 3;  // d = 2 is excluded from the small-d fit (d <= 1)
  fit_family(f);
  auto c = claims::claim_beta(f, kCriteriaV1);
  EXPECT_EQ(c.verdict, Verdict::supported);
  EXPECT_NEAR(c.value, 0.5, 1e-12);
  for (auto& s : f.sds) s.a_0 = {0.1 * s.d, 0.004 * s.d};  // beta = 1
  fit_family(f);
  c = claims::claim_beta(f, kCriteriaV1);
  EXPECT_EQ(c.verdict, Verdict::not_supported);
  EXPECT_NEAR(c.value, 1.0, 1e-12);
}

}  // namespace

namespace {

TEST(Claims, OmegaSlopeOfTheOscillatorAndOfTheWelchPeak) {
  auto f = family("dissipative", {2, 1, 0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  for (auto& sd : f.sds) sd.lfo_seeds = sd.peaks_resolved = sd.fits_converged = 3;
  // Version 2: the fit stage's slope of the oscillator's omega_0, nu = 6 - 2 = 4: t95 = 2.78.
  f.fit.omega_slope = {0.15, 0.1, 4, 1};
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV2).verdict, Verdict::supported);  // 1.5 sigma
  f.fit.omega_slope = {0.30, 0.1, 4, 1};
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV2).verdict, Verdict::not_supported);  // 3 sigma
  f.fit.omega_slope = {0.25, 0.1, 4, 1};  // 2.5 sigma: beyond 2, within 2.78
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV2).verdict, Verdict::supported);
  f.sds[1].fits_converged = 2;  // one run of d = 1 whose oscillator fit did not converge
  auto c = claims::claim_omega(f, kCriteriaV2);
  EXPECT_EQ(c.verdict, Verdict::inconclusive);
  EXPECT_NE(c.measured.find("d = 1 (2/3)"), std::string::npos) << c.measured;
  // Version 1: the Welch peaks' own slope, 2 standard errors. omega_peak = d^0.2 (1 % errors):
  // slope 0.2, not constant; constant peaks: supported; an unresolved peak: inconclusive.
  for (auto& sd : f.sds) sd.omega_peak = {std::pow(sd.d, 0.2), 0.01 * std::pow(sd.d, 0.2), 2, 1};
  c = claims::claim_omega(f, kCriteriaV1);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
  EXPECT_NEAR(c.value, 0.2, 1e-9);
  for (auto& sd : f.sds) sd.omega_peak = {1.1, 0.01, 2, 1};
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV1).verdict, Verdict::supported);
  f.sds[2].peaks_resolved = 2;
  c = claims::claim_omega(f, kCriteriaV1);
  EXPECT_EQ(c.verdict, Verdict::inconclusive);
  EXPECT_NE(c.measured.find("d = 0.5 (2/3)"), std::string::npos) << c.measured;
}

TEST(Claims, SteadyWhenTheDriftIsSmallOrWithinItsErrors) {
  EXPECT_TRUE(claims::steady(0.4, std::nan(""), 2));  // small: steady with any error
  EXPECT_TRUE(claims::steady(-0.5, 0.01, 2));
  EXPECT_FALSE(claims::steady(0.6, 0.2, 2));           // 3 sigma and above kDriftMax
  EXPECT_TRUE(claims::steady(0.6, 0.4, 2));            // within 2 sigma
  EXPECT_FALSE(claims::steady(-2.4, 0.3, 2));          // the lattice start's small-d drift
  EXPECT_FALSE(claims::steady(0.8, std::nan(""), 2));  // one seed: no error to hide behind
}

}  // namespace

namespace {

using claims::kCriteriaV3;

TEST(Claims, BoundedVerdictNeedsTheWholeIntervalInsideTheBand) {
  // supported: |x| + k err <= B; not supported: |x| > k err (and outside); else inconclusive.
  EXPECT_EQ(claims::bounded_verdict(0.3, 0.1, 4.3, 1.0), Verdict::supported);  // 0.73
  EXPECT_EQ(claims::bounded_verdict(-0.3, 0.1, 4.3, 1.0), Verdict::supported);
  EXPECT_EQ(claims::bounded_verdict(1.45, 0.52, 12.71, 1.0), Verdict::inconclusive);  // 8.1 wide
  EXPECT_EQ(claims::bounded_verdict(1.45, 0.05, 12.71, 1.0), Verdict::not_supported);
  EXPECT_EQ(claims::bounded_verdict(0.5, 0.01, 1.96, 0.1), Verdict::not_supported);
  EXPECT_EQ(claims::bounded_verdict(0.05, 0.01, 1.96, 0.1), Verdict::supported);  // significant
  EXPECT_EQ(claims::bounded_verdict(0.0, NAN, 2, 1.0), Verdict::inconclusive);
  EXPECT_EQ(claims::bounded_verdict(0.0, 0.1, NAN, 1.0), Verdict::inconclusive);
}

// A family whose S_d drift by the given amounts (mean over seeds, error, seeds).
claims::Family drifting(const std::vector<std::array<double, 3>>& drifts) {
  claims::Family f = family("quasi_elastic", {2, 1, 0.5}, [](double) { return 0.5; });
  for (std::size_t i = 0; i < f.sds.size(); ++i)
    f.sds[i].drift = {drifts[i][0], drifts[i][1], drifts[i][2] - 1, 1};
  return f;
}

TEST(Claims, SteadyStateNeedsEvidenceOfSteadinessInVersion3) {
  // The paper study's quasi-elastic d = 1/8 (1.45 +- 0.52 a_0 from two seeds): version 2
  // passes it (within t95(1) = 12.7 errors of 0), version 3 cannot tell (inconclusive).
  auto f = drifting({{{0.1, 0.05, 3}}, {{0.2, 0.1, 3}}, {{1.45, 0.52, 2}}});
  EXPECT_EQ(claims::claim_steady(f, kCriteriaV2).verdict, Verdict::supported);
  auto c = claims::claim_steady(f, kCriteriaV3);
  EXPECT_EQ(c.verdict, Verdict::inconclusive) << c.measured;
  // Every interval inside 1 a_0: supported (0.2 + 4.30 * 0.1 = 0.63).
  f = drifting({{{0.1, 0.05, 3}}, {{0.2, 0.1, 3}}, {{-0.3, 0.15, 3}}});
  EXPECT_EQ(claims::claim_steady(f, kCriteriaV3).verdict, Verdict::supported);
  // A significant drift of 2 a_0 (2 > 4.30 * 0.3): not supported by either version.
  f = drifting({{{0.1, 0.05, 3}}, {{2.0, 0.3, 3}}, {{-0.3, 0.15, 3}}});
  c = claims::claim_steady(f, kCriteriaV3);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
  EXPECT_EQ(claims::claim_steady(f, kCriteriaV2).verdict, Verdict::not_supported);
}

TEST(Claims, SeedsForTheSteadinessBand) {
  // The paper report's dissipative d = 1/4: -0.156 +- 0.33 from 3 seeds (scatter 0.572).
  // 4 seeds: 0.156 + 3.18 * 0.572 / 2 = 1.07 > 1; 5 seeds: 0.156 + 2.78 * 0.256 = 0.87.
  EXPECT_EQ(claims::seeds_for_band(-0.156, 0.33, 3, 1.0), 5);
  // Already inside the band: the seeds it has.
  EXPECT_EQ(claims::seeds_for_band(0.1, 0.05, 3, 1.0), 3);
  // |drift| beyond the band, or too near it for 64 seeds (0.935 +- 1.4 from 2): none.
  EXPECT_EQ(claims::seeds_for_band(1.2, 0.01, 4, 1.0), 0);
  EXPECT_EQ(claims::seeds_for_band(0.935, 1.4, 2, 1.0), 0);
  EXPECT_EQ(claims::seeds_for_band(0.1, 0.05, 1, 1.0), 0);  // one seed: no scatter known
}

TEST(Claims, WhyAnSdIsNotShownSteady) {
  using claims::steadiness_reason;
  EXPECT_EQ(steadiness_reason(Verdict::supported, {0.1, 0.05, 2}, 3, false, 5), "");
  EXPECT_EQ(steadiness_reason(Verdict::inconclusive, {-0.156, 0.33, 2}, 3, false, 6.8),
            "too few seeds: the band needs 5 at this scatter");
  EXPECT_EQ(steadiness_reason(Verdict::not_supported, {2.0, 0.3, 2}, 3, false, 3),
            "drifts significantly: t_eq too short");
  EXPECT_EQ(steadiness_reason(Verdict::inconclusive, {0.935, 1.4, 1}, 2, true, 0.179),
            "window cut for the budget (t_eq = 0.18 tau); |drift| near the band: more seeds "
            "cannot tell, a longer window can");
}

// A family whose four S_d have a_0 = 0.1 d^beta, omega_0 = 0.3 d^-slope, T*_tot = 5 + c d and
// I_d/d = 20 + c d, each with 1 % errors from 4 seeds (dof 3).
claims::Family smallest_family(double beta, double slope, double c) {
  claims::Family f;
  f.name = "dissipative";
  for (double d : {0.25, 0.125, 0.0625, 0.03125}) {
    claims::Sd s;
    s.d = d;
    const auto v = [](double x) { return claims::Value{x, 0.01 * std::abs(x), 3, 1}; };
    s.a_0 = v(0.1 * std::pow(d, beta));
    s.omega_0 = v(0.3 * std::pow(d, -slope));
    s.T_tot = v(5 + c * d);
    s.I_d_over_d = v(20 + c * d);
    f.sds.push_back(s);
  }
  return f;
}

TEST(Claims, TheThreeSmallestDiameters) {
  const auto tests = [](const claims::Family& f) { return claims::smallest_d_tests({f}); };
  // The exact local slope of a power law, and its error: sqrt(2) 1 % / ln 2.
  const claims::Point a{0.0625, 0.025, 0.00025, 3}, b{0.03125, 0.025 * std::sqrt(0.5), 0, 3};
  const auto sl = claims::local_slope(a, {b.d, b.value, 0.01 * b.value, 3});
  EXPECT_NEAR(sl.value, 0.5, 1e-12);
  EXPECT_NEAR(sl.err, std::sqrt(2.0) * 0.01 / std::log(2.0), 1e-12);
  EXPECT_NEAR(sl.t95, claims::step_tolerance(kCriteriaV3, {0, 0, 0.01, 3}, {0, 0, 0.01, 3}),
              1e-12);  // t95(6) = 2.447
  EXPECT_NEAR(sl.t95, 2.4469, 1e-4);
  // a_0 ~ d^1/2, omega_0 flat, T*_tot and I_d/d falling as d -> 0 (c = 100): all supported, over
  // the three smallest d only (d = 1/4 left out).
  auto t = tests(smallest_family(0.5, 0.0, 100));
  ASSERT_EQ(t.size(), 3u);
  for (const auto& x : t) EXPECT_EQ(x.verdict, Verdict::supported) << x.question << x.measured;
  EXPECT_EQ(t[0].measured.find("0.25 ->"), std::string::npos) << t[0].measured;
  // a_0 ~ d (beta = 1), omega_0 ~ d^-0.3, T*_tot and I_d/d rising as d -> 0: not supported.
  t = tests(smallest_family(1.0, 0.3, -10));
  for (const auto& x : t) EXPECT_EQ(x.verdict, Verdict::not_supported) << x.question << x.measured;
  // Within the bands' edges but too noisy to tell (errors of 20 %): inconclusive.
  auto f = smallest_family(0.5, 0.0, 10);
  for (auto& s : f.sds) s.a_0.err = 0.2 * s.a_0.v, s.omega_0.err = 0.2 * s.omega_0.v;
  for (auto& s : f.sds) s.T_tot.err = 0.2 * s.T_tot.v, s.I_d_over_d.err = 0.2 * s.I_d_over_d.v;
  t = tests(f);
  for (const auto& x : t) EXPECT_EQ(x.verdict, Verdict::inconclusive) << x.question << x.measured;
  // An S_d without an oscillator mean: the oscillator tests are inconclusive, saying where.
  f = smallest_family(0.5, 0.0, 100);
  f.sds[2].omega_0.v = NAN;
  t = tests(f);
  EXPECT_EQ(t[1].verdict, Verdict::inconclusive);
  EXPECT_NE(t[1].measured.find("no oscillator mean at d = 0.0625"), std::string::npos);
  EXPECT_EQ(t[2].verdict, Verdict::supported);  // the downturn needs no oscillator
  // Two diameters: one inconclusive row that says why.
  f.sds.resize(2);
  t = tests(f);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].verdict, Verdict::inconclusive);
  EXPECT_EQ(t[0].measured, "the family has 2");
}

TEST(Claims, FourDecadesInconclusiveWhereTheDiametersCannotReachThem) {
  // d = 2 .. 1/4 (make quick): 3 log10 8 = 2.7 decades by construction.
  auto f = family("dissipative", {2, 1, 0.5, 0.25}, [](double) { return 0.5; });
  EXPECT_EQ(claims::claim_decades(f, kCriteriaV2).verdict, Verdict::not_supported);
  auto c = claims::claim_decades(f, kCriteriaV3);
  EXPECT_EQ(c.verdict, Verdict::inconclusive) << c.measured;
  EXPECT_NEAR(c.value, 3 * std::log10(8.0), 1e-9);
  // d = 2 .. 1/16: 4.5 decades, supported.
  f = family("dissipative", {2, 1, 0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  EXPECT_EQ(claims::claim_decades(f, kCriteriaV3).verdict, Verdict::supported);
  // The same diameters but the systems not scaled (N the same at every d): the span falls
  // short of what the diameters reach: not supported.
  for (auto& s : f.sds) s.N = 300;
  c = claims::claim_decades(f, kCriteriaV3);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
}

TEST(Claims, OmegaConstantAndBetaNeedTheirIntervalInsideTheBand) {
  auto f = family("dissipative", {2, 1, 0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  for (auto& sd : f.sds) {
    sd.lfo_seeds = 3;
    sd.fits_converged = 3;
    sd.omega_0 = {1, 0.01, 2, 1};
  }
  f.fit.omega_ok = true;
  // nu = 4: t95 = 2.78. 0.01 + 2.78 * 0.02 = 0.066 <= 0.1: supported.
  f.fit.omega_slope = {0.01, 0.02, 4, 1};
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV3).verdict, Verdict::supported);
  // 0.0159 +- 0.041 (the paper study's dissipative slope): v2 supported, v3 inconclusive.
  f.fit.omega_slope = {0.0159, 0.041, 4, 1};
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV2).verdict, Verdict::supported);
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV3).verdict, Verdict::inconclusive);
  // -0.3 +- 0.02: significant and beyond the band.
  f.fit.omega_slope = {-0.3, 0.02, 4, 1};
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV3).verdict, Verdict::not_supported);
  // One S_d with one converged fit of three: no mean there, inconclusive (version 2 is too,
  // for a different reason: some fit did not converge).
  f.fit.omega_slope = {0.01, 0.02, 4, 1};
  f.sds[2].fits_converged = 1;
  f.sds[2].omega_0 = {NAN, NAN, 0, 1};
  auto c = claims::claim_omega(f, kCriteriaV3);
  EXPECT_EQ(c.verdict, Verdict::inconclusive) << c.measured;
  EXPECT_NE(c.measured.find("no mean at d = 0.5"), std::string::npos) << c.measured;
  // Two of three converged: the mean exists, the claim is judged (the count is reported).
  f.sds[2].fits_converged = 2;
  f.sds[2].omega_0 = {1, 0.01, 1, 1};
  c = claims::claim_omega(f, kCriteriaV3);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  EXPECT_NE(c.measured.find("d = 0.5 (2/3)"), std::string::npos) << c.measured;
  EXPECT_EQ(claims::claim_omega(f, kCriteriaV2).verdict, Verdict::inconclusive);

  // beta: 0.495 +- 0.06 over 4 diameters (nu = 2, t95 = 4.30): the interval +-0.26 is wider
  // than the band 0.25: inconclusive; version 2: supported.
  auto g = family("dissipative", {0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  g.fit.small_d = {true, 0.5, 0.1, {0.495, 0.06, 2, 1}, {0.5, 0.25, 0.125, 0.0625}, ""};
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV2).verdict, Verdict::supported);
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV3).verdict, Verdict::inconclusive);
  g.fit.small_d.beta = {0.52, 0.03, 2, 1};  // 0.02 + 0.13 <= 0.25
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV3).verdict, Verdict::supported);
  g.fit.small_d.beta = {1.0, 0.03, 2, 1};
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV3).verdict, Verdict::not_supported);
}

}  // namespace

namespace {

// Version 4 judges the joint fits' omega_0 (criteria.h kOmega0Source); Fig. 4(b)'s mean and the
// fit table read the family's mean of the same values from FIT.h5, with its Birge ratio and dof.
TEST(Claims, TheFamilyMeanOfOmega0FollowsVersion4sSource) {
  core::FitRecord r;
  r.omega_mean = {0.9, 0.05};
  r.omega_mean_chi2_dof = 1;
  r.joint_omega_mean = {1.1, 0.02};
  r.joint_omega_mean_chi2_dof = 4;
  r.joint_omega_mean_err_dof = 7;
  const auto f = claims::fit_of(r);
  EXPECT_EQ(f.joint_omega_mean.v, 1.1);
  EXPECT_EQ(f.joint_omega_mean.err, 0.02);
  EXPECT_EQ(f.joint_omega_mean.dof, 7);
  EXPECT_EQ(f.joint_omega_mean.err_scale, 2);  // sqrt(chi2/dof)
  const auto& v4 = claims::omega_mean_v4(f);
  if (claims::kOmega0Source == claims::Omega0Source::joint_fit)
    EXPECT_EQ(&v4, &f.joint_omega_mean);
  else
    EXPECT_EQ(&v4, &f.omega_mean);
}

}  // namespace
