// Welch spectra and spectral peaks (analysis/spectrum.h) against closed forms: a pure tone in
// white noise, an AR(2) process (a sampled damped driven oscillator) whose spectrum is known
// exactly, and Parseval's identity.
#include "analysis/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "test_rng.h"

namespace {

using analysis::find_peak;
using analysis::welch_psd;
constexpr double pi = std::numbers::pi;

std::vector<double> tone_plus_noise(std::size_t n, double dt, double amp, double omega,
                                    double phase, double sigma, std::uint64_t seed) {
  test_support::Rng rng(seed);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = 3.0 + amp * std::sin(omega * static_cast<double>(i) * dt + phase) + sigma * rng.normal();
  return x;
}

// ---- A tone in white noise: the peak sits within a tenth of a bin of the tone -------------

TEST(Spectrum, ToneFrequencyWithinATenthOfABin) {
  // The production sampling: dt = 0.01, 100-time-unit segments, a 500-time-unit window.
  const double dt = 0.01;
  const std::size_t M = 10000, n = 50000;
  const double d_omega = 2 * pi / (static_cast<double>(M) * dt);
  double worst = 0;
  for (double frac : {0.0, 0.13, 0.25, 0.37, 0.5, 0.71, 0.9}) {
    const double omega = (16 + frac) * d_omega;  // about 1.0, the LFO's order of magnitude
    const auto x = tone_plus_noise(n, dt, 0.05, omega, 0.3, 0.05, 7);
    const auto s = welch_psd(x, dt, M);
    ASSERT_EQ(s.segments, 9u);
    ASSERT_DOUBLE_EQ(s.d_omega, d_omega);
    const auto p = find_peak(s, 2 * pi / 100, 15.0);
    EXPECT_TRUE(p.resolved);
    EXPECT_TRUE(p.interpolated);
    const double err_bins = std::abs(p.omega0 - omega) / d_omega;
    worst = std::max(worst, err_bins);
    EXPECT_LT(err_bins, 0.1) << "tone at bin 16 + " << frac;
    // A pure tone's measured width is the Hann main lobe: FWHM 1.44 bins (1.33 to 1.5 across
    // sub-bin offsets for three-bin interpolation).
    EXPECT_GT(p.fwhm / d_omega, 1.2);
    EXPECT_LT(p.fwhm / d_omega, 1.7);
  }
  std::printf("[ measured ] tone: worst |omega0 - omega| = %.4f bins\n", worst);
}

TEST(Spectrum, HighestPeakInBandWins) {
  // Two tones; the band decides which one is reported, and the stronger one wins inside it.
  const double dt = 0.01;
  const std::size_t M = 4000, n = 40000;
  const double d_omega = 2 * pi / (static_cast<double>(M) * dt);
  std::vector<double> x(n);
  const double w1 = 20.3 * d_omega, w2 = 60.6 * d_omega;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    x[i] = 0.3 * std::sin(w1 * t) + 1.0 * std::sin(w2 * t);
  }
  const auto s = welch_psd(x, dt, M);
  EXPECT_NEAR(find_peak(s, 0.1, 100).omega0, w2, 0.1 * d_omega);
  EXPECT_NEAR(find_peak(s, 0.1, 40 * d_omega).omega0, w1, 0.1 * d_omega);
}

// ---- AR(2): x_n = a1 x_{n-1} + a2 x_{n-2} + e_n, e_n ~ N(0, sigma^2) ------------------------
// One-sided spectrum in omega (convention of spectrum.h):
//   S(omega) = (sigma^2 dt / pi) / |1 - a1 e^{-i theta} - a2 e^{-2 i theta}|^2, theta = omega dt.
// With p(c) = |.|^2 as a function of c = cos theta,
//   p(c) = 1 + a1^2 + a2^2 + 2 a2 - 2 a1 (1 - a2) c - 4 a2 c^2,
// the peak is at c* = -a1 (1 - a2) / (4 a2) and the half-maximum points solve p(c) = 2 p(c*).
struct Ar2 {
  double a1, a2, dt;
  double p(double c) const {
    return 1 + a1 * a1 + a2 * a2 + 2 * a2 - 2 * a1 * (1 - a2) * c - 4 * a2 * c * c;
  }
  double omega_peak() const { return std::acos(-a1 * (1 - a2) / (4 * a2)) / dt; }
  double fwhm() const {
    // -4 a2 c^2 - 2 a1 (1 - a2) c + (p(0) - 2 p(c*)) = 0
    const double cs = -a1 * (1 - a2) / (4 * a2);
    const double qa = -4 * a2, qb = -2 * a1 * (1 - a2), qc = p(0) - 2 * p(cs);
    const double disc = std::sqrt(qb * qb - 4 * qa * qc);
    const double c1 = (-qb + disc) / (2 * qa), c2 = (-qb - disc) / (2 * qa);
    return std::abs(std::acos(c1) - std::acos(c2)) / dt;
  }
};

