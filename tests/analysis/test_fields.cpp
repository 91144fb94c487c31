// ProfileSampler -> analysis::reduce_fields on synthetic samples with known answers; the
// collision-flux difference array against brute force; error estimates against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/fields.h"
#include "analysis/statistics.h"
#include "core/profile_sampler.h"
#include "core/slab_volume.h"
#include "leidenfrost_record.h"
#include "test_rng.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

double cap(double R, double h) {
  if (h <= 0) return 0;
  if (h >= 2 * R) return 4 * kPi * R * R * R / 3;
  return kPi * h * h * (3 * R - h) / 3;
}
double slab_by_caps(double zc, double d, double a, double b) {
  return cap(d / 2, b - (zc - d / 2)) - cap(d / 2, a - (zc - d / 2));
}

// A leidenfrost RunRecord around given profile blocks, with D(t) = a t, W(t) = b t.
core::RunRecord make_record(const core::ProfileBlocks& p, double d, double l, std::int64_t N,
                            double t_eq, double t_meas, double a = 0, double b = 0) {
  auto r = test_support::leidenfrost_record(d, l, N, t_eq, t_meas);
  r.profiles = p;
  const int S = static_cast<int>(std::lround((t_eq + t_meas) / 0.01));
  for (int i = 0; i <= S; ++i) {
    const double t = i * 0.01;
    r.series.time.push_back(t);
    r.series.dissipated_energy.push_back(a * t);
    r.series.floor_work.push_back(b * t);
  }
  return r;
}

// Independent samples of an ideal gas of N particles: `per_block` samples in each of `blocks`
// blocks of unit duration; particle i at (x, y) uniform over the l x l base, height z(), velocity
// components v(0), v(1), v(2).
template <class Z, class V>
core::ProfileBlocks sample_gas(core::ProfileSampler& s, int N, int blocks, int per_block, double l,
                               test_support::Rng& rng, Z z, V v) {
  core::ProfileBlocks pb;
  std::vector<double> pos(3 * N), vel(3 * N);
  for (int b = 0; b < blocks; ++b) {
    for (int k = 0; k < per_block; ++k) {
      for (int i = 0; i < N; ++i) {
        pos[3 * i] = rng.uniform(0, l);
        pos[3 * i + 1] = rng.uniform(0, l);
        pos[3 * i + 2] = z();
        for (int c = 0; c < 3; ++c) vel[3 * i + c] = v(c);
      }
      s.add_sample(pos, vel);
    }
    s.close_block(b, 1, pb);
  }
  return pb;
}

