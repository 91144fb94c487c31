// Power-law fits (analysis/powerlaw_fit.h): exact recovery, the closed-form weighted
// straight line as an oracle, and honest error bars over many noisy draws.
#include "analysis/powerlaw_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/statistics.h"
#include "test_rng.h"

namespace {

using analysis::fit_power_law;
using analysis::fit_power_law_fixed;
using analysis::weighted_mean;

const std::vector<double> kD = {2, 1, 0.5, 0.25, 0.125, 0.0625};

TEST(PowerLawFit, ExactDataIsRecoveredExactly) {
  std::vector<double> a, err;
  for (double d : kD) {
    a.push_back(0.37 * std::pow(d, 0.43));
    err.push_back(0.01 * (1 + d));
  }
  const auto f = fit_power_law(kD, a, err);
  EXPECT_NEAR(f.beta, 0.43, 1e-12);
  EXPECT_NEAR(f.C, 0.37, 1e-12);
  EXPECT_NEAR(f.chi2, 0.0, 1e-18);
  EXPECT_EQ(f.dof, 4);
  const auto h = fit_power_law_fixed(kD, a, err, 0.43);
  EXPECT_NEAR(h.C, 0.37, 1e-12);
  EXPECT_EQ(h.dof, 5);
  EXPECT_EQ(h.beta_err, 0.0);
}

TEST(PowerLawFit, MatchesClosedFormWeightedLine) {
  const std::vector<double> x = {2, 1, 0.5, 0.25};
  const std::vector<double> a = {0.51, 0.33, 0.27, 0.16};
  const std::vector<double> e = {0.02, 0.03, 0.01, 0.02};
  // Straight line y = p + q u, u = ln x, y = ln a, weights w = (a / e)^2 (Numerical Recipes 15.2).
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = (a[i] / e[i]) * (a[i] / e[i]), u = std::log(x[i]), y = std::log(a[i]);
    S += w;
    Sx += w * u;
    Sy += w * y;
    Sxx += w * u * u;
    Sxy += w * u * y;
  }
  const double Delta = S * Sxx - Sx * Sx;
  const double p = (Sxx * Sy - Sx * Sxy) / Delta, q = (S * Sxy - Sx * Sy) / Delta;
  double chi2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = (std::log(a[i]) - p - q * std::log(x[i])) * a[i] / e[i];
    chi2 += r * r;
  }
  const auto f = fit_power_law(x, a, e);
  EXPECT_NEAR(f.lnC, p, 1e-12);
  EXPECT_NEAR(f.beta, q, 1e-12);
  EXPECT_NEAR(f.chi2, chi2, 1e-10);
  EXPECT_NEAR(f.chi2_dof, chi2 / 2, 1e-10);
  // The errors of the closed form, times the Birge ratio max(1, sqrt(chi2/dof)).
  const double s = std::max(1.0, std::sqrt(chi2 / 2));
  EXPECT_NEAR(f.err_scale, s, 1e-10);
  EXPECT_NEAR(f.lnC_err, s * std::sqrt(Sxx / Delta), 1e-12);
  EXPECT_NEAR(f.beta_err, s * std::sqrt(S / Delta), 1e-12);
  EXPECT_NEAR(f.cov_lnC_beta, -s * s * Sx / Delta, 1e-12);
  // Fixed exponent 1/2: ln C is the weighted mean of ln a - ln x / 2.
  double sw = 0, swy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = (a[i] / e[i]) * (a[i] / e[i]);
    sw += w;
    swy += w * (std::log(a[i]) - 0.5 * std::log(x[i]));
  }
  const auto h = fit_power_law_fixed(x, a, e, 0.5);
  EXPECT_NEAR(h.lnC, swy / sw, 1e-12);
  EXPECT_NEAR(h.C_err, h.err_scale * std::exp(swy / sw) / std::sqrt(sw), 1e-12);
}

// Over many draws with Gaussian noise of the quoted size the true value lies within one quoted
// standard error (the fit's error over its Birge ratio) 68.3% of the time; 400 draws give a
// binomial spread of 2.3%, so [0.62, 0.74] is +-2.7 sigma. The mean chi^2/dof is 1 within 3.5
// sigma (sqrt(2 / dof / 400) each). With errors quoted `under` times too small, the quoted
// errors cover far less, and the Birge-scaled ones as a Student t with dof = 4 (6 diameters, two
// parameters): P(|t_4| < 1) = 0.626, so [0.55, 0.70] is +-3 binomial sigma.
struct Coverage {
  double beta = 0, lnC_free = 0, lnC_half = 0, omega_mean = 0, chi2_dof = 0;
  double beta_scaled = 0;  // within the Birge-scaled error
};