Ar2 damped_oscillator(double omega_r, double gamma, double dt) {
  // Poles r e^{+-i theta0} with r = exp(-gamma dt): a sampled oscillator of frequency omega_r and
  // amplitude damping rate gamma, driven by white noise.
  const double r = std::exp(-gamma * dt);
  return {2 * r * std::cos(omega_r * dt), -r * r, dt};
}

std::vector<double> ar2_series(const Ar2& m, std::size_t n, std::uint64_t seed) {
  test_support::Rng rng(seed);
  std::vector<double> x(n);
  double x1 = 0, x2 = 0;
  for (std::size_t i = 0; i < n + 5000; ++i) {  // 5000 samples of burn-in (50 decay times)
    const double v = m.a1 * x1 + m.a2 * x2 + rng.normal();
    x2 = x1;
    x1 = v;
    if (i >= 5000) x[i - 5000] = v;
  }
  return x;
}

TEST(Spectrum, Ar2PeakAndQualityFactor) {
  // omega_r = 1, gamma = 0.05: Q about 10, FWHM about 0.1 = 16 bins of 2 pi / 1000.
  const Ar2 m = damped_oscillator(1.0, 0.05, 0.1);
  const double w_p = m.omega_peak(), fwhm = m.fwhm(), Q = w_p / fwhm;
  const std::size_t M = 10000, n = 2000000;  // K = 399 segments
  const auto x = ar2_series(m, n, 11);
  const auto s = welch_psd(x, m.dt, M);
  const auto p = find_peak(s, 2 * pi / 100, 2.0);
  // Tolerances, from the exact spectrum and the Welch statistics: each bin's estimate has a
  // relative standard deviation of about 1/sqrt(K) = 0.05 (50%-overlapped Hann segments are
  // nearly independent). The upper half of the peak spans ~16 bins; the log-parabola vertex
  // from them scatters by ~0.3 bins = 0.02 FWHM. Each half-maximum crossing moves by
  // (noise at half max) / (slope) ~ 0.5 * 0.05 * FWHM, i.e. ~3.5% on FWHM and Q for both
  // sides; the Hann resolution (1.44 bins on 16) widens the peak by ~1%. Measured over 30
  // seeds: omega_0 - omega_p = -0.008 +- 0.012 FWHM, Q / Q_exact - 1 = -0.023 +- 0.040. Asked:
  // omega_0 within 0.06 FWHM (5 sigma) and Q within 15% (3 sigma).
  EXPECT_TRUE(p.resolved);
  EXPECT_TRUE(p.interpolated);
  EXPECT_NEAR(p.omega0, w_p, 0.06 * fwhm);
  EXPECT_NEAR(p.Q / Q, 1.0, 0.15);
  EXPECT_NEAR(p.fwhm / fwhm, 1.0, 0.15);
  // The level: the exact peak height sigma^2 dt / (pi p(c*)).
  const double peak_exact = m.dt / (pi * m.p(std::cos(w_p * m.dt)));
  EXPECT_NEAR(p.psd_peak / peak_exact, 1.0, 0.1);
  std::printf(
      "[ measured ] AR(2): omega_p = %.5f, found %.5f (%.3f FWHM off); Q = %.3f, found %.3f "
      "(%+.1f%%); peak %.4g vs %.4g\n",
      w_p, p.omega0, (p.omega0 - w_p) / fwhm, Q, p.Q, 100 * (p.Q / Q - 1), p.psd_peak, peak_exact);
}

// ---- Parseval -----------------------------------------------------------------------------

