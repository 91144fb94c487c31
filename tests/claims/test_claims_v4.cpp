// Version 4 of the criteria (docs/CLAIMS.md) on constructed numbers: the two one-sided tests, the
// degrees of freedom of a fit's error (closed forms and the coverage of its interval on
// simulated seeds), the rms deviation, successive distances and their rate, the band on every
// S_d's omega_0, the continuum plateau, the pipeline checks, steadiness by the halves and our
// test of the frequency's theory, each on small families with known verdicts, with version 3's
// verdict beside where the two differ.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "analysis/statistics.h"
#include "claims/claims.h"
#include "claims/family.h"
#include "claims/own_tests.h"
#include "claims/records.h"
#include "claims/series.h"
#include "claims/steadiness.h"
#include "families.h"
#include "test_rng.h"

namespace {

using claims::kCriteriaV3;
using claims::kCriteriaV4;
using claims::Point;
using claims::Verdict;
using claims_test::family;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ClaimsV4, TheCurrentVersionIsFourAndTheEarlierOnesAreUnchanged) {
  EXPECT_EQ(claims::kCurrentVersion, 4);
  EXPECT_EQ(claims::kCurrent.version, 4);
  EXPECT_TRUE(kCriteriaV4.equivalence && kCriteriaV4.fit_dof && kCriteriaV4.successive);
  // version 3 is version 4 without any of its changes; version 2 without version 3's bands
  EXPECT_FALSE(kCriteriaV3.equivalence || kCriteriaV3.fit_dof || kCriteriaV3.successive ||
               kCriteriaV3.omega_band || kCriteriaV3.rms_variation || kCriteriaV3.plateau ||
               kCriteriaV3.pipeline_checks || kCriteriaV3.halves);
  EXPECT_TRUE(kCriteriaV3.bounded);
  EXPECT_FALSE(claims::kCriteriaV2.bounded);
  EXPECT_FALSE(claims::kCriteriaV1.student);
  EXPECT_EQ(claims::kCriteriaV1.small_d, 1.0);
  // the level band of omega_0: 0.05 ln 32
  EXPECT_NEAR(claims::kOmegaLevelBound, 0.05 * std::log(32.0), 1e-15);
}

TEST(ClaimsV4, EquivalenceNeedsTheIntervalWhollyOutsideToReject) {
  using claims::bounded_verdict;
  using claims::equivalence_verdict;
  // 0.08 +- 0.01 under a band of 0.1 (t 1.96): the interval [0.060, 0.0996] is inside
  EXPECT_EQ(equivalence_verdict(0.08, 0.01, 1.96, 0.1), Verdict::supported);
  // 0.085 +- 0.01: the interval [0.065, 0.105] straddles the band's edge: inconclusive; version 3
  // called it not supported because 0.085 > 1.96 * 0.01 although 0.085 lies inside the band
  EXPECT_EQ(equivalence_verdict(0.085, 0.01, 1.96, 0.1), Verdict::inconclusive);
  EXPECT_EQ(bounded_verdict(0.085, 0.01, 1.96, 0.1), Verdict::not_supported);
  // the quasi-elastic omega_0 slope of the paper report: -0.070, t err 0.072, band 0.1
  EXPECT_EQ(equivalence_verdict(-0.070, 0.072 / 2.78, 2.78, 0.1), Verdict::inconclusive);
  // wholly outside: not supported; the sign does not matter
  EXPECT_EQ(equivalence_verdict(-0.2, 0.02, 2, 0.1), Verdict::not_supported);
  EXPECT_EQ(equivalence_verdict(0.141, 0.02, 2, 0.1), Verdict::not_supported);  // 0.101 > 0.1
  EXPECT_EQ(equivalence_verdict(0.139, 0.02, 2, 0.1), Verdict::inconclusive);   // 0.099
  EXPECT_EQ(equivalence_verdict(0.0, NAN, 2, 0.1), Verdict::inconclusive);
  EXPECT_EQ(equivalence_verdict(0.0, 0.01, NAN, 0.1), Verdict::inconclusive);
  // band_verdict picks the rule of the version
  EXPECT_EQ(claims::band_verdict(kCriteriaV4, 0.085, 0.01, 1.96, 0.1), Verdict::inconclusive);
  EXPECT_EQ(claims::band_verdict(kCriteriaV3, 0.085, 0.01, 1.96, 0.1), Verdict::not_supported);
}

