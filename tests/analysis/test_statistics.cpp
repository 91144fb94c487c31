#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/statistics.h"
#include "test_rng.h"

namespace {

TEST(Statistics, MeanVarianceExact) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(analysis::mean(x), 2.5);
  EXPECT_DOUBLE_EQ(analysis::variance(x), 5.0 / 3.0);
  const auto e = analysis::mean_over_replicas(x);
  EXPECT_DOUBLE_EQ(e.err, std::sqrt(5.0 / 3.0 / 4.0));
}

TEST(Statistics, BlockedErrorOfAR1MatchesTheory) {
  // AR(1) x_t = a x_{t-1} + e_t with unit-variance noise: the mean of n samples has
  // variance (sigma_x^2 / n) (1 + a) / (1 - a) asymptotically, sigma_x^2 = 1 / (1 - a^2).
  const double a = 0.9;
  const std::size_t n = 1 << 18;
  test_support::Rng rng(42);
  std::vector<double> x(n);
  double prev = 0;
  for (auto& v : x) v = prev = a * prev + rng.normal();
  const double exact = std::sqrt((1 / (1 - a * a)) / static_cast<double>(n) * (1 + a) / (1 - a));
  const auto e = analysis::mean_blocked(x);
  // The bounds follow from the estimator's statistics, not from one generator's draws: at a
  // level of M blocks much longer than the correlation time 19, (err / exact)^2 is
  // chi^2_{M-1} / (M - 1) times c <= 1 (that level's block variance over the asymptotic one),
  // and mean_blocked returns the largest err over the levels M = 2^18, ..., 16, 8. So the ratio
  // is below x only if the level M = 128 (c = 0.995) is, P(chi^2_127 < 127 x^2 / c): 4 sigma
  // (3e-5) at x = 0.756; and it exceeds x only if some level does, at most the sum over levels of
  // P(chi^2_{M-1} > (M - 1) x^2), dominated by M = 8: 4 sigma at x = 2.16 (1.25 is exceeded by
  // up to one series in four). Means over many series: tests/analysis/test_fields.cpp.
  EXPECT_GT(e.err / exact, 0.75);
  EXPECT_LT(e.err / exact, 2.2);
  // The naive error ignores the correlation and is ~sqrt(19) = 4.4 times too small.
  EXPECT_LT(std::sqrt(analysis::variance(x) / static_cast<double>(n)), 0.4 * exact);
}

TEST(QuarterDrift, ZeroForAStationaryPatternAndTheRampForALinearTrend) {
  // a periodic series whose quarters hold whole periods: no drift
  std::vector<double> x;
  for (int i = 0; i < 400; ++i) x.push_back(std::sin(2 * M_PI * i / 25.0));
  EXPECT_NEAR(analysis::quarter_drift(x), 0, 1e-12);
  // x_i = i: last quarter mean 349.5, first quarter mean 49.5
  std::vector<double> ramp;
  for (int i = 0; i < 400; ++i) ramp.push_back(i);
  EXPECT_DOUBLE_EQ(analysis::quarter_drift(ramp), 300.0);
  EXPECT_THROW(analysis::quarter_drift(std::vector<double>{1, 2, 3}), std::invalid_argument);
}

TEST(StudentT95, MatchesTheTablesAndTheNormalLimit) {
  // Two-sided 95 % points of Student's t (any statistics table, e.g. Abramowitz & Stegun 26.7).
  EXPECT_NEAR(analysis::student_t95(1), 12.7062, 1e-4);
  EXPECT_NEAR(analysis::student_t95(2), 4.3027, 1e-4);
  EXPECT_NEAR(analysis::student_t95(4), 2.7764, 1e-4);
  EXPECT_NEAR(analysis::student_t95(10), 2.2281, 1e-4);
  EXPECT_NEAR(analysis::student_t95(30), 2.0423, 1e-4);
  EXPECT_NEAR(analysis::student_t95(INFINITY), 1.95996, 1e-5);
  EXPECT_NEAR(analysis::student_t95(1e8), 1.95996, 1e-5);
  EXPECT_THROW(analysis::student_t95(0.5), std::invalid_argument);
  EXPECT_THROW(analysis::student_t95(NAN), std::invalid_argument);
}

TEST(StudentT95, ThreeSeedIntervalsCoverTheMean95PercentOfTheTime) {
  // Mean +- t95(2) x standard error of 3 Gaussian replicas: 95 % coverage; the "two standard
  // errors" rule covers only 81.6 % (P(|t_2| < 2)). 4000 draws: binomial sigma 0.34 % and 0.61 %.
  test_support::Rng rng(3);
  int t_hits = 0, two_hits = 0;
  const int draws = 4000;
  for (int k = 0; k < draws; ++k) {
    const std::vector<double> x = {rng.normal(), rng.normal(), rng.normal()};
    const auto e = analysis::mean_over_replicas(x);
    t_hits += std::abs(e.value) <= analysis::student_t95(2) * e.err;
    two_hits += std::abs(e.value) <= 2 * e.err;
  }
  EXPECT_NEAR(t_hits / static_cast<double>(draws), 0.95, 0.014);
  EXPECT_NEAR(two_hits / static_cast<double>(draws), 0.816, 0.025);
}

TEST(CombinedDof, WelchSatterthwaite) {
  // Two equal errors of one degree of freedom each: (2 e^2)^2 / (2 e^4) = 2.
  EXPECT_NEAR(analysis::combined_dof(std::vector<double>{0.3, 0.3}, std::vector<double>{1, 1}), 2,
              1e-12);
  // An error without uncertainty of its own adds variance, not dof loss: (1 + 4)^2 / (1 / 2).
  EXPECT_NEAR(analysis::combined_dof(std::vector<double>{1, 2}, std::vector<double>{2, INFINITY}),
              50, 1e-12);
  EXPECT_TRUE(std::isinf(
      analysis::combined_dof(std::vector<double>{1, 2}, std::vector<double>{INFINITY, INFINITY})));
}

}  // namespace
