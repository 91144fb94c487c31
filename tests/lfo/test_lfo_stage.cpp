// The lfo stage binary (build/bin/lfo) on synthetic RUN.h5 files: a known sinusoid plus white
// noise as z_cm, a noise-driven damped oscillator of known omega_0 and gamma (alone, and beside a
// slow resonance for the joint fit over the seeds), a synthetic family whose a_0 and omega_0
// follow known power laws, and every bad-input case of the stage (exit 2, a message naming the
// problem, nothing written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "core/run_record.h"
#include "files.h"
#include "io/csv.h"
#include "io/h5_file.h"
#include "io/lfo_h5.h"
#include "io/params.h"
#include "io/run_h5.h"
#include "leidenfrost_record.h"
#include "stage_runner.h"
#include "test_rng.h"

namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;

struct Synthetic {
  double d = 1;
  std::uint64_t seed = 1;
  double dt = 0.01, t_eq = 100, t_end = 600;
  double json_dt_ts = 0.01;  // what RUN.json claims (the series may disagree on purpose)
  bool thermal = false;      // the thermal floor (no drive: omega_d = 0) instead of the vibrating
  // z_cm(t); the default: 5 + 0.05 sin(1.03 t + seed) + white noise 0.02
  std::function<double(double, test_support::Rng&)> z;
};

Synthetic syn(double d, std::uint64_t seed) {
  Synthetic s;
  s.d = d;
  s.seed = seed;
  return s;
}

// A RUN.h5 of S_d of the dissipative family (N = 300 / d, l = 5 d, omega = 30 / sqrt(d)).
core::RunRecord make_record(const Synthetic& s) {
  io::RunFile run;
  auto& p = run.params;
  p.scene = core::Scene::leidenfrost;
  const double d = s.d;
  p.system.d = d;
  p.system.N = std::lround(300 / d);
  p.system.r = std::sqrt(1 - 0.19 * d * d);
  p.system.r_wall = p.system.r;
  p.system.t_c = 1e-5 * d;
  p.system.g = 1;
  p.system.l = 5 * d;
  p.system.floor = {0.1 * d, 30 / std::sqrt(d), 0};
  if (s.thermal) p.system.floor = {.kind = core::FloorKind::thermal, .T = 10};
  p.run.seed = s.seed;
  p.run.t_eq = s.t_eq;
  p.run.t_meas = s.t_end - s.t_eq;
  p.run.dt_ts = s.json_dt_ts;
  run.provenance = {{"family", "dissipative"}};

  core::RunRecord r =
      test_support::leidenfrost_record(d, p.system.l, p.system.N, s.t_eq, s.t_end - s.t_eq);
  r.run_json = io::to_json(run).dump(2);
  r.seed = s.seed;
  r.code_version = "test";
  r.z_top = 60;
  r.profiles.dz = d / 20;  // no profile blocks: lfo reads only the series
  test_support::Rng rng(1000 + s.seed);
  const auto n = static_cast<std::size_t>(std::llround(s.t_end / s.dt)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * s.dt;
    r.series.time.push_back(t);
    r.series.step.push_back(static_cast<std::int64_t>(i) * 100);
    r.series.z_cm.push_back(s.z ? s.z(t, rng)
                                : 5 + 0.05 * std::sin(1.03 * t + static_cast<double>(s.seed)) +
                                      0.02 * rng.normal());
    r.series.kinetic_energy.push_back(1);
    r.series.potential_energy.push_back(1);
    r.series.dissipated_energy.push_back(0);
    r.series.floor_work.push_back(0);
    r.series.floor_z.push_back(0);
  }
  return r;
}

// Sample standard deviation (n - 1) of z_cm over t >= t_eq, two-pass in long double.
double exact_std(const core::RunRecord& r) {
  long double m = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.series.time.size(); ++i)
    if (r.series.time[i] >= r.t_eq) {
      m += r.series.z_cm[i];
      ++n;
    }
  m /= static_cast<long double>(n);
  long double v = 0;
  for (std::size_t i = 0; i < r.series.time.size(); ++i)
    if (r.series.time[i] >= r.t_eq) v += (r.series.z_cm[i] - m) * (r.series.z_cm[i] - m);
  return static_cast<double>(std::sqrt(v / static_cast<long double>(n - 1)));
}

