// Power-law fits (analysis/powerlaw_fit.h): exact recovery, the closed-form weighted
// straight line as an oracle, and honest error bars over many noisy draws.
#include "analysis/powerlaw_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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