Coverage run_coverage(bool relative_noise_in_linear_space, std::uint64_t seed, double under = 1) {
  test_support::Rng rng(seed);
  const int draws = 400;
  const double C = 0.3, beta = 0.5;
  Coverage hits;
  for (int k = 0; k < draws; ++k) {
    std::vector<double> a, e, w, we;
    for (std::size_t i = 0; i < kD.size(); ++i) {
      const double s = 0.03 + 0.02 * static_cast<double>(i);  // 3% .. 13%
      const double truth = C * std::pow(kD[i], beta);
      if (relative_noise_in_linear_space) {
        a.push_back(truth * (1 + s * rng.normal()));
        e.push_back(s * a.back());  // the error quoted from the measured value, as in practice
      } else {
        a.push_back(truth * std::exp(s * rng.normal()));
        e.push_back(s * a.back() / under);
      }
      w.push_back(1.1 + 0.05 * rng.normal());
      we.push_back(0.05);
    }
    const auto f = fit_power_law(kD, a, e);
    const auto h = fit_power_law_fixed(kD, a, e, 0.5);
    const auto m = weighted_mean(w, we);
    hits.beta += std::abs(f.beta - beta) <= f.beta_err / f.err_scale;
    hits.beta_scaled += std::abs(f.beta - beta) <= f.beta_err;
    hits.lnC_free += std::abs(f.lnC - std::log(C)) <= f.lnC_err / f.err_scale;
    hits.lnC_half += std::abs(h.lnC - std::log(C)) <= h.lnC_err / h.err_scale;
    hits.omega_mean += std::abs(m.value - 1.1) <= m.err / m.err_scale;
    hits.chi2_dof += f.chi2_dof;
  }
  hits.beta /= draws;
  hits.beta_scaled /= draws;
  hits.lnC_free /= draws;
  hits.lnC_half /= draws;
  hits.omega_mean /= draws;
  hits.chi2_dof /= draws;
  return hits;
}

TEST(PowerLawFit, ErrorBarsAreHonestLogNormalNoise) {
  const auto c = run_coverage(false, 2024);
  std::printf(
      "[ measured ] log-space noise: beta %.3f, lnC %.3f, lnC(1/2) %.3f, mean %.3f, "
      "<chi2/dof> %.3f\n",
      c.beta, c.lnC_free, c.lnC_half, c.omega_mean, c.chi2_dof);
  EXPECT_GE(c.beta, 0.62);
  EXPECT_LE(c.beta, 0.74);
  EXPECT_GE(c.lnC_free, 0.62);
  EXPECT_LE(c.lnC_free, 0.74);
  EXPECT_GE(c.lnC_half, 0.62);
  EXPECT_LE(c.lnC_half, 0.74);
  EXPECT_GE(c.omega_mean, 0.62);
  EXPECT_LE(c.omega_mean, 0.74);
  EXPECT_NEAR(c.chi2_dof, 1.0, 0.125);
}

TEST(PowerLawFit, BirgeScaledErrorsCoverUnderQuotedNoise) {
  // Errors quoted 3 times too small: chi2/dof ~ 9, the quoted errors cover ~26 %.
  const auto c = run_coverage(false, 4242, 3);
  std::printf("[ measured ] under-quoted errors: quoted %.3f, Birge-scaled %.3f, <chi2/dof> %.2f\n",
              c.beta, c.beta_scaled, c.chi2_dof);
  EXPECT_LT(c.beta, 0.40);
  EXPECT_GE(c.beta_scaled, 0.55);
  EXPECT_LE(c.beta_scaled, 0.70);
}

