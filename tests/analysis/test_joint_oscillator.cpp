// The joint oscillator fit of one S_d's seeds (analysis/joint_oscillator.h) on series with a
// known answer: several seeds of one two-component process (a damped oscillator, a slow low-Q
// resonance, an Ornstein-Uhlenbeck background and a white floor, each simulated exactly by
// tests/analysis/oscillator_series.h), the parameters recovered and their errors' coverage over
// many realisations; the library's own simulator (the bootstrap's) against the exact expected
// periodogram; the likelihood-ratio test's size under one resonance and its power with two; bad
// input.
#include "analysis/joint_oscillator.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/oscillator.h"
#include "analysis/spectrum.h"
#include "analysis/statistics.h"
#include "analysis/whittle.h"
#include "oscillator_series.h"
#include "test_rng.h"

namespace {

constexpr double pi = std::numbers::pi;
using test_support::Truth;

// The process of one S_d: the oscillation, the slow resonance (res.s = 0: none), the OU
// background and the floor, sampled every osc.dt over osc.T.
struct Process {
  Truth osc, res;
  double nu = 0.05, s_ou = 0.3, s_floor = 0.05;
};

std::vector<double> draw(const Process& p, test_support::Rng& rng) {
  auto x = test_support::oscillator_series(p.osc, rng);
  if (p.res.s > 0) {
    const auto r = test_support::oscillator_series(p.res, rng);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += r[i];
  }
  const auto u = test_support::ou_series(p.nu, p.s_ou, p.osc.dt, x.size(), rng);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 3 + u[i] + p.s_floor * rng.normal();
  return x;
}

// Seeds of one process, and the views the fit takes.
struct Seeds {
  std::vector<std::vector<double>> x;
  std::vector<analysis::SeriesView> views(double dt) const {
    std::vector<analysis::SeriesView> v;
    for (const auto& s : x) v.push_back({s, dt});
    return v;
  }
};

Seeds seeds(const Process& p, int count, test_support::Rng& rng) {
  Seeds s;
  for (int i = 0; i < count; ++i) s.x.push_back(draw(p, rng));
  return s;
}

// The part of a term's variance its window shows (the expected sample variance about the
// window's mean over n samples), by the direct sum over the autocovariance: the oracle for the
// fit's s_osc and s_res.
double window_std(double var, double omega, double gamma, double dt, std::size_t n) {
  const analysis::OscillatorModel m{omega, gamma, 1, 0, 1, 0};
  double s = 1;
  for (std::size_t tau = 1; tau < n; ++tau)
    s += 2 * (1 - static_cast<double>(tau) / static_cast<double>(n)) *
         analysis::model_autocovariance(m, static_cast<double>(tau) * dt, false);
  return std::sqrt(var * (1 - s / static_cast<double>(n)));
}

// The study's slow band: a resonance at a quarter of omega_0, Q_s = 2, of 0.8 of the
// oscillation's amplitude, over 3 seeds of 410 time units.
Process two_band(double T = 409.6) {
  return {{1.0, 0.3, 1.0, 0.1, T}, {0.25, 0.125, 0.8, 0.1, T}};
}

analysis::JointOptions options(bool second, int grid = 3) {
  analysis::JointOptions o;
  o.omega_max = 3;
  o.second_resonance = second;
  o.grid_starts = grid;
  return o;
}

// A small bootstrap (B replicates, the sequential stop at 2 exceedances) for the test's tests.
analysis::ResonanceTestOptions test_options(int replicates, double alpha, std::uint64_t seed) {
  analysis::ResonanceTestOptions t;
  t.replicates = replicates;
  t.exceedances = 2;
  t.alpha = alpha;
  t.seed = seed;
  return t;
}

// A start as from a pilot Welch peak that sits between the two bands.
constexpr analysis::JointStart kStart{0.6, 0.3};

TEST(JointOscillator, SimulatorHasTheModelsExpectedPeriodogram) {
  // The bootstrap's series: the periodogram averaged over many draws is the exact expectation,
  // bin block by bin block, for every term and for a critically damped resonance. Each block's
  // mean ratio I / E is compared with 1 in units of its standard error over the draws (the
  // draws' scatter), every block within 3.5 of them (at most 16 x 4.7e-4 = 0.7 % for a correct
  // simulator). No chi^2 over the blocks: over a window this short the slow terms' end leak
  // gives every bin above them a common factor per draw, and the blocks move together.
  const double dt = 0.2;
  const std::size_t n = 512;
  analysis::JointModel m;
  m.base = {1.0, 0.3, 1.0, 0.2, 0.05, 0.01};
  m.var_res = 0.5;
  m.omega_s = 0.25;
  m.gamma_s = 0.2;
  analysis::JointModel critical;
  critical.base = {0.8, 1.6, 1.0, 0, 0.05, 0.001};
  constexpr std::size_t block = 8;
  for (const auto& model : {m, critical}) {
    constexpr int draws = 400;
    core::Rng rng(5, core::RngStream::test);
    std::vector<std::vector<double>> ratios;  // [block][draw]
    for (int d = 0; d < draws; ++d) {
      const auto x = analysis::simulate_joint_model(model, dt, n, rng);
      const auto s = analysis::whittle::prepare_series(x, dt, 0, "simulated");
      ratios.resize(s.I.size() / block);
      for (std::size_t b = 0; b < ratios.size(); ++b) {
        double r = 0;
        for (std::size_t i = b * block; i < (b + 1) * block; ++i)
          r += s.I[i] / analysis::expected_periodogram(model, dt, n, s.k[i]) / block;
        ratios[b].push_back(r);
      }
    }
    double worst = 0;
    for (const auto& r : ratios) {
      const auto e = analysis::mean_over_replicas(r);
      worst = std::max(worst, std::abs(e.value - 1) / e.err);
    }
    std::printf("[ measured ] simulated periodogram over %d draws: %zu blocks, largest |z| %.2f\n",
                draws, ratios.size(), worst);
    EXPECT_LT(worst, 3.5);
  }
}

TEST(JointOscillator, OneSeriesOneResonanceIsTheOscillatorFit) {
  // The joint fit of a single series without the second resonance is oscillator.h's fit: one
  // likelihood, one optimiser, the same starts and bounds.
  test_support::Rng rng(21);
  Process p = two_band();
  p.res.s = 0;
  const auto x = draw(p, rng);
  analysis::OscillatorOptions o;
  o.omega_max = 3;
  o.grid_starts = 3;
  const auto a = analysis::fit_oscillator(x, p.osc.dt, {kStart.omega_0, kStart.gamma}, o);
  const std::vector<analysis::SeriesView> one{{x, p.osc.dt}};
  const auto b = analysis::fit_joint_oscillator(one, kStart, options(false));
  EXPECT_TRUE(a.converged && b.converged) << a.reason << " / " << b.reason;
  // one maximum, to the optimiser's tolerance (a Newton decrement of 1e-8: 1e-4 of an error)
  EXPECT_NEAR(b.omega_0, a.omega_0, 1e-3 * a.omega_0_err);
  EXPECT_NEAR(b.gamma, a.gamma, 1e-3 * a.gamma_err);
  EXPECT_NEAR(b.s_osc, a.s_osc, 1e-3 * a.s_osc_err);
  EXPECT_NEAR(b.s_slow, a.s_slow, 1e-3 * a.s_slow_err);
  EXPECT_NEAR(b.omega_0_err, a.omega_0_err, 1e-3 * a.omega_0_err);
  EXPECT_NEAR(b.log_likelihood, a.log_likelihood, 1e-6);
  EXPECT_EQ(b.free_parameters, a.free_parameters);
  EXPECT_TRUE(std::isnan(b.omega_s));
}

TEST(JointOscillator, RecoversATwoComponentProcess) {
  const Process p = two_band();
  test_support::Rng rng(31);
  const auto s = seeds(p, 4, rng);
  analysis::ResonanceTestOptions t;
  t.replicates = 0;
  const auto r = analysis::test_second_resonance(s.views(p.osc.dt), kStart, options(true), t);
  const auto& f = r.two;
  const double s_osc = window_std(1, 1.0, 0.3, p.osc.dt, p.osc.n());
  const double s_res = window_std(0.64, 0.25, 0.125, p.osc.dt, p.osc.n());
  std::printf(
      "[ measured ] 4 seeds: omega_0 %.4f +- %.4f, gamma %.4f +- %.4f, s_osc %.4f +- %.4f (true "
      "%.4f), omega_s %.4f +- %.4f, Q_s %.3f +- %.3f, s_res %.4f +- %.4f (true %.4f), s_ou %.4f, "
      "chi2/dof %.3f (one resonance: %.3f), T = %.1f\n",
      f.omega_0, f.omega_0_err, f.gamma, f.gamma_err, f.s_osc, f.s_osc_err, s_osc, f.omega_s,
      f.omega_s_err, f.Q_s, f.Q_s_err, f.s_res, f.s_res_err, s_res, f.s_ou, f.chi2_dof,
      r.one.chi2_dof, r.statistic);
  EXPECT_TRUE(f.converged) << f.reason;
  EXPECT_FALSE(f.at_bound) << f.reason;
  EXPECT_NEAR(f.omega_0, 1.0, 3 * f.omega_0_err);
  EXPECT_NEAR(f.gamma, 0.3, 3 * f.gamma_err);
  EXPECT_NEAR(f.s_osc, s_osc, 3 * f.s_osc_err);
  EXPECT_NEAR(f.omega_s, 0.25, 3 * f.omega_s_err);
  EXPECT_NEAR(f.Q_s, 2.0, 3 * f.Q_s_err);
  EXPECT_NEAR(f.s_res, s_res, 3 * f.s_res_err);
  EXPECT_NEAR(f.s_slow * f.s_slow, f.s_ou * f.s_ou + f.s_res * f.s_res, 1e-12);
  // a_0's parts add up to the seeds' mean sample variance
  double v = 0;
  for (const auto& x : s.x) v += analysis::whittle::prepare_series(x, p.osc.dt, 0, "").V / 4;
  EXPECT_NEAR((f.s_osc * f.s_osc + f.s_slow * f.s_slow + f.s_floor * f.s_floor) / v, 1, 0.05);
  // one resonance cannot describe two bands: a large statistic and a poor fit of the blocks
  EXPECT_GT(r.statistic, 30);
  EXPECT_GT(r.one.chi2_dof, 1.5);
  EXPECT_LT(f.chi2_dof, 1.5);
  EXPECT_EQ(f.series, 4u);
  EXPECT_EQ(f.free_parameters, 9u);
}

// Short windows with a slow band stronger than the oscillation (s_res = 1.5 s_osc, as at d = 1/2
// and 1/4 of the study): each seed's single resonance (fitted the stage's way, started from a
// Welch peak) is pulled towards the slow band, so that their mean is biased low by many of its
// errors, while the joint fit with the second resonance stays within its own. 10 realisations
// of 5 seeds.
TEST(JointOscillator, PerSeedFitsArePulledJointFitIsNot) {
  const Process p{{1.0, 0.6, 1.0, 0.05, 100}, {0.2, 0.13, 1.5, 0.05, 100}, 0.02, 0.2, 0.02};
  constexpr int realisations = 10, per = 5;
  std::vector<double> single, joint;
  int within = 0;
  test_support::Rng rng(41);
  for (int i = 0; i < realisations; ++i) {
    const auto s = seeds(p, per, rng);
    for (const auto& x : s.x) {
      const auto M = static_cast<std::size_t>(std::llround(50 / p.osc.dt));
      const auto spec = analysis::welch_psd(x, p.osc.dt, M);
      const auto peak = analysis::find_peak(spec, 2 * pi / 50, 3);
      analysis::OscillatorOptions o;
      o.omega_max = 3;
      const auto f =
          analysis::fit_oscillator(x, p.osc.dt, analysis::start_from_peak(spec, peak), o);
      if (f.converged) single.push_back(f.omega_0);
    }
    const auto f = analysis::fit_joint_oscillator(s.views(p.osc.dt), kStart, options(true, 5));
    EXPECT_TRUE(f.converged) << f.reason;
    joint.push_back(f.omega_0);
    within += std::abs(f.omega_0 - 1) <= 2 * f.omega_0_err ? 1 : 0;
  }
  const auto single_mean = analysis::mean_over_replicas(single);
  const auto joint_mean = analysis::mean_over_replicas(joint);
  std::printf(
      "[ measured ] omega_0 (truth 1): per-seed fits %.4f +- %.4f (%zu converged, scatter %.3f), "
      "joint fits %.4f +- %.4f (scatter %.3f, %d of %d within 2 of their errors)\n",
      single_mean.value, single_mean.err, single.size(),
      single_mean.err * std::sqrt(static_cast<double>(single.size())), joint_mean.value,
      joint_mean.err, joint_mean.err * std::sqrt(static_cast<double>(realisations)), within,
      realisations);
  EXPECT_LT(single_mean.value, 1 - 3 * single_mean.err) << "the case should bias per-seed fits";
  // The joint fit is not free of bias over windows this short (the slow band's window-end leak,
  // oscillator.h), but it is a fraction of its errors and of the per-seed fits' bias.
  EXPECT_GE(within, realisations - 1);
  EXPECT_LT(std::abs(joint_mean.value - 1), 0.5 * std::abs(single_mean.value - 1));
}

// The fraction of realisations whose 1-sigma interval holds the truth: 68.27 % within 3 binomial
// standard deviations (for 150 realisations 85 .. 120).
TEST(JointOscillator, OneSigmaErrorsCoverTheTruth) {
  const Process p = two_band();
  constexpr int draws = 150;
  const double s_osc = window_std(1, 1.0, 0.3, p.osc.dt, p.osc.n());
  const double s_res = window_std(0.64, 0.25, 0.125, p.osc.dt, p.osc.n());
  struct Count {
    const char* name;
    double truth;
    int in = 0;
    double pull = 0;
  };
  Count c[] = {{"omega_0", 1.0},  {"gamma", 0.3}, {"s_osc", s_osc},
               {"omega_s", 0.25}, {"Q_s", 2.0},   {"s_res", s_res}};
  int converged = 0;
  test_support::Rng rng(2025);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < draws; ++i) {
    const auto s = seeds(p, 3, rng);
    const auto f = analysis::fit_joint_oscillator(s.views(p.osc.dt), kStart, options(true));
    converged += f.converged && !f.at_bound ? 1 : 0;
    const double v[] = {f.omega_0, f.gamma, f.s_osc, f.omega_s, f.Q_s, f.s_res};
    const double e[] = {f.omega_0_err, f.gamma_err, f.s_osc_err,
                        f.omega_s_err, f.Q_s_err,   f.s_res_err};
    for (int k = 0; k < 6; ++k) {
      // Q_s is fitted as ln Q_s (its error is Q_s sigma(ln Q_s)): the interval that covers is
      // ln Q_s +- err / Q_s
      const double d = k == 4 ? std::log(v[k] / c[k].truth) * v[k] : v[k] - c[k].truth;
      c[k].in += std::abs(d) <= e[k] ? 1 : 0;
      c[k].pull += d / e[k] / draws;
    }
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[ measured ] coverage of 1 sigma over %d realisations of 3 seeds (expected 102.4 "
      "+- 5.7):",
      draws);
  for (const auto& k : c) std::printf(" %s %d (pull %.3f)", k.name, k.in, k.pull);
  std::printf("; %d converged; %.2f s\n", converged, secs);
  const double q = 0.6827, mu = q * draws, sd = std::sqrt(draws * q * (1 - q));
  for (const auto& k : c) {
    EXPECT_GE(k.in, mu - 3 * sd) << k.name;
    // Q_s's errors are conservative over windows of 400 time units (about 80 % coverage: the
    // likelihood is not yet quadratic in ln Q_s; 101 of 150 over 800 time units)
    if (std::string(k.name) != "Q_s") {
      EXPECT_LE(k.in, mu + 3 * sd) << k.name;
    }
    // no bias beyond a third of an error bar (the mean pull of 150 scatters by 0.08)
    EXPECT_LT(std::abs(k.pull), 0.33) << k.name;
  }
  EXPECT_EQ(converged, draws);
}

// Under the null (one resonance, the slow band an OU background only) the test rejects at its
// size. alpha = 0.25 with B = 7 replicates ((B + 1) alpha = 2: rejected when at most one
// replicate reaches T), so that 80 realisations resolve it: 20 expected, 8 .. 32 allowed (3
// binomial standard deviations). The chi-bar-squared reference (1/2 chi2_0 + 1/2 chi2_1, 5 %
// point 2.71) would reject far more often than 5 %: omega_s and gamma_s are not identified
// under the null.
TEST(JointOscillator, ResonanceTestHoldsItsSizeUnderOneResonance) {
  Process p = two_band(204.8);
  p.res.s = 0;
  constexpr int draws = 80;
  int rejected = 0, over_chibar = 0, replicates = 0;
  test_support::Rng rng(77);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < draws; ++i) {
    const auto s = seeds(p, 2, rng);
    const auto t = test_options(7, 0.25, 1000 + static_cast<std::uint64_t>(i));
    const auto r = analysis::test_second_resonance(s.views(p.osc.dt), kStart, options(false), t);
    rejected += r.second_resonance ? 1 : 0;
    over_chibar += r.statistic > 2.706 ? 1 : 0;
    replicates += r.replicates;
    EXPECT_EQ(&r.kept(), r.second_resonance ? &r.two : &r.one);
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[ measured ] one resonance: %d of %d rejected at alpha 0.25 (20 expected), %d "
      "beyond the chi-bar-squared 5 %% point; %d replicates, %.2f s\n",
      rejected, draws, over_chibar, replicates, secs);
  const double mu = 0.25 * draws, sd = std::sqrt(draws * 0.25 * 0.75);
  EXPECT_GE(rejected, mu - 3 * sd);
  EXPECT_LE(rejected, mu + 3 * sd);
  EXPECT_GT(over_chibar, 0.05 * draws + 3 * std::sqrt(draws * 0.05 * 0.95));
}

