// RunParams for the engine tests (docs/PHYSICS.md section 8 fields), built in code.
#pragma once
#include <cmath>
#include <cstdint>

#include "build.h"
#include "core/run_params.h"

namespace enginetest {

// Under ASan+UBSan the long runs are scaled down.
using test_support::kSanitized;

// The paper's S_1 drive: A = 0.1, omega = 30 (Gamma = 90); d = 1, g = 1.
inline core::RunParams leidenfrost_params(long N, double l, double r, double t_c,
                                          std::uint64_t seed) {
  core::RunParams p;
  p.scene = core::Scene::leidenfrost;
  p.system.d = 1;
  p.system.N = N;
  p.system.r = r;
  p.system.r_wall = r;
  p.system.t_c = t_c;
  p.system.g = 1;
  p.system.l = l;
  p.system.floor = {0.1, 30, 0};
  p.run.seed = seed;
  p.run.T0 = 1;
  p.run.t_eq = 10;
  p.run.t_meas = 20;
  p.run.dt_ts = 0.01;
  p.run.dt_prof = 0.1;
  p.run.dt_snap = 0;
  p.run.dz = 0.05;
  p.run.dt_block = 5;
  p.run.z_top = 60;
  return p;
}

// Periodic cube at packing fraction phi (elastic unless r < 1).
inline core::RunParams box_params(long N, double phi, double r, double t_c, std::uint64_t seed) {
  core::RunParams p;
  p.scene = core::Scene::box;
  p.system.d = 1;
  p.system.N = N;
  p.system.r = r;
  p.system.r_wall = 1;
  p.system.t_c = t_c;
  p.system.g = 0;
  p.system.L = std::cbrt(static_cast<double>(N) * M_PI / (6 * phi));
  p.run.seed = seed;
  p.run.T0 = 1;
  p.run.t_eq = 10;
  p.run.t_meas = 20;
  p.run.dt_ts = 0.5;
  p.run.dt_prof = 0.1;
  p.run.dt_snap = 0;
  p.run.dz = 0.05;
  p.run.dt_block = 5;
  return p;
}

// Particles on a floor without pair collisions (the bouncing-ball problem).
inline core::RunParams ball_params(long N, double d, double l, double A, double omega,
                                   double r_wall, double t_c, std::uint64_t seed) {
  core::RunParams p;
  p.scene = core::Scene::ball;
  p.system.d = d;
  p.system.N = N;
  p.system.r = 1;
  p.system.r_wall = r_wall;
  p.system.t_c = t_c;
  p.system.g = 1;
  p.system.l = l;
  p.system.floor = {A, omega, 0};
  p.run.seed = seed;
  p.run.T0 = 1;
  p.run.t_eq = 0;
  p.run.t_meas = 20;
  p.run.dt_ts = 0.1;
  p.run.dt_prof = 0.1;
  p.run.dt_snap = 0;
  p.run.dz = 0.05;
  p.run.dt_block = 5;
  p.run.z_top = 60;
  return p;
}

}  // namespace enginetest