class LfoStage : public ::testing::Test {
 protected:
  std::string write_run(const std::string& name, const Synthetic& s,
                        core::RunRecord* out = nullptr) {
    const auto rec = make_record(s);
    const auto path = (dir_ / name).string();
    io::write_run_h5(path, rec);
    if (out) *out = rec;
    return path;
  }

  // Run build/bin/lfo and build/bin/fit with `args`; return the exit code, stdout and stderr.
  static int lfo(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
    return test_support::run_stage("lfo", args, out, err);
  }
  static int fit(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
    return test_support::run_stage("fit", args, out, err);
  }

  static nlohmann::json last_json(const std::string& out) {
    return nlohmann::json::parse(test_support::last_line(out));
  }

  // The stage must fail with exit 2, name `fragment` (and the file when given) and write nothing.
  // `stage` (lfo or fit) refuses `args` with exit 2, a message holding `fragment` and `file`,
  // and no output.
  void expect_bad(const std::string& stage, const std::string& args, const std::string& fragment,
                  const std::string& file, const fs::path& target) {
    std::string out, err;
    EXPECT_EQ(test_support::run_stage(stage, args, &out, &err), 2) << err;
    EXPECT_NE(err.find(fragment), std::string::npos) << "message: " << err;
    if (!file.empty()) {
      EXPECT_NE(err.find(file), std::string::npos) << "message: " << err;
    }
    EXPECT_FALSE(fs::exists(target)) << target;
    EXPECT_FALSE(fs::exists(target.parent_path() / "lfo")) << "CSV folder written";
    EXPECT_FALSE(fs::exists(target.parent_path() / "fit")) << "CSV folder written";
    EXPECT_TRUE(out.empty()) << out;
  }

  test_support::ScratchDir dir_{"lfo_stage"};
};

TEST_F(LfoStage, SinusoidPlusNoise) {
  core::RunRecord r1, r2;
  const auto f1 = write_run("s1.h5", syn(1, 1), &r1);
  const auto f2 = write_run("s2.h5", syn(1, 2), &r2);
  const auto target = dir_ / "d1" / "LFO.h5";
  std::string out, err;
  ASSERT_EQ(lfo("--out " + target.string() + " " + f1 + " " + f2, &out, &err), 0) << err;
  const auto j = last_json(out);
  // a_0 is the exact sample standard deviation of each run, averaged over the seeds.
  const double s1 = exact_std(r1), s2 = exact_std(r2);
  EXPECT_NEAR(j["a_0"].get<double>(), 0.5 * (s1 + s2), 1e-12 * s1);
  EXPECT_NEAR(j["a_0_err"].get<double>(), 0.5 * std::abs(s1 - s2), 1e-12 * s1);
  const io::H5Reader h5(target.string());
  const auto a = h5.doubles("runs/a_0");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0], s1, 1e-13 * s1);
  EXPECT_NEAR(a[1], s2, 1e-13 * s2);
  // The Welch peak within a tenth of a bin of the tone, in each run. A tone has no width, so
  // the segment is the longest that leaves 4 segments in the window of 50001 samples.
  const double bin = h5.attr_double("/", "d_omega");
  const double segment = h5.attr_double("/", "segment");
  EXPECT_EQ(h5.attr_int("/", "segments"), 4);
  EXPECT_NEAR(bin, 2 * pi / segment, 1e-9);
  EXPECT_GE(h5.attr_int("/", "segment_samples"), 19000);
  EXPECT_NE(h5.attr_string("/", "segment_choice").find("capped"), std::string::npos);
  for (double w : h5.doubles("runs/omega_peak")) EXPECT_NEAR(w, 1.03, 0.1 * bin);
  EXPECT_NEAR(j["omega_peak"].get<double>(), 1.03, 0.1 * bin);
  // The oscillator fit keeps the tone's frequency (its damping is below the resolution).
  for (double w : h5.doubles("runs/omega_0")) EXPECT_NEAR(w, 1.03, 0.1 * 2 * pi / 100);
  std::printf(
      "[ measured ] stage: a_0 = %.6f (exact %.6f), omega_peak = %.5f, omega_0 (fit) = %.5f "
      "(tone 1.03), segment %.1f\n",
      j["a_0"].get<double>(), 0.5 * (s1 + s2), j["omega_peak"].get<double>(),
      j["omega_0"].get<double>(), segment);
  EXPECT_EQ(h5.attr_int("/", "n_seeds"), 2);
  EXPECT_EQ(h5.attr_double("/", "omega_hi"), 15.0);  // omega_d / 2
  // The spectrum tables: written up to 1.25 omega_d, identical in HDF5 and CSV.
  const auto omega = h5.doubles("spectrum/omega");
  const auto psd = h5.doubles("spectrum/psd");
  ASSERT_FALSE(omega.empty());
  EXPECT_LE(omega.back(), 37.5);
  EXPECT_GT(omega.back(), 37.5 - bin);
  const auto csv = io::read_csv((dir_ / "d1" / "lfo" / "spectrum.csv").string());
  ASSERT_EQ(csv.columns.size(), 3u);
  EXPECT_EQ(csv.columns[0], omega);
  EXPECT_EQ(csv.columns[1], psd);
  const auto summary = io::read_csv((dir_ / "d1" / "lfo" / "summary.csv").string());
  ASSERT_EQ(summary.columns[0].size(), 1u);
  ASSERT_EQ(summary.columns.size(), 24u);
  EXPECT_EQ(summary.columns[3][0], j["a_0"].get<double>());
  EXPECT_EQ(summary.columns[14][0], j["omega_peak"].get<double>());
  // Parseval on the written part: the tone's variance A^2 / 2 plus the share of the white
  // noise's variance below omega_max (the noise is flat up to pi / dt).
  double var_in = 0;
  for (double v : psd) var_in += v * bin;
  const double expected = 0.05 * 0.05 / 2 + 0.02 * 0.02 * (omega.back() + 0.5 * bin) / (pi / 0.01);
  EXPECT_NEAR(var_in / expected, 1.0, 0.03);
}

