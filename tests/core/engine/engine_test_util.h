// Shared helpers of the engine tests: scene configurations, random states, the tick loop of
// Simulation (synchronise, rebase, predict_all) for engine-level runs.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/engine.h"
#include "core/geometry.h"
#include "core/rng.h"
#include "run_params_util.h"  // kSanitized

namespace enginetest {

using core::Engine;
using core::EngineConfig;
using core::Particle;
using core::Vec3;

// Leidenfrost-like: periodic base l x l, gravity, floor A sin(omega t + phase).
inline EngineConfig floor_config(double l, double A, double omega, double phase, double r = 0.9,
                                 double r_wall = 0.9, double t_c = 0, bool pairs = true) {
  EngineConfig c;
  c.d = 1;
  c.mass = 1;
  c.r = r;
  c.r_wall = r_wall;
  c.t_c = t_c;
  c.g = 1;
  c.box = {l, l, 0};
  c.pairs = pairs;
  c.has_floor = true;
  c.floor_A = A;
  c.floor_omega = omega;
  c.floor_phase = phase;
  c.z_top = 10;
  return c;
}

// Box: periodic cube of side L, no gravity, no floor.
inline EngineConfig box_config(double L, double r = 1, double t_c = 0) {
  EngineConfig c;
  c.d = 1;
  c.mass = 1;
  c.r = r;
  c.r_wall = 1;
  c.t_c = t_c;
  c.g = 0;
  c.box = {L, L, L};
  c.periodic_z = true;
  c.pairs = true;
  c.has_floor = false;
  return c;
}

inline Particle make_particle(Vec3 r, Vec3 v) {
  Particle p;
  p.r = r;
  p.v = v;
  return p;
}

inline double kinetic(const Engine& e, double t) {
  double k = 0;
  for (int i = 0; i < e.size(); ++i) k += core::norm2(e.velocity_at(i, t));
  return 0.5 * e.config().mass * k;
}

inline double potential(const Engine& e, double t) {
  double u = 0;
  for (int i = 0; i < e.size(); ++i) u += e.position_at(i, t).z;
  return e.config().mass * e.config().g * u;
}

// Runs `ticks` ticks of length dt like core::Simulation does: events up to the tick, then
// synchronise, re-base local times (floor epoch = global time) and predict everything anew.
// `after_tick(global_time)` is called after each tick; returning false stops early. The
// engine must have been predicted once (predict_all(dt)) before the first tick.
template <class F>
void run_ticks(Engine& e, long ticks, double dt, F&& after_tick) {
  for (long k = 1; k <= ticks; ++k) {
    e.run_until(dt);
    e.synchronise(dt);
    e.rebase(dt, static_cast<double>(k) * dt);
    e.predict_all(dt);
    if (!after_tick(static_cast<double>(k) * dt)) return;
  }
}

}  // namespace enginetest