// With the study's slow band the test keeps the second resonance (p = 1 / (B + 1) = 0.1 when no
// replicate reaches T) in every realisation, and the kept fit holds the truth.
TEST(JointOscillator, ResonanceTestFindsTheSecondResonance) {
  Process p = two_band(204.8);
  p.res.s = 0.6;
  constexpr int draws = 10;
  int kept = 0;
  test_support::Rng rng(88);
  for (int i = 0; i < draws; ++i) {
    const auto s = seeds(p, 2, rng);
    const auto t = test_options(9, 0.1, 1);
    const auto r = analysis::test_second_resonance(s.views(p.osc.dt), kStart, options(false), t);
    kept += r.second_resonance ? 1 : 0;
    const auto& f = r.kept();
    if (i < 3)
      std::printf(
          "[ measured ] T = %.1f, p = %.3f (%s); omega_0 %.4f +- %.4f, omega_s %.4f +- "
          "%.4f\n",
          r.statistic, r.p_value, r.reference.c_str(), f.omega_0, f.omega_0_err, f.omega_s,
          f.omega_s_err);
    if (r.second_resonance) {
      EXPECT_NEAR(f.omega_s, 0.25, 4 * f.omega_s_err);
      EXPECT_NEAR(f.omega_0, 1.0, 4 * f.omega_0_err);
    }
  }
  std::printf("[ measured ] second resonance kept in %d of %d\n", kept, draws);
  EXPECT_GE(kept, draws - 1);
}