// x'' + gamma x' + omega_0^2 x = noise around z = 5, sampled every dt by the exact update of its
// state (the propagator exp(A dt) plus a kick of covariance Sigma - P Sigma P^T), from its
// stationary state; one generator per run, called at t = 0, dt, 2 dt, ...
std::function<double(double, test_support::Rng&)> damped_oscillator(double omega_0, double gamma,
                                                                    double s, double dt) {
  struct State {
    double P[2][2], L[2][2], x = 0, v = 0;
    bool started = false;
  };
  auto st = std::make_shared<State>();
  const double w1 = std::sqrt(omega_0 * omega_0 - 0.25 * gamma * gamma);
  const double e = std::exp(-0.5 * gamma * dt), c = std::cos(w1 * dt), sn = std::sin(w1 * dt),
               b = gamma / (2 * w1);
  const double P[2][2] = {{e * (c + b * sn), e * sn / w1},
                          {-omega_0 * omega_0 * e * sn / w1, e * (c - b * sn)}};
  const double S0 = s * s, S1 = omega_0 * omega_0 * s * s;
  // K = Sigma - P Sigma P^T and its Cholesky factor.
  const double k00 = S0 - (P[0][0] * P[0][0] * S0 + P[0][1] * P[0][1] * S1);
  const double k01 = -(P[0][0] * P[1][0] * S0 + P[0][1] * P[1][1] * S1);
  const double k11 = S1 - (P[1][0] * P[1][0] * S0 + P[1][1] * P[1][1] * S1);
  const double l00 = std::sqrt(k00), l10 = k01 / l00, l11 = std::sqrt(k11 - l10 * l10);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) st->P[i][j] = P[i][j];
  st->L[0][0] = l00;
  st->L[1][0] = l10;
  st->L[1][1] = l11;
  return [st, s, omega_0](double, test_support::Rng& rng) {
    if (!st->started) {
      st->x = s * rng.normal();
      st->v = omega_0 * s * rng.normal();
      st->started = true;
    }
    const double out = 5 + st->x;
    const double n0 = rng.normal(), n1 = rng.normal();
    const double x = st->P[0][0] * st->x + st->P[0][1] * st->v + st->L[0][0] * n0;
    const double v =
        st->P[1][0] * st->x + st->P[1][1] * st->v + st->L[1][0] * n0 + st->L[1][1] * n1;
    st->x = x;
    st->v = v;
    return out;
  };
}

