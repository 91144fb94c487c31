// The slab temperature of a slab holding a single particle's sample: T = (<v^2> - |<v>|^2) / 3
// is exactly 0 there, and its round-off must not come out below 0 (a FIELDS.h5 with T < 0 is
// refused by the start-profile reader of chained runs).
#include <gtest/gtest.h>

#include <vector>

#include "analysis/fields.h"
#include "core/profile_sampler.h"

namespace {

core::RunRecord one_sample_record(const std::vector<double>& vel) {
  const double d = 1, l = 5, dz = 0.05, z_lo = -0.1;
  core::ProfileSampler s(d, 1, dz, z_lo, 4);
  core::ProfileBlocks pb;
  s.add_sample({1, 1, 1.37}, vel);
  s.close_block(0, 2, pb);
  core::RunRecord r;
  r.scene = "leidenfrost";
  r.d = d;
  r.l = l;
  r.N = 1;
  r.mass = 1;
  r.g = 1;
  r.t_meas = 2;
  r.t_end = 2;
  r.profiles = pb;
  for (int i = 0; i <= 200; ++i) {
    r.series.time.push_back(i * 0.01);
    r.series.dissipated_energy.push_back(0);
    r.series.floor_work.push_back(0);
  }
  return r;
}

TEST(Fields, SingleSampleSlabTemperatureIsNotNegative) {
  int occupied = 0;
  for (int k = 0; k < 64; ++k) {
    const std::vector<double> vel = {0.1 + k / 3.0, -0.7 + k / 7.0, 1.0 / (k + 3.0)};
    const auto rec = one_sample_record(vel);
    const auto res = analysis::reduce_fields({&rec}, 1, 1.0);
    const auto& p = res.profiles;
    for (int j = 0; j < p.n_slabs; ++j) {
      if (p.phi.value[static_cast<std::size_t>(j)] <= 0) continue;
      ++occupied;
      ASSERT_GE(p.T.value[static_cast<std::size_t>(j)], 0.0) << "velocity " << k << ", slab " << j;
      ASSERT_LE(p.T.value[static_cast<std::size_t>(j)], 1e-12)
          << "velocity " << k << ", slab " << j;
    }
  }
  EXPECT_GT(occupied, 64);
}

}  // namespace