std::string message_of(const std::vector<analysis::SeriesView>& v,
                       const analysis::JointStart& s = kStart, double omega_max = 3) {
  auto o = options(false);
  o.omega_max = omega_max;
  try {
    analysis::fit_joint_oscillator(v, s, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(JointOscillator, RejectsBadInput) {
  test_support::Rng rng(3);
  std::vector<double> a(4000), b(4000), few(50);
  for (auto& x : a) x = rng.normal();
  for (auto& x : b) x = rng.normal();
  for (auto& x : few) x = rng.normal();
  const auto has = [](const std::string& m, const std::string& what) {
    return m.find(what) != std::string::npos;
  };
  EXPECT_TRUE(has(message_of({}), "no series")) << message_of({});
  const auto dt = message_of({{a, 0.05}, {b, 0.02}});
  EXPECT_TRUE(has(dt, "series 2 is sampled every dt = 0.02, series 1 every 0.05")) << dt;
  const auto short_one = message_of({{a, 0.05}, {few, 0.05}});
  EXPECT_TRUE(has(short_one, "series 2: 50 samples; need at least 64")) << short_one;
  const auto narrow = message_of({{a, 0.05}, {b, 0.05}}, kStart, 0.2);
  EXPECT_TRUE(has(narrow, "need at least 16")) << narrow;
  auto nan = b;
  nan[9] = std::nan("");
  EXPECT_TRUE(has(message_of({{a, 0.05}, {nan, 0.05}}), "series 2: sample 9 is nan"));
  EXPECT_TRUE(has(message_of({{a, 0.05}}, {0, 0.3}), "starting values"));
  EXPECT_TRUE(has(message_of({{a, 0}}), "dt = 0"));
  analysis::ResonanceTestOptions t;
  t.alpha = 1.5;
  const std::vector<analysis::SeriesView> v{{a, 0.05}};
  EXPECT_THROW(analysis::test_second_resonance(v, kStart, options(false), t),
               std::invalid_argument);
}

}  // namespace