// Runs without a drive (the thermal floor, omega_d = 0): no drive response to stay below, so
// the default search band reaches the Nyquist frequency pi / dt, and the tone is found.
TEST_F(LfoStage, UndrivenRunsSearchUpToNyquist) {
  auto a = syn(1, 1), b = syn(1, 2);
  a.thermal = b.thermal = true;
  const auto f1 = write_run("t1.h5", a), f2 = write_run("t2.h5", b);
  const auto target = dir_ / "thermal" / "LFO.h5";
  std::string out, err;
  ASSERT_EQ(lfo("--out " + target.string() + " " + f1 + " " + f2, &out, &err), 0) << err;
  const io::H5Reader h5(target.string());
  EXPECT_EQ(h5.attr_double("/", "omega_d"), 0.0);
  EXPECT_NEAR(h5.attr_double("/", "omega_hi"), pi / 0.01, 1e-9);
  const double bin = h5.attr_double("/", "d_omega");
  EXPECT_NEAR(last_json(out)["omega_peak"].get<double>(), 1.03, 0.1 * bin);
  for (double w : h5.doubles("runs/omega_0")) EXPECT_NEAR(w, 1.03, 0.1 * 2 * pi / 100);
  // The family's fit reads it (omega_d = 0 is no error there either).
  const auto fit_file = dir_ / "thermal_fam" / "FIT.h5";
  ASSERT_EQ(fit("--out " + fit_file.string() + " " + target.string(), &out, &err), 0) << err;
  EXPECT_EQ(io::read_fit_h5(fit_file.string()).d, (std::vector<double>{1}));
}

TEST_F(LfoStage, DampedOscillatorRecoversOmegaAndGamma) {
  const double omega_0 = 1.1, gamma = 0.3, dt = 0.01;
  std::string files;
  for (std::uint64_t seed : {1u, 2u}) {
    Synthetic s = syn(1, seed);
    s.t_end = 1100;  // a window of 1000 time units
    s.z = damped_oscillator(omega_0, gamma, 0.05, dt);
    files += " " + write_run("dho" + std::to_string(seed) + ".h5", s);
  }
  const auto target = dir_ / "dho" / "LFO.h5";
  std::string out, err;
  ASSERT_EQ(lfo("--out " + target.string() + files, &out, &err), 0) << err;
  const auto j = last_json(out);
  const double w = j["omega_0"], w_err = j["omega_0_err"], g = j["gamma"], g_err = j["gamma_err"];
  std::printf(
      "[ measured ] stage DHO: omega_0 = %.4f +- %.4f (true %.4f), gamma = %.4f +- %.4f (true "
      "%.4f), Q = %.3f +- %.3f (true %.3f), s_osc = %.4f +- %.4f (true 0.05), omega_peak = %.4f, "
      "Q_peak = %.3f, segment %.1f\n",
      w, w_err, omega_0, g, g_err, gamma, j["Q"].get<double>(), j["Q_err"].get<double>(),
      omega_0 / gamma, j["s_osc"].get<double>(), j["s_osc_err"].get<double>(),
      j["omega_peak"].get<double>(), j["Q_peak"].get<double>(), j["segment"].get<double>());
  EXPECT_EQ(j["fits_converged"], 2);
  EXPECT_GT(w_err, 0);
  EXPECT_GT(g_err, 0);
  EXPECT_NEAR(w, omega_0, 3 * w_err);
  EXPECT_NEAR(g, gamma, 3 * g_err);
  EXPECT_NEAR(j["Q"].get<double>(), omega_0 / gamma, 3 * j["Q_err"].get<double>());
  EXPECT_NEAR(j["s_osc"].get<double>(), 0.05, 3 * j["s_osc_err"].get<double>());
  EXPECT_LT(j["s_slow"].get<double>(), 0.01);
  // The PSD of a resonance peaks at sqrt(omega_0^2 - gamma^2 / 2) = 1.079; the Welch peak finds
  // it to a fraction of the width.
  EXPECT_NEAR(j["omega_peak"].get<double>(), 1.079, 0.1);
  // The segment resolves the smaller fitted gamma of the two seeds by 5 bins: 10 pi / gamma.
  const io::H5Reader h5(target.string());
  const auto gammas = h5.doubles("runs/gamma");
  ASSERT_EQ(gammas.size(), 2u);
  const double g_min = std::min(gammas[0], gammas[1]);
  EXPECT_NEAR(h5.attr_double("/", "segment"), 10 * pi / g_min, dt);
  EXPECT_GE(h5.attr_double("/", "bins_per_gamma"), 5.0);
  EXPECT_GE(h5.attr_int("/", "segments"), 4);
  EXPECT_EQ(h5.int64s("runs/converged"), (std::vector<std::int64_t>{1, 1}));
  for (double x : h5.doubles("runs/fit_chi2_dof")) {
    EXPECT_GT(x, 0.4);
    EXPECT_LT(x, 2.0);
  }
  EXPECT_EQ(h5.attr_double("/", "gamma"), g);
  // The joint fit of both seeds: one resonance (no slow band in the truth), within its errors,
  // which are about those of the two seeds' fits pooled.
  const double jw = j["joint_omega_0"], jw_err = j["joint_omega_0_err"];
  EXPECT_EQ(j["joint_converged"], 1);
  EXPECT_NEAR(jw, omega_0, 3 * jw_err);
  EXPECT_NEAR(j["joint_gamma"].get<double>(), gamma, 3 * j["joint_gamma_err"].get<double>());
  EXPECT_NEAR(j["joint_s_osc"].get<double>(), 0.05, 3 * j["joint_s_osc_err"].get<double>());
  const double pooled = h5.attr_double("/", "omega_0_err_floor");  // sqrt(sum sigma_i^2) / R
  EXPECT_NEAR(jw_err / pooled, 1, 0.2);
  EXPECT_EQ(j["second_resonance"], 0);
  EXPECT_GE(h5.attr_int("/", "lr_replicates"), 5);  // the sequential stop needs 5 exceedances
}