TEST(PowerLawFit, ErrorBarsAreHonestLinearNoise) {
  // Relative Gaussian noise on a itself (3-13%), errors quoted from the noisy values: the
  // first-order log propagation still gives honest error bars at this size.
  const auto c = run_coverage(true, 77);
  std::printf("[ measured ] linear-space noise: beta %.3f, lnC %.3f, <chi2/dof> %.3f\n", c.beta,
              c.lnC_free, c.chi2_dof);
  EXPECT_GE(c.beta, 0.62);
  EXPECT_LE(c.beta, 0.74);
  EXPECT_NEAR(c.chi2_dof, 1.0, 0.15);
}

TEST(PowerLawFit, WeightedMeanClosedForm) {
  const std::vector<double> y = {1.0, 1.2, 0.9}, e = {0.1, 0.2, 0.1};
  const auto m = weighted_mean(y, e);
  const double sw = 100 + 25 + 100;
  EXPECT_NEAR(m.value, (100 * 1.0 + 25 * 1.2 + 100 * 0.9) / sw, 1e-14);
  const double chi2 = std::pow((1.0 - m.value) / 0.1, 2) + std::pow((1.2 - m.value) / 0.2, 2) +
                      std::pow((0.9 - m.value) / 0.1, 2);
  EXPECT_NEAR(m.chi2, chi2, 1e-12);
  EXPECT_EQ(m.dof, 2);
  EXPECT_NEAR(m.err, std::max(1.0, std::sqrt(chi2 / 2)) / std::sqrt(sw), 1e-14);
}

// The errors' degrees of freedom: Welch-Satterthwaite of the points' errors while the Birge
// ratio is 1, n - p once it scales them.
TEST(PowerLawFit, ErrorDofFromThePointsOrTheScatter) {
  // Two points, each error of 3 dof: beta = (y_2 - y_1) / (u_2 - u_1) takes equal parts of the
  // two errors when they are equal, so (2 e^2)^2 / (2 e^4 / 3) = 6.
  const std::vector<double> x = {1, 0.5}, a = {1, 0.7}, e2 = {0.1, 0.07}, dof3 = {3, 3};
  const auto two = fit_power_law(x, a, e2, dof3);
  EXPECT_NEAR(two.beta_err_dof, 6, 1e-9);
  // No dofs given: every error known exactly, so the combination's too.
  EXPECT_TRUE(std::isinf(fit_power_law(x, a, e2).beta_err_dof));
  // A weighted mean of n values of equal errors with nu dof each has n nu.
  const std::vector<double> y = {1.0, 1.01, 0.99, 1.0}, ye = {0.1, 0.1, 0.1, 0.1};
  const std::vector<double> nu = {2, 2, 2, 2};
  const auto m = weighted_mean(y, ye, nu);
  EXPECT_EQ(m.err_scale, 1.0);
  EXPECT_NEAR(m.err_dof, 8, 1e-9);
  // One value far more precise than the rest: the mean's error is nearly its own, and so are
  // the dof.
  const auto p = weighted_mean(std::vector<double>{1.0, 1.0}, std::vector<double>{0.01, 1.0},
                               std::vector<double>{2, 50});
  EXPECT_NEAR(p.err_dof, 2, 0.01);
  // Scatter beyond the errors: the Birge ratio sets the error, with n - p dof.
  const std::vector<double> ys = {1.0, 2.0, 0.5, 1.5};
  const auto b = weighted_mean(ys, ye, nu);
  EXPECT_GT(b.err_scale, 1);
  EXPECT_EQ(b.err_dof, 3);
  std::vector<double> a6, e6, d6(kD.size(), 2);
  for (std::size_t i = 0; i < kD.size(); ++i) {
    a6.push_back(0.3 * std::pow(kD[i], 0.5) * (i % 2 ? 1.3 : 0.75));
    e6.push_back(0.01 * a6.back());
  }
  const auto f = fit_power_law(kD, a6, e6, d6);
  EXPECT_GT(f.err_scale, 1);
  EXPECT_EQ(f.beta_err_dof, 4);
  EXPECT_EQ(f.lnC_err_dof, 4);
  const auto h = fit_power_law_fixed(kD, a6, e6, 0.5, d6);
  EXPECT_EQ(h.lnC_err_dof, 5);
  EXPECT_TRUE(std::isnan(h.beta_err_dof));
  EXPECT_THROW(fit_power_law(x, a, e2, std::vector<double>{3}), std::invalid_argument);
  EXPECT_THROW(fit_power_law(x, a, e2, std::vector<double>{3, 0.5}), std::invalid_argument);
}

