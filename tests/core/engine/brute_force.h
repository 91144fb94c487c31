// Brute-force floor contact search shared by the oracle and the hard-case tests: no code in
// common with core::Floor::contact_time (a dense time grid with bisection, in long double).
#pragma once
#include <algorithm>
#include <cmath>

#include "core/engine.h"

namespace enginetest {

using LD = long double;

struct Found {
  LD t = INFINITY;  // time after the reference time
  LD speed = 1;     // approach speed at contact (conditioning)
};

// Earliest downward crossing of f(t) = z(t) - d/2 - z_w(t) in [0, horizon].
inline Found brute_floor(const core::EngineConfig& c, LD t0, const core::Vec3& r,
                         const core::Vec3& v, LD horizon) {
  const LD A = c.floor_A, w = c.floor_omega, ph = c.floor_phase, g = c.g, R = c.d / 2;
  const auto f = [&](LD t) {
    return LD(r.z) + LD(v.z) * t - g * t * t / 2 - R - A * std::sin(w * (t0 + t) + ph);
  };
  const auto fp = [&](LD t) { return LD(v.z) - g * t - A * w * std::cos(w * (t0 + t) + ph); };
  const LD M = g + A * w * w;
  Found none;
  // A crude safe exclusion: f >= f(0) - |f'(0)| t - M t^2 / 2.
  if (f(0) - std::abs(fp(0)) * horizon - M * horizon * horizon / 2 > 1e-9L) return none;
  const auto bisect_root = [&](LD a, LD b) {  // f(a) > 0 >= f(b)
    for (int k = 0; k < 200 && b - a > 1e-15L; ++k) {
      const LD m = (a + b) / 2;
      (f(m) > 0 ? a : b) = m;
    }
    return Found{b, std::max(std::abs(fp(b)), LD(1e-300))};
  };
  if (f(0) <= 0 && fp(0) < 0) return {0, std::abs(fp(0))};
  // Just after a floor contact the gap is ~0 and opening: start where it is positive.
  LD a = 0;
  if (f(0) <= 0) {
    LD step = 1e-12L;
    while (f(a) <= 0 && fp(a) >= 0 && a < horizon) {
      a += step;
      step *= 2;
    }
    if (f(a) <= 0) return {a, std::abs(fp(a))};
  }
  // Grid: geometric near the start (a contact right after a bounce), then uniform 1e-3.
  LD h = 1e-9L;
  while (a < horizon) {
    // Far from the floor, jump as long as the crude bound keeps f > 0 (no root inside).
    const LD fa = f(a), fpa = std::abs(fp(a));
    const LD safe = (-fpa + std::sqrt(fpa * fpa + 2 * M * fa)) / M;
    if (safe > 1e-3L) {
      a += safe;
      continue;
    }
    const LD b = a + h;
    if (f(b) <= 0) return bisect_root(a, b);
    if (fp(a) < 0 && fp(b) > 0) {  // a dip between grid points: find its bottom
      LD lo = a, hi = b;
      for (int k = 0; k < 200 && hi - lo > 1e-16L; ++k) {
        const LD m = (lo + hi) / 2;
        (fp(m) < 0 ? lo : hi) = m;
      }
      if (f(hi) <= 0) return bisect_root(a, hi);
    }
    a = b;
    h = std::min(2 * h, LD(1e-3));
  }
  return none;
}

}  // namespace enginetest