// Three seeds of an oscillation beside a slow resonance of nearly its size (the study's slow
// band at d = 1/2): the joint fit keeps the second resonance (no bootstrap replicate of the
// one-resonance fit reaches the statistic: p = 1 / 20) and recovers both; the first half of the
// windows is fitted with the same model; joint.csv holds both windows.
TEST_F(LfoStage, JointFitSeparatesTheSlowBand) {
  const double dt = 0.01;
  std::string files;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Synthetic s = syn(1, seed);
    s.t_end = 500;  // a window of 400 time units
    auto osc = damped_oscillator(1.0, 0.3, 0.05, dt),
         slow = damped_oscillator(0.22, 0.15, 0.04, dt);
    s.z = [osc, slow](double t, test_support::Rng& rng) { return osc(t, rng) + slow(t, rng) - 5; };
    files += " " + write_run("two" + std::to_string(seed) + ".h5", s);
  }
  const auto target = dir_ / "two" / "LFO.h5";
  std::string out, err;
  ASSERT_EQ(lfo("--bootstrap 19 --out " + target.string() + files, &out, &err), 0) << err;
  const auto j = last_json(out);
  const io::H5Reader h5(target.string());
  const auto rec = io::read_lfo_h5(target.string());
  std::printf(
      "[ measured ] stage, two bands: per-seed omega_0 mean %.4f +- %.4f; joint omega_0 %.4f +- "
      "%.4f, omega_s %.4f +- %.4f, Q_s %.3f +- %.3f, s_osc %.4f +- %.4f, s_res %.4f +- %.4f; T = "
      "%.1f, p = %.3f; first half: s_osc %.4f +- %.4f, a_0 %.4f (whole %.4f)\n",
      j["omega_0"].get<double>(), j["omega_0_err"].get<double>(), rec.joint.omega_0.value,
      rec.joint.omega_0.err, rec.joint.omega_s.value, rec.joint.omega_s.err, rec.joint.Q_s.value,
      rec.joint.Q_s.err, rec.joint.s_osc.value, rec.joint.s_osc.err, rec.joint.s_res.value,
      rec.joint.s_res.err, rec.resonance_test.statistic, rec.resonance_test.p_value,
      rec.joint_half.s_osc.value, rec.joint_half.s_osc.err, rec.joint_half.a_0.value,
      rec.joint.a_0.value);
  EXPECT_EQ(j["second_resonance"], 1);
  EXPECT_EQ(rec.resonance_test.replicates, 19);
  EXPECT_DOUBLE_EQ(rec.resonance_test.p_value, 0.05);
  EXPECT_EQ(rec.joint.converged, 1) << rec.joint.reason;
  EXPECT_NEAR(rec.joint.omega_0.value, 1.0, 3 * rec.joint.omega_0.err);
  EXPECT_NEAR(rec.joint.omega_s.value, 0.22, 3 * rec.joint.omega_s.err);
  EXPECT_NEAR(rec.joint.s_osc.value, 0.05, 3 * rec.joint.s_osc.err);
  EXPECT_NEAR(rec.joint.s_res.value, 0.04, 3 * rec.joint.s_res.err + 0.002);
  EXPECT_EQ(rec.joint.omega_0.value, j["joint_omega_0"].get<double>());
  EXPECT_EQ(h5.attr_double("/", "joint_omega_s"), rec.joint.omega_s.value);
  EXPECT_EQ(rec.joint.a_0.value, rec.a_0.value);
  // the first halves: the same model, twice the errors or so, a_0 over 200 time units
  EXPECT_EQ(rec.joint_half.converged, 1) << rec.joint_half.reason;
  EXPECT_NEAR(rec.joint_half.t_window, 0.5 * rec.joint.t_window, dt);
  EXPECT_NEAR(rec.joint_half.s_osc.value, 0.05, 3 * rec.joint_half.s_osc.err);
  EXPECT_GT(rec.joint_half.omega_0.err, rec.joint.omega_0.err);
  EXPECT_TRUE(std::isfinite(rec.joint_half.omega_s.value));
  const auto csv = io::read_csv((dir_ / "two" / "lfo" / "joint.csv").string());
  ASSERT_EQ(csv.columns[0], (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(csv.columns[2],
            (std::vector<double>{rec.joint.omega_0.value, rec.joint_half.omega_0.value}));
}

TEST_F(LfoStage, FamilyFitRecoversKnownExponents) {
  // Three S_d with a_0 = 0.04 d^(1/2) and omega_0 = 1.1 d^(-1/4), three seeds each whose
  // amplitudes scatter by 5% (the seeds' spread sets the error bars).
  std::vector<std::string> lfo_files;
  for (double d : {2.0, 1.0, 0.5}) {
    std::string runs;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      test_support::Rng amp_rng(seed * 7919 + static_cast<std::uint64_t>(d * 64));
      const double amp = 0.04 * std::sqrt(2 * d) * (1 + 0.05 * amp_rng.normal());
      const double w = 1.1 * std::pow(d, -0.25);
      Synthetic s = syn(d, seed);
      s.t_end = 350;  // 25000 samples in the window: 4 segments
      s.z = [amp, w, seed](double t, test_support::Rng& rng) {
        return 4 + amp * std::sin(w * t + static_cast<double>(seed)) + 0.002 * rng.normal();
      };
      runs += " " + write_run("d" + std::to_string(d) + "_s" + std::to_string(seed) + ".h5", s);
    }
    const auto target = dir_ / ("d" + std::to_string(d)) / "LFO.h5";
    std::string err;
    ASSERT_EQ(lfo("--out " + target.string() + runs, nullptr, &err), 0) << err;
    lfo_files.push_back(target.string());
  }
  const auto fit_h5 = dir_ / "family" / "FIT.h5";
  std::string out, err;
  ASSERT_EQ(
      fit("--out " + fit_h5.string() + " " + lfo_files[1] + " " + lfo_files[0] + " " + lfo_files[2],
          &out, &err),
      0)
      << err;
  const auto j = last_json(out);
  const double beta = j["beta"], beta_err = j["beta_err"];
  const double slope = j["omega_slope"], slope_err = j["omega_slope_err"];
  std::printf(
      "[ measured ] family fit: beta = %.4f +- %.4f (true 0.5), C_half = %.4f +- %.4f "
      "(true 0.04), omega_slope = %.4f +- %.4f (true -0.25), chi2/dof %.3g\n",
      beta, beta_err, j["C_half"].get<double>(), j["C_half_err"].get<double>(), slope, slope_err,
      j["chi2_dof"].get<double>());
  EXPECT_GT(beta_err, 0);
  EXPECT_NEAR(beta, 0.5, 3.5 * beta_err);
  EXPECT_NEAR(j["C_half"].get<double>(), 0.04, 3.5 * j["C_half_err"].get<double>());
  EXPECT_NEAR(slope, -0.25, 0.02);  // omega_0 of a pure tone is found to ~0.02 bins
  EXPECT_EQ(j["family"], "dissipative");
  const io::H5Reader h5(fit_h5.string());
  EXPECT_EQ(h5.doubles("table/d"), (std::vector<double>{2, 1, 0.5}));
  const auto table = io::read_csv((dir_ / "family" / "fit" / "table.csv").string());
  ASSERT_EQ(table.columns.size(), 21u);
  EXPECT_EQ(table.columns[1], h5.doubles("table/a_0"));
  // A pure tone's line is narrower than the window's resolution: its fit keeps omega_0 but has
  // gamma on its lower bound (at_bound), so gamma has no mean where every seed is such a line
  // (NaN, in the CSV too) and the family has no gamma fit over fewer than two diameters.
  const auto gamma = h5.doubles("table/gamma");
  ASSERT_EQ(table.columns[7].size(), gamma.size());
  for (std::size_t i = 0; i < gamma.size(); ++i)
    EXPECT_TRUE(table.columns[7][i] == gamma[i] ||
                (std::isnan(table.columns[7][i]) && std::isnan(gamma[i])));
  const bool gamma_ok = h5.attr_int("/", "gamma_ok") == 1;
  int measured = 0;
  for (const double g : gamma) measured += std::isfinite(g) ? 1 : 0;
  EXPECT_EQ(gamma_ok, measured >= 2);
  EXPECT_EQ(h5.attr_int("/", "omega_ok"), 1);
  EXPECT_TRUE(fs::exists(dir_ / "family" / "fit" / "fits.csv"));
  // The errors' degrees of freedom: 3 seeds per S_d (2 each); the exponent's, while the Birge
  // ratio is 1, the Welch-Satterthwaite dof of the three points' errors (between 2 and 6).
  EXPECT_EQ(h5.doubles("table/a_0_err_dof"), (std::vector<double>{2, 2, 2}));
  const double beta_dof = h5.attr_double("/", "beta_err_dof");
  EXPECT_GE(beta_dof, 2);
  EXPECT_LE(beta_dof, 6);
  EXPECT_EQ(j["beta_err_dof"].get<double>(), beta_dof);
  // The joint fits: one tone per S_d, omega_0 = 1.1 d^(-1/4) and s_osc following a_0 (the tone's
  // amplitude 0.04 sqrt(2 d) is a_0 sqrt(2): s_osc ~ d^(1/2)).
  EXPECT_EQ(h5.doubles("table/joint_converged"), (std::vector<double>{1, 1, 1}));
  const double jslope = j["joint_omega_slope"], jb = j["joint_s_osc_beta"];
  const double jb_err = j["joint_s_osc_beta_err"];
  std::printf("[ measured ] joint: omega_0 slope %.4f +- %.4f, s_osc exponent %.4f +- %.4f\n",
              jslope, j["joint_omega_slope_err"].get<double>(), jb, jb_err);
  EXPECT_NEAR(jslope, -0.25, 0.02);
  EXPECT_NEAR(jb, 0.5, 3.5 * jb_err);
  EXPECT_EQ(h5.attr_int("/", "joint_s_osc_beta_ok"), 1);
}