// Direct evaluation of the Hann-weighted mean square, averaged over the Welch segments.
double weighted_mean_square(const std::vector<double>& x, std::size_t M) {
  double xbar = 0;
  for (double v : x) xbar += v;
  xbar /= static_cast<double>(x.size());
  const std::size_t hop = M / 2, K = (x.size() - M) / hop + 1;
  double w2 = 0;
  for (std::size_t n = 0; n < M; ++n) {
    const double w = 0.5 * (1 - std::cos(2 * pi * static_cast<double>(n) / static_cast<double>(M)));
    w2 += w * w;
  }
  double total = 0;
  for (std::size_t k = 0; k < K; ++k) {
    for (std::size_t n = 0; n < M; ++n) {
      const double w =
          0.5 * (1 - std::cos(2 * pi * static_cast<double>(n) / static_cast<double>(M)));
      const double v = x[k * hop + n] - xbar;
      total += w * w * v * v;
    }
  }
  return total / (w2 * static_cast<double>(K));
}

double integral(const analysis::Spectrum& s) {
  double sum = 0;
  for (double v : s.psd) sum += v * s.d_omega;
  return sum;
}

TEST(Spectrum, ParsevalExactForEvenAndOddSegments) {
  for (std::size_t M : {1000u, 777u, 4u, 5u}) {
    const auto x = tone_plus_noise(3 * M + 17, 0.02, 0.4, 3.1, 0.0, 1.0, M);
    const auto s = welch_psd(x, 0.02, M);
    EXPECT_EQ(s.psd.size(), M / 2 + 1);
    EXPECT_NEAR(integral(s) / weighted_mean_square(x, M), 1.0, 1e-12) << "M = " << M;
  }
}

TEST(Spectrum, ParsevalWhiteNoiseIntegratesToVarianceWithFlatLevel) {
  const double dt = 0.01, sigma = 0.7;
  const std::size_t M = 2000, n = 400000;
  const auto x = tone_plus_noise(n, dt, 0.0, 1.0, 0.0, sigma, 3);
  double m = 0, v = 0;
  for (double e : x) m += e;
  m /= static_cast<double>(n);
  for (double e : x) v += (e - m) * (e - m);
  v /= static_cast<double>(n - 1);
  const auto s = welch_psd(x, dt, M);
  // Averaged over 399 segments the weighted mean square matches the variance to ~0.3%.
  EXPECT_NEAR(integral(s) / v, 1.0, 0.01);
  // The one-sided level of white noise in omega: sigma^2 dt / pi.
  double level = 0;
  for (std::size_t k = 10; k + 10 < s.psd.size(); ++k) level += s.psd[k];
  level /= static_cast<double>(s.psd.size() - 20);
  EXPECT_NEAR(level / (sigma * sigma * dt / pi), 1.0, 0.01);
}

TEST(Spectrum, ParsevalAr2) {
  const Ar2 m = damped_oscillator(1.0, 0.05, 0.1);
  const auto x = ar2_series(m, 400000, 5);
  const auto s = welch_psd(x, m.dt, 4000);
  EXPECT_NEAR(integral(s) / weighted_mean_square(x, 4000), 1.0, 1e-12);
  // The process variance (1 - a2) / ((1 + a2) ((1 - a2)^2 - a1^2)) for unit innovations,
  // within its sampling error (correlation time 1/gamma = 200 samples: ~2% here).
  const double var = (1 - m.a2) / ((1 + m.a2) * ((1 - m.a2) * (1 - m.a2) - m.a1 * m.a1));
  EXPECT_NEAR(integral(s) / var, 1.0, 0.08);
}

// ---- Bad input and edge cases ----------------------------------------------------------------

TEST(Spectrum, RejectsShortSeriesNonFiniteAndBadArguments) {
  std::vector<double> x(99, 1.0);
  EXPECT_THROW(welch_psd(x, 0.01, 100), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.01, 3), std::invalid_argument);
  x[50] = std::nan("");
  EXPECT_THROW(welch_psd(x, 0.01, 10), std::invalid_argument);
  x[50] = INFINITY;
  EXPECT_THROW(welch_psd(x, 0.01, 10), std::invalid_argument);
}

