// The totals by halves of the measurement window (analysis/fields.h, core::FieldHalves): a
// known drift gives the known first half, second half and change; a change that differs from
// seed to seed gets the seeds' standard error and R - 1 degrees of freedom; stationary records
// give changes consistent with zero, their 95 % intervals (Student t of the reported degrees of
// freedom) covering zero as often as they should; and the whole-window values do not move.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "analysis/fields.h"
#include "analysis/statistics.h"
#include "core/profile_sampler.h"
#include "leidenfrost_record.h"
#include "test_rng.h"

namespace {

constexpr double kTeq = 2, kTmeas = 8, kArea = 25;  // l = 5

// A record whose window [2, 10] holds 8 profile blocks of unit duration, two particles moving
// along x at +-v(b) in block b (T* = v^2 / 3), and D(t), W(t) sampled every 0.01.
core::RunRecord record(const std::function<double(int)>& v, const std::function<double(double)>& D,
                       const std::function<double(double)>& W, std::uint64_t seed = 1) {
  core::ProfileSampler s(1, 1, 0.05, -0.1, 4);
  core::ProfileBlocks pb;
  for (int b = 0; b < 8; ++b) {
    for (int k = 0; k < 4; ++k) s.add_sample({1, 1, 1.2, 3, 3, 1.2}, {v(b), 0, 0, -v(b), 0, 0});
    s.close_block(kTeq + b, 1, pb);
  }
  auto r = test_support::leidenfrost_record(1, 5, 2, kTeq, kTmeas);
  r.seed = seed;
  r.profiles = pb;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i;
    r.series.time.push_back(t);
    r.series.dissipated_energy.push_back(D(t));
    r.series.floor_work.push_back(W(t));
  }
  return r;
}

// D(t) = a t + c t^2: the mean rate over [t0, t1] is a + c (t0 + t1), so the halves [2, 6] and
// [6, 10] have a + 8 c and a + 16 c, the change 8 c (per base area 25). T* steps from 1/3 to 4/3.
TEST(FieldsHalves, KnownDriftGivesTheKnownChange) {
  const double a = 1, c = 0.05, b = 1.3;
  const auto rec =
      record([](int blk) { return blk < 4 ? 1.0 : 2.0; },
             [&](double t) { return a * t + c * t * t; }, [&](double t) { return b * t; });
  const auto res = analysis::reduce_fields({&rec}, 1, 0.9);
  const auto& h = res.halves;
  ASSERT_TRUE(h.present);
  EXPECT_NEAR(h.I_d.first.value, (a + 8 * c) / kArea, 1e-12);
  EXPECT_NEAR(h.I_d.second.value, (a + 16 * c) / kArea, 1e-12);
  EXPECT_NEAR(h.I_d.change.value, 8 * c / kArea, 1e-12);
  EXPECT_NEAR(h.J_in.first.value, b / kArea, 1e-12);
  EXPECT_NEAR(h.J_in.change.value, 0.0, 1e-12);
  EXPECT_NEAR(h.T_tot.first.value, 1.0 / 3, 1e-12);
  EXPECT_NEAR(h.T_tot.second.value, 4.0 / 3, 1e-12);
  EXPECT_NEAR(h.T_tot.change.value, 1.0, 1e-12);
  // one seed: the blocked errors, with the degrees of freedom of a binning level of 64 chunks
  EXPECT_EQ(h.I_d.change.err_seeds, 0.0);
  EXPECT_GT(h.I_d.change.err_blocks, 0.0);  // the rate grows inside each half
  EXPECT_EQ(h.I_d.change.err, h.I_d.change.err_blocks);
  const double dof = h.I_d.change_dof;
  EXPECT_TRUE(dof == 63 || dof == 31 || dof == 15 || dof == 7) << dof;
  // the whole window is unchanged by the halves: a + 12 c
  EXPECT_NEAR(res.totals.I_d.value, (a + 12 * c) / kArea, 1e-12);
  EXPECT_NEAR(res.totals.T_tot.value, 2.5 / 3, 1e-12);
}

