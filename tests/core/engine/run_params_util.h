// RunParams for the engine tests (docs/PHYSICS.md section 8 fields), built in code.
#pragma once
#include <cmath>
#include <cstdint>

#include "build.h"
#include "core/run_params.h"

namespace enginetest {

// Under ASan+UBSan the long runs are scaled down.
using test_support::kSanitized;

// The fields every scene sets alike: d = 1 unless given, T0 = 1, a measurement of 20 time
// units after `t_eq`, profile sampling every 0.1 in slabs of 0.05 and blocks of 5, no snapshots.
inline core::RunParams scene_params(core::Scene scene, long N, double r, double r_wall, double t_c,
                                    double g, std::uint64_t seed, double t_eq, double dt_ts) {
  core::RunParams p;
  p.scene = scene;
  p.system = {.d = 1, .N = N, .r = r, .r_wall = r_wall, .t_c = t_c, .g = g, .floor = {}};
  p.run = {.seed = seed,
           .T0 = 1,
           .t_eq = t_eq,
           .t_meas = 20,
           .dt_ts = dt_ts,
           .dt_prof = 0.1,
           .dt_snap = 0,
           .dz = 0.05,
           .dt_block = 5};
  return p;
}

// The paper's S_1 drive: A = 0.1, omega = 30 (Gamma = 90); d = 1, g = 1.
inline core::RunParams leidenfrost_params(long N, double l, double r, double t_c,
                                          std::uint64_t seed) {
  auto p = scene_params(core::Scene::leidenfrost, N, r, r, t_c, 1, seed, 10, 0.01);
  p.system.l = l;
  p.system.floor = {0.1, 30, 0};
  p.run.z_top = 60;
  return p;
}

// Periodic cube at packing fraction phi (elastic unless r < 1).
inline core::RunParams box_params(long N, double phi, double r, double t_c, std::uint64_t seed) {
  auto p = scene_params(core::Scene::box, N, r, 1, t_c, 0, seed, 10, 0.5);
  p.system.L = std::cbrt(static_cast<double>(N) * M_PI / (6 * phi));
  return p;
}

// Particles on a floor without pair collisions (the bouncing-ball problem).
inline core::RunParams ball_params(long N, double d, double l, double A, double omega,
                                   double r_wall, double t_c, std::uint64_t seed) {
  auto p = scene_params(core::Scene::ball, N, 1, r_wall, t_c, 1, seed, 0, 0.1);
  p.system.d = d;
  p.system.l = l;
  p.system.floor = {A, omega, 0};
  p.run.z_top = 60;
  return p;
}

}  // namespace enginetest