TEST(ClaimsV4, RangesAndSignsNeedTheWholeInterval) {
  using claims::interval_verdict;
  EXPECT_EQ(interval_verdict(0.2, 0.02, 0.1, 0.4, 2), Verdict::supported);
  EXPECT_EQ(interval_verdict(0.13, 0.02, 0.1, 0.4, 2), Verdict::inconclusive);  // [0.09, 0.17]
  EXPECT_EQ(interval_verdict(0.05, 0.02, 0.1, 0.4, 2), Verdict::not_supported);
  EXPECT_EQ(interval_verdict(0.5, 0.02, 0.1, 0.4, 2), Verdict::not_supported);
  // version 3's range test was supported inside the range however wide the error
  EXPECT_EQ(claims::inside(0.2, 1.0, 0.1, 0.4, 2), Verdict::supported);
  EXPECT_EQ(interval_verdict(0.2, 1.0, 0.1, 0.4, 2), Verdict::inconclusive);
  // "at most": an infinite lower bound
  EXPECT_EQ(interval_verdict(0.02, 0.01, -kInf, 0.1, 3), Verdict::supported);
  // sign claims: x > 0 beyond t err
  EXPECT_EQ(claims::sign_verdict(kCriteriaV4, 0.01, 0.02, +1, 2), Verdict::inconclusive);
  EXPECT_EQ(claims::sign_verdict(kCriteriaV3, 0.01, 0.02, +1, 2), Verdict::supported);
  EXPECT_EQ(claims::sign_verdict(kCriteriaV4, 0.05, 0.02, +1, 2), Verdict::supported);
  EXPECT_EQ(claims::sign_verdict(kCriteriaV4, -0.05, 0.02, +1, 2), Verdict::not_supported);
  EXPECT_EQ(claims::sign_verdict(kCriteriaV4, 0.0, 0.02, +1, 2), Verdict::inconclusive);
}

// Points q = C d^b exactly on a power law with relative errors rel and dof each.
std::vector<Point> on_law(const std::vector<double>& ds, double b, double rel, double dof) {
  std::vector<Point> p;
  for (double d : ds) p.push_back({d, 0.3 * std::pow(d, b), rel * 0.3 * std::pow(d, b), dof});
  return p;
}

TEST(ClaimsV4, FitErrorDofClosedForms) {
  // Four diameters halving, equal relative errors of nu = 2 each, no scatter (chi2 = 0): the
  // slope's coefficients are proportional to x_i - xbar = (1.5, 0.5, -0.5, -1.5) ln 2, so the
  // Welch-Satterthwaite dof is nu (sum a)^2 / sum a^2 with a = (2.25, 0.25, 0.25, 2.25).
  const std::vector<double> ds = {0.5, 0.25, 0.125, 0.0625};
  EXPECT_NEAR(claims::fit_error_dof(on_law(ds, 0.5, 0.05, 2)), 2 * 25 / 10.25, 1e-9);
  // infinite dof of every point: infinite (the normal 1.96)
  EXPECT_EQ(claims::fit_error_dof(on_law(ds, 0.5, 0.05, kInf)), kInf);
  // a point without a degree of freedom: none
  auto p = on_law(ds, 0.5, 0.05, 2);
  p[1].dof = 0;
  EXPECT_TRUE(std::isnan(claims::fit_error_dof(p)));
  // scatter beyond the errors (chi2/dof > 1): the scatter sets the error, n - 2
  p = on_law(ds, 0.5, 0.01, 2);
  p[1].value *= 1.1, p[2].value *= 0.9;
  EXPECT_EQ(claims::fit_error_dof(p), 2.0);
  // two points: no residual, the points' dof (WS of two equal contributions: 2 nu)
  EXPECT_NEAR(claims::fit_error_dof(on_law({1, 0.5}, 0.5, 0.05, 3)), 6, 1e-9);
  // log_fit carries it, with the slope and the fit stage's Birge-scaled error
  const auto f = claims::log_fit(on_law(ds, 0.5, 0.05, 2));
  ASSERT_TRUE(f.ok) << f.why;
  EXPECT_NEAR(f.slope, 0.5, 1e-12);
  EXPECT_NEAR(f.dof, 2 * 25 / 10.25, 1e-9);
}