// ---- bad input: exit 2, a clear message, nothing written -----------------------------------

TEST_F(LfoStage, RejectsSeriesShorterThanOneSegment) {
  Synthetic s = syn(1, 1);
  s.t_end = 180;
  const auto f = write_run("short.h5", s);
  expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + f,
             "too short for one Welch segment", f, dir_ / "o" / "LFO.h5");
}

TEST_F(LfoStage, RejectsASeriesOffItsRunJsonSampling) {
  // Sampled every 0.2 (pi / 0.2 = 15.7 is below omega_d = 30) where RUN.json, whose reader holds
  // the Nyquist rule, claims dt_ts = 0.01.
  Synthetic s = syn(1, 1);
  s.dt = 0.2;
  const auto f = write_run("alias.h5", s);
  expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + f,
             "sampled every 0.2 but its attribute run_json has run.dt_ts = 0.01", f,
             dir_ / "o" / "LFO.h5");
}

TEST_F(LfoStage, RejectsNanAndInfiniteSamples) {
  for (double bad : {std::nan(""), static_cast<double>(INFINITY)}) {
    Synthetic s;
    s.z = [bad](double t, test_support::Rng&) {
      return t > 300 && t < 300.015 ? bad : std::sin(t);
    };
    const auto f = write_run("nan.h5", s);
    expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + f, "finite", f,
               dir_ / "o" / "LFO.h5");
  }
}