// Points whose errors are standard errors over R seeds (R - 1 dof each), fitted over 6
// diameters: how often beta +- t95(dof) beta_err holds the truth, with the errors' dof
// (beta_err_dof) and with n - p.
struct IntervalCoverage {
  double ws = 0, np = 0, mean_dof = 0;
};

IntervalCoverage interval_coverage(int seeds, std::uint64_t seed) {
  constexpr int draws = 2000;
  test_support::Rng rng(seed);
  const double C = 0.3, beta = 0.5;
  IntervalCoverage c;
  for (int k = 0; k < draws; ++k) {
    std::vector<double> a, e, dof;
    for (std::size_t i = 0; i < kD.size(); ++i) {
      const double truth = C * std::pow(kD[i], beta), s = 0.05 * truth * std::sqrt(seeds);
      std::vector<double> v;
      for (int j = 0; j < seeds; ++j) v.push_back(truth + s * rng.normal());
      const auto m = analysis::mean_over_replicas(v);
      a.push_back(m.value);
      e.push_back(m.err);
      dof.push_back(seeds - 1);
    }
    const auto f = fit_power_law(kD, a, e, dof);
    const double miss = std::abs(f.beta - beta);
    c.ws += miss <= analysis::student_t95(f.beta_err_dof) * f.beta_err ? 1.0 / draws : 0;
    c.np += miss <= analysis::student_t95(f.dof) * f.beta_err ? 1.0 / draws : 0;
    c.mean_dof += f.beta_err_dof / draws;
  }
  std::printf(
      "[ measured ] %d seeds per point, 95 %% intervals over %d draws: with the errors' "
      "dof (mean %.2f) %.4f, with t95(n - p) %.4f\n",
      seeds, draws, c.mean_dof, c.ws, c.np);
  return c;
}

// With 5 and 10 seeds per point the errors' dof give intervals of their level (2000 draws: a
// binomial spread of 0.5 %, [0.935, 0.965] is +-3 sigma), where t95(n - p) = t95(4) = 2.78 on
// top of errors the Birge ratio did not inflate over-covers (the double penalty). With 3 seeds
// both fall short (about 0.90 and 0.92): the errors of 2 dof are also the fit's weights, and a
// point whose error came out small by chance weighs too much, which no dof of the final error
// repairs (a fit of the per-seed values with a pooled variance would).
TEST(PowerLawFit, ErrorDofGiveIntervalsOfTheirLevel) {
  for (const int seeds : {5, 10}) {
    const auto c = interval_coverage(seeds, 600 + static_cast<std::uint64_t>(seeds));
    EXPECT_GE(c.ws, 0.935) << seeds << " seeds";
    EXPECT_LE(c.ws, 0.965) << seeds << " seeds";
    if (seeds == 10) {
      EXPECT_GT(c.np, 0.975);
    }
  }
  const auto three = interval_coverage(3, 603);
  EXPECT_GT(three.ws, 0.88);
  EXPECT_LT(three.ws, 0.935);
}

TEST(PowerLawFit, RejectsBadInput) {
  const std::vector<double> x = {1, 0.5}, a = {1, 0.7}, e = {0.1, 0.1};
  EXPECT_THROW(
      fit_power_law(std::vector<double>{1}, std::vector<double>{1}, std::vector<double>{0.1}),
      std::invalid_argument);
  EXPECT_THROW(fit_power_law(std::vector<double>{1, 1}, a, e), std::invalid_argument);
  EXPECT_THROW(fit_power_law(x, a, std::vector<double>{0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(fit_power_law(x, std::vector<double>{1, -0.7}, e), std::invalid_argument);
  EXPECT_THROW(fit_power_law(std::vector<double>{1, NAN}, a, e), std::invalid_argument);
  EXPECT_THROW(fit_power_law_fixed(x, a, std::vector<double>{0.1}, 0.5), std::invalid_argument);
  EXPECT_THROW(weighted_mean(std::vector<double>{}, std::vector<double>{}), std::invalid_argument);
  // Two points: an exact line, no degrees of freedom left.
  const auto f = fit_power_law(x, a, e);
  EXPECT_EQ(f.dof, 0);
  EXPECT_TRUE(std::isnan(f.chi2_dof));
}

}  // namespace
