// A synthetic core::RunRecord with awkward values (negative zero, subnormals, large and tiny
// numbers, a seed above 2^63, images at the ends of the 32-bit range) for the RUN.h5 tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/run_record.h"
#include "test_rng.h"

namespace h5test {

inline std::vector<double> awkward(test_support::Rng& rng, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = rng.uniform(-10.0, 10.0);
  const double specials[] = {-0.0, 4.9e-324, 1e-310, 1.7976931348623157e308, 0.1, 1.0 / 3.0};
  for (std::size_t i = 0; i < n && i < 6; ++i) v[i * 7 % n] = specials[i];
  return v;
}

// Periodic images: small counts of either sign, and the extremes of the 32-bit range.
inline std::vector<std::int32_t> awkward_images(test_support::Rng& rng, std::size_t n) {
  std::vector<std::int32_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::int32_t>(rng.uniform(-5.0, 5.0));
  if (n > 1) v[1] = 2147483647;
  if (n > 2) v[n - 2] = -2147483647 - 1;
  return v;
}

inline core::RunRecord synthetic_record(const std::string& scene, std::int64_t N, std::size_t T,
                                        std::size_t S, std::size_t B, int K) {
  test_support::Rng rng(12345);
  core::RunRecord r;
  r.run_json = "{\n  \"scene\": \"" + scene + "\",\n  \"note\": \"ünïcode, \\\"quotes\\\"\"\n}\n";
  r.seed = 9223372036854775813ull;  // 2^63 + 5
  r.code_version = "v0.1-7-gdeadbee-dirty";
  r.scene = scene;
  r.d = 1.0;
  r.l = 12.5;
  r.L = scene == "box" ? 9.75 : 0.0;
  r.z_top = 40.0 / 3.0;
  r.mass = 1.0;
  r.g = 0.1;
  r.N = N;
  r.t_eq = 100.0;
  r.t_meas = 250.5;
  r.t_end = 350.5;
  r.wall_s = 1.2345678901234567;
  r.energy_balance_rel_err = -3.2e-13;
  r.events = {{"pair", 123456789012}, {"floor", 42}, {"cell", 7}, {"tick", 0}};
  for (std::size_t i = 0; i < S; ++i) {
    r.series.time.push_back(0.5 * static_cast<double>(i));
    r.series.step.push_back(static_cast<std::int64_t>(1000 * i + i * i));
  }
  r.series.z_cm = awkward(rng, S);
  r.series.kinetic_energy = awkward(rng, S);
  r.series.potential_energy = awkward(rng, S);
  r.series.dissipated_energy = awkward(rng, S);
  r.series.floor_work = awkward(rng, S);
  r.series.floor_z = awkward(rng, S);
  for (std::size_t t = 0; t < T; ++t) {
    core::Snapshot s;
    s.time = 10.0 * static_cast<double>(t) + 0.25;
    s.step = static_cast<std::int64_t>(5000 * t + 3);
    s.position = awkward(rng, static_cast<std::size_t>(3 * N));
    s.velocity = awkward(rng, static_cast<std::size_t>(3 * N));
    s.image = awkward_images(rng, static_cast<std::size_t>(3 * N));
    r.snapshots.push_back(s);
  }
  if (scene == "leidenfrost") {
    auto& p = r.profiles;
    p.z_lo = -0.5;
    p.dz = 0.25;
    p.n_slabs = K;
    for (std::size_t b = 0; b < B; ++b) {
      p.block_t0.push_back(100.0 + 50.0 * static_cast<double>(b));
      p.block_duration.push_back(50.0 + 1e-9 * static_cast<double>(b));
      p.block_samples.push_back(static_cast<std::int64_t>(500 + b));
    }
    const auto BK = B * static_cast<std::size_t>(K);
    p.volume = awkward(rng, BK);
    p.volume_v = awkward(rng, 3 * BK);
    p.volume_v2 = awkward(rng, BK);
    p.centre_mass = awkward(rng, BK);
    p.kinetic_flux = awkward(rng, BK);
    p.collision_flux = awkward(rng, BK);
    p.samples_above_top = 17;
  }
  return r;
}

}  // namespace h5test