// The t95 interval of a fitted exponent with the dof of version 4 covers the true exponent
// about 95 % of the time when each point is the mean of 3 seeds with its own seed error (the
// errors themselves uncertain, nu = 2); the dof of version 3 (n - 2 = 2) over-covers.
TEST(ClaimsV4, FitErrorDofGivesTheIntervalItsCoverage) {
  test_support::Rng rng(20240);
  const std::vector<double> ds = {0.5, 0.25, 0.125, 0.0625};
  const double beta = 0.5, sigma = 0.1;  // per-seed scatter of ln a_0
  const int trials = 4000, seeds = 3;
  int cover4 = 0, cover3 = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<Point> p;
    for (double d : ds) {
      double m = 0, ss = 0;
      double y[seeds];
      for (double& v : y) v = beta * std::log(d) + sigma * rng.normal(), m += v / seeds;
      for (double v : y) ss += (v - m) * (v - m);
      const double se = std::sqrt(ss / (seeds - 1) / seeds);
      p.push_back({d, std::exp(m), std::exp(m) * se, seeds - 1.0});
    }
    const auto f = claims::log_fit(p);
    ASSERT_TRUE(f.ok);
    const double miss = std::abs(f.slope - beta);
    cover4 += miss <= analysis::student_t95(f.dof) * f.slope_err;
    cover3 += miss <= analysis::student_t95(2) * f.slope_err;
  }
  const double c4 = static_cast<double>(cover4) / trials, c3 = static_cast<double>(cover3) / trials;
  EXPECT_GT(c4, 0.93) << c4;
  EXPECT_LT(c4, 0.975) << c4;
  EXPECT_GT(c3, c4 + 0.01) << c3 << " vs " << c4;
}

TEST(ClaimsV4, RmsDeviationAndTheRange) {
  // 20, 22, 24: mean 22, s = 2
  const std::vector<Point> p = {{2, 20, 0.3, 2}, {1, 22, 0.1, 2}, {0.5, 24, 0.4, 2}};
  const auto r = claims::rms_deviation(p);
  EXPECT_NEAR(r.value, 2.0 / 22, 1e-15);
  // the first-order error against a numerical derivative
  double var = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto q = p;
    const double h = 1e-6;
    q[i].value += h;
    const double g = (claims::rms_deviation(q).value - r.value) / h;
    var += g * g * p[i].err * p[i].err;
  }
  EXPECT_NEAR(r.err, std::sqrt(var), 1e-6);
  EXPECT_GT(r.dof, 2);
  EXPECT_NEAR(claims::range_over_mean(p), 4.0 / 22, 1e-15);
  // one far-off S_d decides the range, less the rms
  const std::vector<Point> far = {{2, 14, 0.1, 2},
                                  {1, 22, 0.1, 2},
                                  {0.5, 22.5, 0.1, 2},
                                  {0.25, 23, 0.1, 2},
                                  {0.125, 22.5, 0.1, 2}};
  EXPECT_GT(claims::range_over_mean(far), 2 * claims::rms_deviation(far).value);
}