TEST_F(LfoStage, RejectsConstantSeries) {
  Synthetic s;
  s.z = [](double, test_support::Rng&) { return 7.25; };
  const auto f = write_run("const.h5", s);
  expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + f, "constant", f,
             dir_ / "o" / "LFO.h5");
}

TEST_F(LfoStage, RejectsMixedSystemsAndRepeatedSeeds) {
  const auto a = write_run("a.h5", syn(1, 1));
  const auto b = write_run("b.h5", syn(0.5, 2));
  expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + a + " " + b, "one S_d", b,
             dir_ / "o" / "LFO.h5");
  const auto c = write_run("c.h5", syn(1, 1));
  expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + a + " " + c,
             "seed 1 repeats", c, dir_ / "o" / "LFO.h5");
}

TEST_F(LfoStage, RejectsMissingFiles) {
  const auto missing = (dir_ / "nope.h5").string();
  expect_bad("lfo", "--out " + (dir_ / "o" / "LFO.h5").string() + " " + missing, "no such file",
             missing, dir_ / "o" / "LFO.h5");
  expect_bad("fit", "--out " + (dir_ / "o" / "FIT.h5").string() + " " + missing, "no such file",
             missing, dir_ / "o" / "FIT.h5");
}

TEST_F(LfoStage, FitOfOneDiameter) {
  std::string out, err;
  const auto f1 = write_run("s1.h5", syn(1, 1));
  const auto f2 = write_run("s2.h5", syn(1, 2));
  const auto lfo1 = dir_ / "d1" / "LFO.h5";
  ASSERT_EQ(lfo("--out " + lfo1.string() + " " + f1 + " " + f2, nullptr, &err), 0) << err;
  const auto target = dir_ / "fam" / "FIT.h5";
  ASSERT_EQ(fit("--out " + target.string() + " " + lfo1.string(), &out, &err), 0) << err;
  EXPECT_NE(err.find("no power-law fits"), std::string::npos) << err;
  EXPECT_EQ(last_json(out)["power_laws_ok"], false);
  // The table holds the S_d's own values, the mean omega_0 is its omega_0, every law is NaN.
  const auto sd = io::read_lfo_h5(lfo1.string());
  const auto r = io::read_fit_h5(target.string());
  EXPECT_FALSE(r.power_laws_ok);
  EXPECT_NE(r.power_laws_why.find("at least two"), std::string::npos) << r.power_laws_why;
  EXPECT_EQ(r.d, (std::vector<double>{1}));
  EXPECT_EQ(r.a_0, (std::vector<double>{sd.a_0.value}));
  EXPECT_EQ(r.a_0_err, (std::vector<double>{sd.a_0.err}));
  EXPECT_EQ(r.omega_0, (std::vector<double>{sd.omega_0.value}));
  ASSERT_EQ(r.gamma.size(), 1u);  // NaN when no converged fit resolves the line's width
  EXPECT_EQ(std::isnan(r.gamma[0]), std::isnan(sd.gamma.value));
  if (!std::isnan(sd.gamma.value)) {
    EXPECT_EQ(r.gamma[0], sd.gamma.value);
  }
  EXPECT_EQ(r.omega_mean.value, sd.omega_0.value);
  EXPECT_EQ(r.omega_mean.err, sd.omega_0.err);
  for (double v :
       {r.half.C, r.free.beta, r.free.beta_err, r.omega.beta, r.damping.beta, r.small_d.beta})
    EXPECT_TRUE(std::isnan(v));
  EXPECT_FALSE(r.gamma_ok);
  EXPECT_FALSE(r.small_d_ok);
  EXPECT_TRUE(fs::exists(dir_ / "fam" / "fit" / "fits.csv"));
  const auto table = io::read_csv((dir_ / "fam" / "fit" / "table.csv").string());
  EXPECT_EQ(table.columns[1], r.a_0);
  // The same diameter twice is still refused.
  const auto copy = dir_ / "copy_LFO.h5";
  fs::copy_file(lfo1, copy);
  const auto other = dir_ / "fam2" / "FIT.h5";
  expect_bad("fit", "--out " + other.string() + " " + lfo1.string() + " " + copy.string(),
             "repeats", copy.string(), other);
}

TEST_F(LfoStage, RejectsBadOptions) {
  const auto f = write_run("s.h5", syn(1, 1));
  expect_bad("lfo", "--segment -5 --out " + (dir_ / "o" / "LFO.h5").string() + " " + f, "--segment",
             "", dir_ / "o" / "LFO.h5");
  expect_bad("lfo", "--omega-hi 400 --out " + (dir_ / "o" / "LFO.h5").string() + " " + f,
             "search band", f, dir_ / "o" / "LFO.h5");
  expect_bad("lfo", "--bootstrap -1 --out " + (dir_ / "o" / "LFO.h5").string() + " " + f,
             "--bootstrap -1: need 0 .. 9999 replicates", "", dir_ / "o" / "LFO.h5");
  std::string out;
  EXPECT_EQ(lfo("--help", &out), 0);
  EXPECT_NE(out.find("--segment"), std::string::npos);
  EXPECT_NE(out.find("--bootstrap"), std::string::npos);
}

}  // namespace