// Five seeds whose rates step by delta_r at mid-window (constant inside each half): the blocked
// error of the change is 0, so its error is the seeds' standard error of delta_r / 25 with
// R - 1 = 4 degrees of freedom.
TEST(FieldsHalves, SeedsSetTheErrorAndDegreesOfFreedom) {
  const double rate[5] = {1.0, 1.1, 0.9, 1.05, 0.95}, delta[5] = {0.02, -0.01, 0.03, 0.0, 0.01};
  std::vector<core::RunRecord> recs;
  for (int r = 0; r < 5; ++r)
    recs.push_back(
        record([r](int) { return 1.0 + 0.1 * r; },
               [&, r](double t) { return rate[r] * t + delta[r] * std::max(0.0, t - 6); },
               [&, r](double t) { return rate[r] * t; }, static_cast<std::uint64_t>(r + 1)));
  const auto res =
      analysis::reduce_fields({&recs[0], &recs[1], &recs[2], &recs[3], &recs[4]}, 1, 0.9);
  const auto& ch = res.halves.I_d.change;
  std::vector<double> per_seed(delta, delta + 5);
  for (auto& x : per_seed) x /= kArea;
  const auto m = analysis::mean_over_replicas(per_seed);
  EXPECT_NEAR(ch.value, m.value, 1e-12);
  EXPECT_NEAR(ch.err_seeds, m.err, 1e-12);
  EXPECT_LT(ch.err_blocks, 1e-12);
  EXPECT_EQ(ch.err, ch.err_seeds);
  EXPECT_EQ(res.halves.I_d.change_dof, 4.0);
  EXPECT_NEAR(res.halves.J_in.change.value, 0.0, 1e-12);
  // T* differs from seed to seed but not in time: every seed's change is 0, so is its error
  // (a jackknife of the pooled halves would read the seeds' levels as noise of the change)
  EXPECT_NEAR(res.halves.T_tot.change.value, 0.0, 1e-12);
  EXPECT_LT(res.halves.T_tot.change.err, 1e-12);
  EXPECT_NEAR(res.halves.T_tot.first.value, (1.0 + 1.21 + 1.44 + 1.69 + 1.96) / 15, 1e-12);
}

// A window of one profile block and one time-series step cannot be halved: NaN, not 0.
TEST(FieldsHalves, TooShortToHalveIsNaN) {
  core::ProfileSampler s(1, 1, 0.05, -0.1, 4);
  core::ProfileBlocks pb;
  s.add_sample({1, 1, 1.2}, {1, 0, 0});
  s.close_block(0, 0.01, pb);
  auto r = test_support::leidenfrost_record(1, 5, 1, 0, 0.01);
  r.profiles = pb;
  r.series.time = {0, 0.01};
  r.series.dissipated_energy = {0, 1};
  r.series.floor_work = {0, 1};
  const auto res = analysis::reduce_fields({&r}, 1, 0.9);
  // the one chunk is the first half's (chunk c < M / 2 = 0.5), the one block the second's (its
  // centre is the window's middle)
  EXPECT_NEAR(res.halves.I_d.first.value, 1.0 / (kArea * 0.01), 1e-9);
  EXPECT_TRUE(std::isnan(res.halves.I_d.second.value));
  EXPECT_TRUE(std::isnan(res.halves.I_d.change.value));
  EXPECT_TRUE(std::isnan(res.halves.T_tot.first.value));
  EXPECT_TRUE(std::isnan(res.halves.T_tot.change.value));
  EXPECT_NEAR(res.totals.I_d.value, 1.0 / (kArea * 0.01), 1e-9);  // the whole window is unaffected
}

// Stationary records: 5 seeds whose dissipation arrives with white noise (the rate's noise per
// 0.01 sample is 0.5 of its mean). Over 200 independent repetitions the change over the window
// has mean 0 and its 95 % interval, t95(change_dof) err, covers 0 in at least 90 % (the error is
// the larger of two estimates, so conservative: measured 98 %, mean pull^2 0.65).
TEST(FieldsHalves, StationaryChangeIsConsistentWithZero) {
  test_support::Rng rng(4242);
  const int reps = 200;
  int covered = 0;
  double sum = 0, sum2 = 0, pull2 = 0;
  for (int rep = 0; rep < reps; ++rep) {
    std::vector<core::RunRecord> recs;
    for (int r = 0; r < 5; ++r) {
      std::vector<double> D(1001, 0.0);
      for (std::size_t i = 1; i < D.size(); ++i) D[i] = D[i - 1] + 0.01 * (1 + 0.5 * rng.normal());
      recs.push_back(
          record([](int) { return 1.0; },
                 [D](double t) { return D[static_cast<std::size_t>(std::lround(t / 0.01))]; },
                 [](double t) { return t; }, static_cast<std::uint64_t>(r + 1)));
    }
    const auto res =
        analysis::reduce_fields({&recs[0], &recs[1], &recs[2], &recs[3], &recs[4]}, 1, 0.9);
    const auto& h = res.halves.I_d;
    ASSERT_GT(h.change.err, 0);
    const double pull = h.change.value / h.change.err;
    if (std::abs(pull) < analysis::student_t95(h.change_dof)) ++covered;
    sum += h.change.value;
    sum2 += h.change.value * h.change.value;
    pull2 += pull * pull;
  }
  const double mean = sum / reps, sd = std::sqrt(sum2 / reps - mean * mean);
  const double coverage = static_cast<double>(covered) / reps;
  std::printf("stationary: mean change %.2e (sd %.2e), coverage %.3f, mean pull^2 %.3f\n", mean, sd,
              coverage, pull2 / reps);
  EXPECT_LT(std::abs(mean), 4 * sd / std::sqrt(static_cast<double>(reps)));
  EXPECT_GE(coverage, 0.90);
  EXPECT_GT(pull2 / reps, 0.3);  // the errors are not inflated beyond use
  EXPECT_LT(pull2 / reps, 1.5);
}

}  // namespace
