// What one simulation is: the scene, its physical system and the run settings
// (docs/PHYSICS.md section 8). Plain data; io/params.{h,cpp} reads and writes it as RUN.json and
// validates every field.
#pragma once
#include <cstdint>
#include <string>

#include "core/floor.h"

namespace core {

enum class Scene { leidenfrost, box, ball };

const char* scene_name(Scene scene);

// The floor of the leidenfrost and ball scenes: vibrating (A, omega, phase, model) or thermal
// (T; at rest at z = 0, A = omega = phase = 0).
struct FloorParams {
  double A = 0;       // amplitude [d_1]; 0 is a static floor
  double omega = 0;   // angular frequency [sqrt(g/d_1)]
  double phase = 0;   // z_w(t) = A sin(omega t + phase)
  bool flat = false;  // "model": "flat" approximation instead of "exact" (core/floor.h)
  FloorKind kind = FloorKind::vibrating;
  double T = 0;  // thermal: the wall temperature T_w = kT/m [g d_1]
};

struct SystemParams {
  double d = 1;       // particle diameter [d_1]
  long N = 0;         // number of particles
  double r = 1;       // particle-particle normal restitution
  double r_wall = 1;  // particle-floor normal restitution
  double t_c = 0;     // TC-model duration: a collision within t_c of a previous one is elastic
  double g = 1;       // gravity along -z (0 in the box scene)
  double l = 0;       // base side, periodic in x and y (leidenfrost, ball)
  double L = 0;       // cube side, periodic in x, y and z (box)
  FloorParams floor;  // leidenfrost, ball
};

struct RunSettings {
  std::uint64_t seed = 1;
  double T0 = 1;         // initial temperature kT/m
  double t_eq = 100;     // discarded transient
  double t_meas = 500;   // measurement window after t_eq
  double dt_ts = 0.01;   // time-series sampling interval
  double dt_prof = 0.1;  // profile sampling interval
  double dt_snap = 100;  // full-snapshot interval (0: only the final state)
  double dz = 0.05;      // profile slab height [d_1]
  double dt_block = 5;   // profile sums are stored per block of this length
  double z_top = 60;     // top of the profile column and of the cell grid [d_1]
  double dt_tick = 1;    // engine resynchronisation / checkpoint opportunity interval
};

struct RunParams {
  Scene scene = Scene::leidenfrost;
  SystemParams system;
  RunSettings run;
};

}  // namespace core