// A family whose phi = 0.5 + shift(d) on every slab (T* = 2 phi), 3 seeds, errors 1e-4.
TEST(ClaimsV4, ConvergenceBySuccessiveDistances) {
  const std::vector<double> ds = {2, 1, 0.5, 0.25, 0.125, 0.0625};
  // converging like d^1: successive distances shrink by 2 per halving, rate about 1
  auto conv = family("dissipative", ds, [](double d) { return 0.5 + 0.02 * d; });
  auto c = claims::claim_convergence(conv, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  EXPECT_NEAR(c.value, 1.0, 0.05);
  EXPECT_EQ(claims::claim_convergence(conv, kCriteriaV3).verdict, Verdict::supported);
  // a walk that never settles: phi grows by the same factor 1.008 at every halving (phi = 0.5
  // d^-log2(1.008)). The distance from the smallest d shrinks towards it (version 3:
  // supported); the successive distances stay put, rate 0 (version 4: inconclusive).
  auto walk =
      family("dissipative", ds, [](double d) { return 0.5 * std::pow(d, -std::log2(1.008)); });
  c = claims::claim_convergence(walk, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::inconclusive) << c.measured;
  EXPECT_NEAR(c.value, 0.0, 0.05);
  EXPECT_EQ(claims::claim_convergence(walk, kCriteriaV3).verdict, Verdict::supported);
  // moving apart as d -> 0 (shift ~ d^-1): rate -1, not supported
  auto apart = family("dissipative", ds, [](double d) { return 0.5 + 0.0005 / d; });
  c = claims::claim_convergence(apart, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
  EXPECT_NEAR(c.value, -1.0, 0.05);
  // identical profiles at the small d: a distance the noise explains, no rate through it
  auto flat = family("dissipative", ds, [](double d) { return d > 0.3 ? 0.5 + 0.01 * d : 0.5; });
  c = claims::claim_convergence(flat, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::inconclusive) << c.measured;
  EXPECT_NE(c.measured.find("within the noise"), std::string::npos) << c.measured;
  // the successive distances themselves: on the smaller d's grid, the pair's geometric mean d
  const auto p = claims::successive_distances(conv, true);
  ASSERT_EQ(p.size(), ds.size() - 1);
  EXPECT_NEAR(p[0].d, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p[0].value, 0.02 / 0.52, 1e-3);  // |0.54 - 0.52| / 0.52 less the noise
  EXPECT_EQ(p[0].dof, 2);
}

TEST(ClaimsV4, QuasiElasticFasterByPathLength) {
  const std::vector<double> ds = {2, 1, 0.5, 0.25};
  const auto close = family("quasi_elastic", ds, [](double d) { return 0.5 + 0.002 * d; });
  const auto far = family("dissipative", ds, [](double d) { return 0.5 + 0.05 * d; });
  auto c = claims::claim_qe_faster(&far, &close, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  // path lengths: the sum over the halvings of |shift(d) - shift(d/2)| / phi(d/2)
  const auto path = [](double a) {
    double L = 0;
    for (double d : {2.0, 1.0, 0.5}) L += a * d / 2 / (0.5 + a * d / 2);
    return L;
  };
  EXPECT_NEAR(c.value, path(0.05) - path(0.002), 1e-4);
  EXPECT_EQ(claims::claim_qe_faster(&close, &far, kCriteriaV4).verdict, Verdict::not_supported);
  // equal families: the difference is within its errors
  EXPECT_EQ(claims::claim_qe_faster(&far, &far, kCriteriaV4).verdict, Verdict::inconclusive);
  EXPECT_EQ(claims::claim_qe_faster(&far, nullptr, kCriteriaV4).verdict, Verdict::inconclusive);
}

// The omega_0 version 4 judges (criteria.h's kOmega0Source), to set in a test.
claims::Value& w4(claims::Sd& sd) {
  return claims::kOmega0Source == claims::Omega0Source::joint_fit ? sd.omega_0_joint : sd.omega_0;
}

// A family of six S_d (d = 2 .. 1/16) with the given omega_0 (1 % errors, 3 converged fits).
claims::Family with_omega(const std::vector<double>& w) {
  auto f = family("dissipative", {2, 1, 0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  for (std::size_t i = 0; i < f.sds.size(); ++i) {
    w4(f.sds[i]) = {w[i], 0.01 * w[i], 2, 1};
    f.sds[i].fits_converged = f.sds[i].lfo_seeds = 3;
  }
  return f;
}

TEST(ClaimsV4, OmegaRoughlyConstantIsABandOnEverySd) {
  // flat within 5 %: every S_d inside +-0.173
  auto c = claims::claim_omega(with_omega({1.0, 1.05, 0.97, 1.02, 0.99, 1.03}), kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  EXPECT_NE(c.measured.find("chi2/dof about the weighted mean"), std::string::npos);
  // a V (1.52, 0.96, 0.66, 0.80, 1.09, 1.14): a slope near 0, but d = 2 and d = 1/2 lie outside
  // the band by far more than their errors; the value is the largest |ln(omega_0 / omega_bar)|
  const std::vector<double> vee = {1.52, 0.96, 0.66, 0.80, 1.09, 1.14};
  c = claims::claim_omega(with_omega(vee), kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
  double lnbar = 0, worst = 0;
  for (double x : vee) lnbar += std::log(x) / 6;
  for (double x : vee) worst = std::max(worst, std::abs(std::log(x) - lnbar));
  EXPECT_NEAR(c.value, worst, 1e-12);
  EXPECT_NEAR(worst, std::log(1.52) - lnbar, 1e-12);
  // wide errors: inside the band but the intervals too wide to tell
  auto wide = with_omega({1.0, 1.05, 0.97, 1.02, 0.99, 1.03});
  for (auto& sd : wide.sds) w4(sd).err = 0.1;
  EXPECT_EQ(claims::claim_omega(wide, kCriteriaV4).verdict, Verdict::inconclusive);
  // an S_d without omega_0: inconclusive, saying where
  auto none = with_omega({1.0, 1.05, 0.97, 1.02, 0.99, 1.03});
  w4(none.sds[3]) = {NAN, NAN, 0, 1};
  c = claims::claim_omega(none, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::inconclusive);
  EXPECT_NE(c.measured.find("no omega_0 at d = 0.25"), std::string::npos) << c.measured;
  // only the paper's range counts: an S_d at d = 1/32 far off does not enter
  auto deeper = with_omega({1.0, 1.05, 0.97, 1.02, 0.99, 1.03});
  deeper.sds.push_back(deeper.sds.back());
  deeper.sds.back().d = 1.0 / 32;
  w4(deeper.sds.back()) = {3.0, 0.03, 2, 1};
  EXPECT_EQ(claims::claim_omega(deeper, kCriteriaV4).verdict, Verdict::supported);
}

TEST(ClaimsV4, IdVariationByItsRmsWithTheOthersBeside) {
  // 14 at d = 2, the rest within 2 % of 22.5: the range is 43 % (version 3: not supported, beyond
  // the dissipative band's upper edge 40 %), the rms 18 % (inside [10 %, 40 %])
  auto f = family("dissipative", {2, 1, 0.5, 0.25, 0.125}, [](double) { return 0.5; });
  const double v[] = {14, 22, 22.5, 23, 22.5};
  for (std::size_t i = 0; i < f.sds.size(); ++i) {
    f.sds[i].I_d_over_d = {v[i], 0.05, 3, 1};
    f.sds[i].r = f.sds[i].r_wall = std::sqrt(1 - 0.19 * f.sds[i].d * f.sds[i].d);
  }
  auto c = claims::claim_id_variation(f, true, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  EXPECT_NEAR(c.value, claims::rms_deviation(claims::points(f, &claims::Sd::I_d_over_d)).value,
              1e-15);
  EXPECT_NE(c.measured.find("without d = 2"), std::string::npos) << c.measured;
  EXPECT_NE(c.measured.find("r_w = r_d at every d"), std::string::npos) << c.measured;
  EXPECT_NE(c.measured.find("r_w = 0.4899"), std::string::npos) << c.measured;
  EXPECT_EQ(claims::claim_id_variation(f, true, kCriteriaV3).verdict, Verdict::not_supported);
  // the quasi-elastic band "at most 10 %" is not tested at 0
  auto q = family("quasi_elastic", {2, 1, 0.5}, [](double) { return 0.5; });
  const double w[] = {40, 40.4, 40.2};
  for (std::size_t i = 0; i < q.sds.size(); ++i) q.sds[i].I_d_over_d = {w[i], 0.1, 3, 1};
  EXPECT_EQ(claims::claim_id_variation(q, false, kCriteriaV4).verdict, Verdict::supported);
}

TEST(ClaimsV4, BetaWithTheDegreesOfFreedomOfTheSeedErrors) {
  // beta 0.52 +- 0.06 over four diameters with 3 seeds each and no scatter beyond the errors:
  // nu = 2 * 25 / 10.25 = 4.9, t95 = 2.6, interval +-0.156: supported; version 3's t95(2) =
  // 4.30 makes it +-0.26, wider than the band 0.25: inconclusive
  auto g = family("dissipative", {0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  for (auto& sd : g.sds) sd.a_0 = {0.1 * std::pow(sd.d, 0.52), 0.01 * std::pow(sd.d, 0.52), 2, 1};
  g.fit.small_d = {true, 0.5, 0.1, {0.52, 0.06, 2, 1}, {0.5, 0.25, 0.125, 0.0625}, "", NAN};
  auto c = claims::claim_beta(g, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  EXPECT_NE(c.measured.find("nu = 4.88"), std::string::npos) << c.measured;
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV3).verdict, Verdict::inconclusive);
  // FIT.h5's dof where it records them
  g.fit.small_d.err_dof = 2;
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV4).verdict, Verdict::inconclusive);
  // beta = 1 +- 0.06: wholly outside 0.5 +- 0.25 (with the points' dof again)
  g.fit.small_d.err_dof = NAN;
  g.fit.small_d.beta = {1.0, 0.06, 2, 1};
  EXPECT_EQ(claims::claim_beta(g, kCriteriaV4).verdict, Verdict::not_supported);
}

TEST(ClaimsV4, TrendSlopeWithTheDegreesOfFreedomOfTheSeedErrors) {
  // T*_tot ~ d^-0.02 over four diameters, 1 % errors of 2 dof each: the slope -0.02 +- 0.0065;
  // t95(4.9) = 2.6 makes it significant (0.017), t95(2) = 4.30 does not (0.028)
  const auto p = on_law({2, 1, 0.5, 0.25}, -0.02, 0.01, 2);
  EXPECT_EQ(claims::trend(p, +1, kCriteriaV4).verdict, Verdict::supported);
  EXPECT_EQ(claims::trend(p, +1, kCriteriaV3).verdict, Verdict::inconclusive);
}

// The continuum distances D(d) of a family: one converged floor_T solution per S_d whose phi
// differs from the S_d's by D(d).
// (phi = 0.5 (1 + D) against a solution phi = 0.5: relative distance D).
claims::Family with_continuum(const std::vector<double>& dist) {
  auto f = family("dissipative", {2, 1, 0.5, 0.25, 0.125}, [](double) { return 0.5; });
  for (std::size_t i = 0; i < f.sds.size(); ++i) {
    f.sds[i].phi = claims_test::line(200, 0.5 * (1 + dist[i]) - 1, 1e-4);
    claims::ContinuumMode m;
    m.name = "floor_T";
    m.converged = true;
    m.phi = claims_test::line(200, -0.5, 0);
    m.T = claims_test::line(200, 0, 0);
    f.sds[i].continuum = {m};
  }
  return f;
}

TEST(ClaimsV4, ContinuumComparisonAsAMeasuredPlateau) {
  // a plateau at 0.1 with a spread of 2 %: the slope's interval inside +-0.1, not supported
  // (version 3: each wiggle judged against errors of 3e-4)
  auto c = claims::claim_approaches_continuum(with_continuum({0.1, 0.102, 0.098, 0.101, 0.099}),
                                              kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
  EXPECT_NEAR(c.value, 0.1, 1e-3);
  EXPECT_NE(c.measured.find("spread"), std::string::npos) << c.measured;
  // approaching like d^1/2 with 3 % scatter: supported
  std::vector<double> d12;
  const double wobble[] = {1.03, 0.97, 1.02, 0.98, 1.0};
  int i = 0;
  for (double d : {2.0, 1.0, 0.5, 0.25, 0.125}) d12.push_back(0.1 * std::sqrt(d) * wobble[i++]);
  c = claims::claim_approaches_continuum(with_continuum(d12), kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::supported) << c.measured;
  // moving away like d^-1/2: not supported
  std::vector<double> away;
  for (double x : d12) away.insert(away.begin(), x);
  c = claims::claim_approaches_continuum(with_continuum(away), kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::not_supported) << c.measured;
  // a scatter too large to tell a slope from a plateau: inconclusive
  c = claims::claim_approaches_continuum(with_continuum({0.1, 0.2, 0.05, 0.15, 0.08}), kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::inconclusive) << c.measured;
}

TEST(ClaimsV4, ConstructionAndBookkeepingArePipelineChecks) {
  auto f = family("dissipative", {2, 1, 0.5, 0.25, 0.125, 0.0625}, [](double) { return 0.5; });
  for (auto& sd : f.sds) sd.closure = {0.01, 0.005, 2, 1};
  EXPECT_TRUE(claims::claim_decades(f, kCriteriaV4).check);
  EXPECT_FALSE(claims::claim_decades(f, kCriteriaV3).check);
  auto c = claims::claim_closure(f, kCriteriaV4);
  EXPECT_TRUE(c.check);
  // every S_d's interval at most 5 %: 0.01 + 4.30 * 0.005 = 0.0315
  EXPECT_EQ(c.verdict, Verdict::supported);
  f.sds[2].closure = {0.04, 0.005, 2, 1};  // [0.0185, 0.0615]: cannot tell
  EXPECT_EQ(claims::claim_closure(f, kCriteriaV4).verdict, Verdict::inconclusive);
  EXPECT_EQ(claims::claim_closure(f, kCriteriaV3).verdict, Verdict::supported);
  // evaluate_claims: the checks are flagged, the claims not
  claims::Family q = f;
  q.name = "quasi_elastic";
  int checks = 0;
  for (const auto& x : claims::evaluate_claims({f, q})) {
    const bool is_check = x.id == "N_per_area_four_decades" || x.id == "energy_closure";
    EXPECT_EQ(x.check, is_check) << x.id;
    checks += x.check;
    EXPECT_EQ(x.earlier.size(), 3u) << x.id;  // versions 1, 2 and 3 beside
  }
  EXPECT_EQ(checks, 4);
}

// An S_d with drift 0.1 +- 0.05 a_0 (5 seeds) and halves whose relative change is `change`
// with error `err` (paired, 4 dof).
claims::Sd halves_sd(double change, double err) {
  claims::Sd sd;
  sd.d = 0.5;
  sd.drift = {0.1, 0.05, 4, 1};
  for (auto* h : {&sd.I_d_halves, &sd.T_tot_halves}) {
    h->present = true;
    h->first = {10 * (1 - change / 2), 0.1, 4, 1};
    h->second = {10 * (1 + change / 2), 0.1, 4, 1};
    h->change = {10 * change, 10 * err, 4, 1};
  }
  return sd;
}

TEST(ClaimsV4, SteadinessByTheDriftAndTheHalves) {
  // halves 0.3 % +- 0.2 % apart (t95(4) = 2.78): [-0.26, 0.86] % inside +-2 %
  auto s = claims::sd_steadiness(halves_sd(0.003, 0.002));
  EXPECT_EQ(s.verdict, Verdict::supported);
  EXPECT_NEAR(s.I_d.x.value, 0.003, 1e-12);
  EXPECT_NEAR(s.I_d.x.err, 0.002, 1e-12);
  // 5 % apart: the window still relaxing
  s = claims::sd_steadiness(halves_sd(0.05, 0.002));
  EXPECT_EQ(s.verdict, Verdict::not_supported);
  EXPECT_EQ(claims::halves_reason(s),
            "I_d: halves differ beyond the band; T*_tot: halves differ "
            "beyond the band");
  // 1.5 % +- 0.5 %: too uncertain
  EXPECT_EQ(claims::sd_steadiness(halves_sd(0.015, 0.005)).verdict, Verdict::inconclusive);
  // without the halves: inconclusive under version 4, the drift alone under version 3
  claims::Sd bare = halves_sd(0, 0);
  bare.I_d_halves = bare.T_tot_halves = {};
  EXPECT_EQ(claims::sd_steadiness(bare).verdict, Verdict::inconclusive);
  EXPECT_EQ(claims::sd_steadiness(bare, kCriteriaV3).verdict, Verdict::supported);
  EXPECT_NE(claims::halves_reason(claims::sd_steadiness(bare)).find("no halves"),
            std::string::npos);
  // unpaired halves: the two errors combined as independent
  claims::HalfTotals h = halves_sd(0.01, 0).I_d_halves;
  h.change = {NAN, NAN, NAN, 1};
  const auto x = claims::halves_change(h);
  EXPECT_NEAR(x.value, 0.01, 1e-12);
  EXPECT_NEAR(x.err, std::hypot(0.1, 0.1) / 10, 1e-12);
  EXPECT_NEAR(x.t95, analysis::student_t95(8), 1e-9);  // WS of two equal errors of 4 dof
  // the family's claim: every S_d steady
  auto f = family("quasi_elastic", {2, 1, 0.5}, [](double) { return 0.5; });
  for (auto& sd : f.sds) {
    const auto t = halves_sd(0.003, 0.002);
    sd.drift = t.drift, sd.I_d_halves = t.I_d_halves, sd.T_tot_halves = t.T_tot_halves;
  }
  EXPECT_EQ(claims::claim_steady(f, kCriteriaV4).verdict, Verdict::supported);
  f.sds[1].T_tot_halves = halves_sd(0.05, 0.002).T_tot_halves;
  const auto c = claims::claim_steady(f, kCriteriaV4);
  EXPECT_EQ(c.verdict, Verdict::not_supported);
  EXPECT_NE(c.measured.find("d = 1"), std::string::npos) << c.measured;
}

TEST(ClaimsV4, TheHalvesInputFillsTheSd) {
  claims::HalvesInput in;
  in.I_d_first = {10, 0.1, 0.1, 0.05};
  in.I_d_second = {10.1, 0.1, 0.1, 0.05};
  in.T_tot_first = {2, 0.01, 0.005, 0.01};  // the blocked error the larger
  in.T_tot_second = {2.02, 0.01, 0.01, 0.005};
  in.n_seeds = 4;
  in.blocks = 40;
  claims::Sd sd;
  claims::add_halves(in, sd);
  EXPECT_TRUE(sd.I_d_halves.present);
  EXPECT_EQ(sd.I_d_halves.first.dof, 3);     // seeds - 1
  EXPECT_EQ(sd.T_tot_halves.first.dof, 19);  // half the blocks - 1
  EXPECT_TRUE(std::isnan(sd.I_d_halves.change.v));
  in.has_change = true;
  in.I_d_change = {0.1, 0.02, 0.02, 0.01};
  claims::add_halves(in, sd);
  EXPECT_EQ(sd.I_d_halves.change.v, 0.1);
  EXPECT_NEAR(claims::halves_change(sd.I_d_halves).value, 0.1 / 10.05, 1e-12);
}

TEST(ClaimsV4, AFieldsRecordFillsTheHalvesAndTheTheory) {
  core::FieldsRecord r;
  r.seeds = {"1", "2", "3", "4", "5"};
  r.totals.blocks = 100;
  // without halves or theory: nothing filled, the claims say so
  claims::Sd bare;
  claims::add_fields(r, bare);
  EXPECT_FALSE(bare.I_d_halves.present);
  EXPECT_TRUE(std::isnan(bare.theory.spring.v));
  r.halves.present = true;
  r.halves.I_d = {{10, 0.1, 0.1, 0.05}, {10.2, 0.1, 0.1, 0.05}, {0.2, 0.05, 0.05, 0.02}, 4};
  r.halves.T_tot = {{2, 0.01, 0.01, 0.005}, {2, 0.01, 0.01, 0.005}, {0, 0.004, 0.002, 0.004}, 37};
  r.frequency.present = true;
  core::SplitTheory half, edge;
  half.rule = "phi_half", half.found = 1;
  half.omega_spring = {9, 1, 1, 0.5};  // another rule: not the claim's
  edge.rule = claims::kTheorySplit, edge.found = 1;
  edge.z_b = {3.25, 0.1, 0.1, 0.05};
  edge.omega_paper = {0.2, 0.01, 0.01, 0.005};
  edge.omega_spring = {0.95, 0.02, 0.01, 0.02};  // the blocked error the larger
  r.frequency.splits = {half, edge};
  claims::Sd sd;
  claims::add_fields(r, sd);
  ASSERT_TRUE(sd.I_d_halves.present);
  EXPECT_EQ(sd.I_d_halves.change.v, 0.2);
  EXPECT_EQ(sd.I_d_halves.change.dof, 4);  // coarsegrain's, not the rule of thumb
  EXPECT_EQ(sd.T_tot_halves.change.dof, 37);
  EXPECT_EQ(sd.theory.spring.v, 0.95);
  EXPECT_EQ(sd.theory.sqrt_g_rho_over_m.v, 0.2);
  EXPECT_EQ(sd.theory.spring.dof, 4);  // the smaller: seeds - 1 for omega_paper
  EXPECT_NE(sd.theory.split.find("3.25"), std::string::npos) << sd.theory.split;
  // the claim's split not found: no estimate
  r.frequency.splits[1].found = 0;
  claims::Sd none;
  claims::add_fields(r, none);
  EXPECT_TRUE(std::isnan(none.theory.spring.v));
}

TEST(ClaimsV4, OurTestOfTheFrequencysTheory) {
  auto f = with_omega({1.0, 1.05, 0.97, 1.02, 0.99, 1.03});
  // no estimate recorded: inconclusive, saying so
  auto t = claims::frequency_theory_tests({f});
  ASSERT_EQ(t.size(), 2u);
  for (const auto& x : t) {
    EXPECT_EQ(x.verdict, Verdict::inconclusive);
    EXPECT_NE(x.measured.find("no estimate in FIELDS.h5"), std::string::npos) << x.measured;
    EXPECT_FALSE(x.v3.has_value());
  }
  // sqrt(g rho_g / m_s) within 5 % of omega_0 (2 % errors): supported; the spring a factor
  // sqrt(2) off: not supported
  for (auto& sd : f.sds) {
    claims::add_frequency_theory({{1.04 * w4(sd).v, 0.02 * w4(sd).v},
                                  {std::sqrt(2.0) * w4(sd).v, 0.01},
                                  4,
                                  "gas: phi below its maximum"},
                                 sd);
  }
  t = claims::frequency_theory_tests({f});
  EXPECT_EQ(t[0].verdict, Verdict::supported) << t[0].measured;
  EXPECT_EQ(t[1].verdict, Verdict::not_supported) << t[1].measured;
  EXPECT_EQ(f.sds[0].theory.split, "gas: phi below its maximum");
}

TEST(ClaimsV4, TheThreeSmallestDiametersKeepVersion3Beside) {
  // a_0's local exponents 0.74 +- 0.02 (t95 interval [0.70, 0.78]): across the band's edge 0.75,
  // significantly away from 0.5: version 4 inconclusive, version 3 not supported
  claims::Family f;
  f.name = "quasi_elastic";
  for (double d : {0.25, 0.125, 0.0625}) {
    claims::Sd s;
    s.d = d;
    s.a_0 = {0.1 * std::pow(d, 0.74), 0.001 * std::pow(d, 0.74), 10, 1};
    s.omega_0 = {1, 0.01, 10, 1};
    f.sds.push_back(s);
  }
  const auto t = claims::smallest_d_tests({f});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].verdict, Verdict::inconclusive) << t[0].measured;
  ASSERT_TRUE(t[0].v3.has_value());
  EXPECT_EQ(*t[0].v3, Verdict::not_supported);
  EXPECT_EQ(t[1].verdict, Verdict::supported) << t[1].measured;  // omega_0 flat
  EXPECT_EQ(*t[1].v3, Verdict::supported);
}

}  // namespace