TEST(ProfileSampler, GridAndZLo) {
  EXPECT_EQ(core::ProfileSampler::z_lo_for(0, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(core::ProfileSampler::z_lo_for(0.1, 0.05), -0.1);
  EXPECT_DOUBLE_EQ(core::ProfileSampler::z_lo_for(0.12, 0.05), -0.15);
  EXPECT_DOUBLE_EQ(core::ProfileSampler::z_lo_for(0.025, 0.05), -0.05);
  core::ProfileSampler s(1, 1, 0.05, -0.1, 60);
  EXPECT_EQ(s.n_slabs(), 1202);
  core::ProfileSampler s2(0.5, 0.125, 0.05, -0.05, 60);
  EXPECT_EQ(s2.n_slabs(), 1201);
  core::ProfileSampler s3(1, 1, 0.05, 0, 1.01);
  EXPECT_EQ(s3.n_slabs(), 21);
  EXPECT_THROW(core::ProfileSampler(1, 1, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(core::ProfileSampler(1, 1, 0.1, 1, 1), std::invalid_argument);
}

// Particles at known heights and velocities: two layers of 4 particles (same height within a
// layer, so they share every slab's volume), one particle wholly above the column, two samples
// with different velocities. phi, T* and u_z per slab have closed forms.
TEST(Fields, SyntheticSamplesExact) {
  const double d = 1, l = 5, dz = 0.05, z_lo = -0.1, z_top = 10;
  const double zA = 2.0, zB = 5.03;
  core::ProfileSampler s(d, 1, dz, z_lo, z_top);
  core::ProfileBlocks pb;
  std::vector<double> pos, vel1, vel2;
  auto put = [&](double x, double y, double z, std::vector<double> v1, std::vector<double> v2) {
    pos.insert(pos.end(), {x, y, z});
    vel1.insert(vel1.end(), v1.begin(), v1.end());
    vel2.insert(vel2.end(), v2.begin(), v2.end());
  };
  // layer A: velocities (1,0,2), (-1,0,2), (0,3,-2), (0,-3,-2) in sample 1; all (0,0,1) in sample 2
  put(0.5, 0.5, zA, {1, 0, 2}, {0, 0, 1});
  put(1.5, 0.5, zA, {-1, 0, 2}, {0, 0, 1});
  put(2.5, 0.5, zA, {0, 3, -2}, {0, 0, 1});
  put(3.5, 0.5, zA, {0, -3, -2}, {0, 0, 1});
  // layer B: all (0.5, 0, -1) in both samples: T = 0, u_z = -1
  for (int i = 0; i < 4; ++i) put(0.5 + i, 3, zB, {0.5, 0, -1}, {0.5, 0, -1});
  put(2, 2, z_top + 0.7, {0, 0, 5}, {0, 0, 5});  // above the column
  s.add_sample(pos, vel1);
  s.add_sample(pos, vel2);
  s.close_block(20, 10, pb);
  const auto rec = make_record(pb, d, l, 9, 20, 10, 0.25, 0.5);
  const auto res = analysis::reduce_fields({&rec}, 1, 1.0);
  const auto& p = res.profiles;
  ASSERT_EQ(p.n_slabs, 202);
  // pooled over both samples, layer A: <v> = (0, 0, 0.5) [(0 + 1)/2], <v^2> = (9 + 13 + 13... )
  // sample 1: |v|^2 = 5, 5, 13, 13; sample 2: 1 each. <v^2> = (36 + 4)/8 = 5, <v> = (0,0,1/2).
  const double T_A = (5.0 - 0.25) / 3.0;
  for (int k = 0; k < p.n_slabs; ++k) {
    const double a = z_lo + k * dz, b = a + dz;
    const double vA = slab_by_caps(zA, d, a, b), vB = slab_by_caps(zB, d, a, b);
    ASSERT_NEAR(p.z[k], a + dz / 2, 1e-12);
    ASSERT_NEAR(p.phi.value[k], 4 * (vA + vB) / (l * l * dz), 1e-13) << k;
    if (vA > 0) {
      ASSERT_NEAR(p.T.value[k], T_A, 1e-12) << k;
      ASSERT_NEAR(p.u_z.value[k], 0.5, 1e-12) << k;
    } else if (vB > 0) {
      ASSERT_NEAR(p.T.value[k], 0.0, 1e-12) << k;
      ASSERT_NEAR(p.u_z.value[k], -1.0, 1e-12) << k;
    } else {
      ASSERT_EQ(p.phi.value[k], 0.0);
      ASSERT_EQ(p.T.value[k], 0.0);
    }
  }
  // slabs merged by 4 (dz = 0.2): phi from the caps over the merged slab
  const auto res4 = analysis::reduce_fields({&rec}, 2, 1.0);
  for (int k = 0; k < res4.profiles.n_slabs; ++k) {
    const double a = z_lo + k * 0.1, b = a + 0.1;
    ASSERT_NEAR(res4.profiles.phi.value[k],
                4 * (slab_by_caps(zA, d, a, b) + slab_by_caps(zB, d, a, b)) / (l * l * 0.1), 1e-13);
  }
  const auto& t = res.totals;
  EXPECT_NEAR(t.N_recovered.value, 8.0, 1e-12);
  EXPECT_NEAR(t.N_above_top, 1.0, 1e-15);
  EXPECT_NEAR(t.N_rel_error, 0.0, 1e-12);
  // T_tot over the 16 particle samples in the column: sum v = (4, 0, 4 - 8), sum |v|^2 =
  // 40 (layer A) + 8 * 1.25 (layer B) = 50, so <v> = (1/4, 0, -1/4) and <v^2> = 50/16.
  const double Ttot = (50.0 / 16 - (0.25 * 0.25 + 0.25 * 0.25)) / 3;
  EXPECT_NEAR(t.T_tot.value, Ttot, 1e-12);
  EXPECT_NEAR(t.I_d.value, 0.25 / 25, 1e-12);
  EXPECT_NEAR(t.J_in.value, 0.5 / 25, 1e-12);
  EXPECT_NEAR(t.energy_closure.value, 1.0, 1e-9);
  EXPECT_NEAR(t.I_d_over_dT.value, 0.01 / Ttot, 1e-12);
  EXPECT_NEAR(t.t_meas, 10, 1e-9);
  // centre masses and kinetic fluxes: layer A in slab floor((2 + 0.1)/0.05) = 42
  const int kA = 42, kB = static_cast<int>(std::floor((zB - z_lo) / dz));
  EXPECT_DOUBLE_EQ(pb.centre_mass[kA], 8.0);
  EXPECT_DOUBLE_EQ(pb.kinetic_flux[kA], 4 * 4.0 + 4 * 1.0);
  EXPECT_DOUBLE_EQ(pb.centre_mass[kB], 8.0);
  EXPECT_DOUBLE_EQ(pb.kinetic_flux[kB], 8.0);
  EXPECT_EQ(pb.samples_above_top, 2);
  EXPECT_EQ(pb.block_samples[0], 2);
}

// The difference array of add_collision against a brute-force sum over edges.
TEST(ProfileSampler, CollisionFluxAgainstBruteForce) {
  const double d = 0.5, dz = 0.05, z_lo = -0.05, z_top = 3;
  core::ProfileSampler s(d, 0.125, dz, z_lo, z_top);
  const int K = s.n_slabs();
  test_support::Rng rng(5);
  std::vector<double> brute(K, 0.0);
  double scale = 0;
  auto slab = [&](double z) {
    const double k = std::floor((z - z_lo) / dz);
    return k < 0 ? 0 : (k >= K ? K : static_cast<int>(k));
  };
  for (int c = 0; c < 200000; ++c) {
    const double za = rng.uniform(-0.2, 3.3);
    const double zb = za + rng.uniform(-d, d);
    const double dp = rng.normal();
    s.add_collision(za, zb, dp);
    const double j_up = za > zb ? dp : -dp;
    const int lo = std::min(slab(za), slab(zb)), hi = std::max(slab(za), slab(zb));
    for (int j = 0; j < K; ++j)
      if (lo < j && j <= hi) brute[j] += j_up;
    scale += std::abs(dp);
  }
  s.add_collision(1.0, 1.0, 7.0);  // same height: no edge between them
  core::ProfileBlocks pb;
  s.close_block(0, 1, pb);
  ASSERT_EQ(static_cast<int>(pb.collision_flux.size()), K);
  for (int j = 0; j < K; ++j) ASSERT_NEAR(pb.collision_flux[j], brute[j], 1e-12 * scale) << j;
  EXPECT_EQ(pb.collision_flux[0], 0.0);  // nothing crosses the bottom edge of the grid
  // reset: a second block starts from zero
  s.add_collision(1.02, 1.32, -2.0);  // a lower, b upper: b gets +2
  s.close_block(1, 1, pb);
  for (int j = 0; j < K; ++j) {
    const double e = z_lo + j * dz;
    const double expect = (e > 1.02 && e <= 1.32) ? 2.0 : 0.0;
    ASSERT_NEAR(pb.collision_flux[K + j], expect, 1e-12) << j;
  }
  ASSERT_EQ(pb.n_blocks(), 2);
}

// A Maxwellian with a drift, at known temperature, in independent samples: T*_tot and T*(z)
// within their standard errors, and the standard error near its closed form T sqrt(2 / (3 n)).
TEST(Fields, MaxwellianTemperature) {
  const double d = 1, l = 10, dz = 0.05, z_lo = 0, z_top = 10, T0 = 1.7;
  const double u[3] = {0.3, -0.2, 0.5};
  const int N = 1000, blocks = 32, per_block = 4;
  core::ProfileSampler s(d, 1, dz, z_lo, z_top);
  test_support::Rng rng(2024);
  const auto pb = sample_gas(
      s, N, blocks, per_block, l, rng, [&] { return rng.uniform(0.5, 9.5); },
      [&](int c) { return u[c] + std::sqrt(T0) * rng.normal(); });
  const auto rec = make_record(pb, d, l, N, 0, blocks, 1, 1);
  const auto res = analysis::reduce_fields({&rec}, 1, 1.0);
  const auto& T = res.totals.T_tot;
  const double n = static_cast<double>(N) * blocks * per_block;
  const double err_theory = T0 * std::sqrt(2.0 / (3.0 * n));
  EXPECT_LT(std::abs(T.value - T0), 3 * T.err) << T.value << " +- " << T.err;
  EXPECT_GT(T.err, 0.7 * err_theory);
  EXPECT_LT(T.err, 1.5 * err_theory);
  EXPECT_EQ(T.err_seeds, 0.0);  // one seed
  EXPECT_NEAR(res.totals.N_recovered.value, N, 1e-9 * N);
  // per slab (inside the uniformly filled range): T within 2 err for about 95% of slabs
  int inside = 0, total = 0;
  double pull2 = 0;
  for (int k = 0; k < res.profiles.n_slabs; ++k) {
    const double z = res.profiles.z[k];
    if (z < 1.0 || z > 9.0) continue;
    const double e = res.profiles.T.err[k];
    ASSERT_GT(e, 0);
    const double pull = (res.profiles.T.value[k] - T0) / e;
    pull2 += pull * pull;
    ++total;
    if (std::abs(pull) < 2) ++inside;
  }
  const double frac = static_cast<double>(inside) / total;
  const double chi2 = pull2 / total;
  std::printf(
      "Maxwellian: T_tot = %.5f +- %.5f (theory err %.5f), slabs within 2 err: %.3f, "
      "mean pull^2 %.3f\n",
      T.value, T.err, err_theory, frac, chi2);
  EXPECT_GT(frac, 0.88);
  EXPECT_GT(chi2, 0.6);
  EXPECT_LT(chi2, 1.4);
}

// AR(1): x_t = a x_{t-1} + e_t with stationary variance 1. The exact standard error of the mean
// of n terms is sqrt((1/n)[(1+a)/(1-a) - 2a(1-a^n)/(n(1-a)^2)]). Both the blocked estimate of
// analysis/statistics.h and the blocked jackknife used for the fields recover it.
//
// The bounds follow from the estimator's statistics, not from one generator's draws. At a
// blocking level of M blocks much longer than the correlation time (1 + a)/(1 - a) = 19, the
// block means are independent normals, so (err / exact)^2 is chi^2_{M-1} / (M - 1) times the
// ratio c <= 1 of that level's block variance to the exact one. Both estimators return the
// largest err over the levels M = 2^15, ..., 16, 8, so
// - the ratio is below x only if the level M = 128 (c = 0.963) is: P(chi^2_127 < 127 x^2 / c),
//   for all 20 series below 4 sigma (3e-5) at x = 0.71; the bound is 0.6;
// - the ratio exceeds x only if some level does: at most the sum over levels of
//   P(chi^2_{M-1} > (M - 1) x^2), dominated by M = 8; for the 20 series 4 sigma at x = 2.37
//   (1.6 is exceeded by up to one series in 76);
// - the mean of the 20 ratios: 1.12 +- 0.035 (the largest level is biased upwards; its spread,
//   0.16 per series, is printed), so 1 +- 0.25 holds it with 3.7 standard errors to spare.
TEST(Fields, StandardErrorOfAR1) {
  const double a = 0.9;
  const std::size_t n = 1 << 15;
  const double nn = static_cast<double>(n);
  const double exact = std::sqrt(
      (1 / nn) * ((1 + a) / (1 - a) - 2 * a * (1 - std::pow(a, nn)) / (nn * (1 - a) * (1 - a))));
  test_support::Rng rng(77);
  const int series = 20;
  double sum_blocked = 0, sum_sq_blocked = 0, sum_jk = 0, sum_sq_dev = 0;
  for (int s = 0; s < series; ++s) {
    std::vector<double> x(n);
    x[0] = rng.normal();
    for (std::size_t t = 1; t < n; ++t) x[t] = a * x[t - 1] + std::sqrt(1 - a * a) * rng.normal();
    const auto eb = analysis::mean_blocked(x);
    std::vector<std::vector<double>> rows;
    for (double v : x) rows.push_back({v, 1.0});
    const auto ej = analysis::blocked_jackknife(
        rows, [](const std::vector<double>& q) { return std::vector<double>{q[0] / q[1]}; });
    ASSERT_NEAR(ej[0].value, eb.value, 1e-12);
    EXPECT_GT(eb.err / exact, 0.6);
    EXPECT_LT(eb.err / exact, 2.4);
    EXPECT_GT(ej[0].err / exact, 0.6);
    EXPECT_LT(ej[0].err / exact, 2.4);
    sum_blocked += eb.err / exact;
    sum_sq_blocked += (eb.err / exact) * (eb.err / exact);
    sum_jk += ej[0].err / exact;
    sum_sq_dev += (eb.value / exact) * (eb.value / exact);
  }
  const double rb = sum_blocked / series, rj = sum_jk / series;
  const double spread = std::sqrt((sum_sq_blocked - series * rb * rb) / (series - 1));
  // rms of the 20 means over the exact error: ~1 within ~0.16 (informative only)
  const double chi = std::sqrt(sum_sq_dev / series);
  std::printf(
      "AR(1) a = %.2f n = %zu: exact err %.5f, mean ratio blocked %.3f (spread %.3f per series), "
      "jackknife %.3f, rms(mean)/exact %.3f\n",
      a, n, exact, rb, spread, rj, chi);
  EXPECT_NEAR(rb, 1.0, 0.25);
  EXPECT_NEAR(rj, 1.0, 0.25);
}

// An isothermal ideal-gas atmosphere (no collisions): n(z) ~ exp(-m g z / T), Maxwellian
// velocities; the kinetic momentum flux alone carries the weight above every edge.
TEST(Fields, HydrostaticIdealAtmosphere) {
  const double d = 0.2, l = 4, dz = 0.05, mass = d * d * d, T0 = 2 * mass;
  const double H = T0 / (mass * 1.0);  // scale height, g = 1
  const int N = 2000, blocks = 40, per_block = 5;
  const double z_top = 20 * H;
  core::ProfileSampler s(d, mass, dz, 0, z_top);
  test_support::Rng rng(99);
  const auto pb = sample_gas(
      s, N, blocks, per_block, l, rng, [&] { return d / 2 - H * std::log(rng.uniform()); },
      [&](int) { return std::sqrt(T0 / mass) * rng.normal(); });
  auto rec = make_record(pb, d, l, N, 0, blocks, 1, 1);
  rec.mass = mass;
  const auto res = analysis::reduce_fields({&rec}, 1, 1.0);
  const auto& h = res.hydrostatic;
  EXPECT_GT(h.n_checked, 150);  // edges up to ~ H ln(100) = 9.2
  double chi2 = 0;
  int n = 0;
  for (std::size_t e = 0; e < h.z_edge.size(); ++e) {
    if (!h.applies[e]) continue;
    if (h.weight[e] < 0.01 * N * mass / (l * l)) continue;
    ASSERT_EQ(h.collisional[e], 0.0);
    const double pull = h.residual[e] / h.residual_err[e];
    chi2 += pull * pull;
    ++n;
  }
  std::printf(
      "ideal atmosphere: %d edges, mean pull^2 %.3f, max pull %.2f, max |res|/weight0 %.4f\n", n,
      chi2 / n, h.max_pull, h.max_rel);
  EXPECT_LT(chi2 / n, 2.0);
  EXPECT_LT(h.max_pull, 5.0);
}

// A static stack: particle 1 rests on the floor, particle 2 on particle 1, and pair collisions
// pass particle 2 exactly its weight per unit time. The collisional flux carries the weight.
TEST(Fields, HydrostaticStaticStack) {
  const double d = 1, l = 5, dz = 0.05, z_lo = -0.1;
  core::ProfileSampler s(d, 1, dz, z_lo, 6);
  core::ProfileBlocks pb;
  const std::vector<double> pos = {1, 1, 0.52, 1, 1, 1.52}, vel(6, 0.0);
  for (int b = 0; b < 10; ++b) {
    for (int k = 0; k < 10; ++k) s.add_sample(pos, vel);
    for (int c = 0; c < 100; ++c) s.add_collision(1.52, 0.52, 0.02);  // 100 * 0.02 = m g * 2
    s.close_block(2.0 * b, 2.0, pb);
  }
  const auto rec = make_record(pb, d, l, 2, 0, 20);
  const auto res = analysis::reduce_fields({&rec}, 1, 1.0);
  const auto& h = res.hydrostatic;
  for (std::size_t e = 0; e < h.z_edge.size(); ++e) {
    const double z = h.z_edge[e];
    const double w = z < 0.52 ? 2.0 / 25 : (z < 1.52 ? 1.0 / 25 : 0.0);
    ASSERT_NEAR(h.weight[e], w, 1e-14) << z;
    ASSERT_EQ(h.kinetic[e], 0.0);
    if (h.applies[e]) {
      ASSERT_NEAR(h.residual[e], 0.0, 1e-14) << z;
    }
    ASSERT_EQ(h.applies[e], z > 0.6 + 0.05 * 0.999 ? 1 : 0);
  }
  EXPECT_EQ(h.max_pull, 0.0);
  EXPECT_GT(h.n_checked, 15);
}

TEST(Fields, ChecksRejectBadRecords) {
  core::ProfileSampler s(1, 1, 0.05, -0.1, 6);
  core::ProfileBlocks pb;
  s.add_sample({1, 1, 1}, {0, 0, 0});
  s.close_block(0, 1, pb);
  const auto good = make_record(pb, 1, 5, 1, 0, 1);
  EXPECT_EQ(analysis::check_run(good), "");
  auto box = good;
  box.scene = "box";
  EXPECT_NE(analysis::check_run(box).find("leidenfrost"), std::string::npos);
  auto empty = good;
  empty.profiles = core::ProfileBlocks{};
  EXPECT_NE(analysis::check_run(empty).find("no profile blocks"), std::string::npos);
  auto cut = good;
  cut.profiles.volume.pop_back();
  EXPECT_NE(analysis::check_run(cut).find("profiles/volume"), std::string::npos);
  auto short_ts = good;
  short_ts.series.time.resize(50);
  short_ts.series.dissipated_energy.resize(50);
  short_ts.series.floor_work.resize(50);
  EXPECT_NE(analysis::check_run(short_ts).find("does not cover"), std::string::npos);
  auto other = good;
  other.d = 0.5;
  EXPECT_NE(analysis::check_same_system(good, other).find("d = 0.5"), std::string::npos);
  other = good;
  other.N = 2;
  EXPECT_NE(analysis::check_same_system(good, other).find("N = 2"), std::string::npos);
  EXPECT_EQ(analysis::check_merge(pb, 2), "");  // 122 slabs
  EXPECT_NE(analysis::check_merge(pb, 3), "");  // 122 % 3 != 0
  EXPECT_NE(analysis::check_merge(pb, 500).find("higher"), std::string::npos);
  EXPECT_THROW(analysis::reduce_fields({&good, &other}, 1, 1.0), std::invalid_argument);
}

// Several seeds: the seed error is the standard error of the per-seed values.
TEST(Fields, SeedErrorOfTotals) {
  std::vector<core::RunRecord> recs;
  const double rates[3] = {1.0, 1.2, 1.4};
  for (int r = 0; r < 3; ++r) {
    core::ProfileSampler s(1, 1, 0.05, 0, 4);
    core::ProfileBlocks pb;
    s.add_sample({1, 1, 1}, {0, 0, 0});
    s.close_block(0, 1, pb);
    recs.push_back(make_record(pb, 1, 5, 1, 0, 1, rates[r], rates[r]));
  }
  const auto res = analysis::reduce_fields({&recs[0], &recs[1], &recs[2]}, 1, 1.0);
  // I_d per seed = rate / 25: mean 1.2/25, standard error 0.2 / sqrt(3) / 25
  EXPECT_NEAR(res.totals.I_d.value, 1.2 / 25, 1e-12);
  EXPECT_NEAR(res.totals.I_d.err_seeds, 0.2 / std::sqrt(3.0) / 25, 1e-12);
  EXPECT_GE(res.totals.I_d.err, res.totals.I_d.err_seeds);
  // one seed alone: D(t) linear, so every chunk has the same rate and err_blocks = 0
  const auto one = analysis::reduce_fields({&recs[1]}, 1, 1.0);
  EXPECT_NEAR(one.totals.I_d.value, 1.2 / 25, 1e-12);
  EXPECT_NEAR(one.totals.I_d.err_blocks, 0.0, 1e-12);
  EXPECT_EQ(one.totals.I_d.err_seeds, 0.0);
  EXPECT_NEAR(res.totals.energy_closure.value, 0.0, 1e-12);
}

}  // namespace