TEST(Spectrum, SegmentCountAndBins) {
  const std::vector<double> x(1000, 0.0);
  const auto s = welch_psd(x, 0.5, 100);
  EXPECT_EQ(s.segments, 19u);  // starts 0, 50, ..., 900
  EXPECT_EQ(s.psd.size(), 51u);
  EXPECT_DOUBLE_EQ(s.omega[1], 2 * pi / 50);
  EXPECT_DOUBLE_EQ(s.omega[50], pi / 0.5);  // Nyquist
}

TEST(Spectrum, PeakBandWithoutBinsThrowsAndDcIsNeverThePeak) {
  analysis::Spectrum s;
  s.d_omega = 1;
  s.omega = {0, 1, 2, 3, 4, 5};
  s.psd = {100, 1, 2, 5, 2, 1};
  EXPECT_THROW(find_peak(s, 1.2, 1.8), std::invalid_argument);
  const auto p = find_peak(s, 0.0, 5.0);
  EXPECT_EQ(p.bin, 3u);
  EXPECT_TRUE(p.resolved);
  // Symmetric three-bin peak: the vertex is the bin; half maximum 2.5 crossed at 2 + 0.5/3...
  EXPECT_DOUBLE_EQ(p.omega0, 3.0);
  EXPECT_DOUBLE_EQ(p.psd_peak, 5.0);
  EXPECT_NEAR(p.omega_left, 3 - (5 - 2.5) / (5 - 2), 1e-12);
  EXPECT_NEAR(p.omega_right, 3 + (5 - 2.5) / (5 - 2), 1e-12);
  EXPECT_NEAR(p.Q, 3.0 / (2 * 2.5 / 3), 1e-12);
}

TEST(Spectrum, PeakMustReachTheUpperHalfOfTheBand) {
  analysis::Spectrum s;
  s.d_omega = 1;
  s.omega = {0, 1, 2, 3, 4, 5, 6, 7};
  // Drift in bins 0 and 1 does not hide a peak at bin 4, and it is resolved even though bin 1
  // is higher: bin 1 never counts.
  s.psd = {20, 30, 3, 5, 8, 4, 1, 0.5};
  const auto p = find_peak(s, 0.5, 7.0);
  EXPECT_TRUE(p.resolved);
  EXPECT_EQ(p.bin, 4u);
  // A falling shoulder with a small bump far below its top: not resolved, the top is reported.
  s.psd = {20, 30, 16, 8, 4, 2, 2.5, 1};
  const auto q = find_peak(s, 0.5, 7.0);
  EXPECT_FALSE(q.resolved);
  EXPECT_EQ(q.bin, 2u);
  // The same bump in a band that excludes the shoulder is a resolved peak.
  const auto r = find_peak(s, 5.0, 7.0);
  EXPECT_TRUE(r.resolved);
  EXPECT_EQ(r.bin, 6u);
  // Half of the top is enough.
  s.psd = {20, 30, 10, 8, 4, 2, 5, 1};
  EXPECT_TRUE(find_peak(s, 0.5, 7.0).resolved);
  EXPECT_EQ(find_peak(s, 0.5, 7.0).bin, 6u);
  // A band holding only bin 1.
  EXPECT_EQ(find_peak(s, 0.5, 1.5).bin, 1u);
  EXPECT_FALSE(find_peak(s, 0.5, 1.5).resolved);
}

TEST(Spectrum, MonotonicSpectrumHasNoLocalMaximum) {
  analysis::Spectrum s;
  s.d_omega = 1;
  s.omega = {0, 1, 2, 3, 4, 5, 6};
  s.psd = {64, 32, 16, 8, 4, 2, 1};
  const auto p = find_peak(s, 2.0, 5.0);
  EXPECT_FALSE(p.resolved);
  EXPECT_EQ(p.bin, 2u);
  // A Gaussian peak is fitted exactly in ln S.
  s.psd.clear();
  for (double w : s.omega) s.psd.push_back(std::exp(-(w - 3.3) * (w - 3.3) / 2));
  const auto g = find_peak(s, 1.0, 5.0);
  EXPECT_NEAR(g.omega0, 3.3, 1e-12);
  EXPECT_NEAR(g.psd_peak, 1.0, 1e-12);
}

}  // namespace
