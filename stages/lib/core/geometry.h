// Pure event geometry and collision rules of smooth hard spheres (no state, no I/O).
// Times are relative to "now"; kNever means no event.
#pragma once
#include <cmath>
#include <limits>

#include "core/vec3.h"

namespace core {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// First time two spheres with relative position dr and relative velocity dv are at distance
// sigma (sigma2 = sigma^2), or kNever when that time is provably not below dt_max. Relative
// motion is linear even under gravity, since both partners fall alike. Round-off safe
// (Bannerman et al. 2014): an overlapping pair that approaches collides now, one that recedes
// has no event; the root uses the cancellation-free form. Since sqrt(disc) <= -b, the time is
// at least c / (-2 b), so c >= -2 b dt_max needs no root (most candidates of a prediction,
// which only wants the earliest event).
// The same from the pair's invariants b = dr.dv, c = |dr|^2 - sigma^2 and v2 = |dv|^2 (the
// engine's first pass computes them for many candidates at once and hands them on).
inline double pair_contact_time_of(double b, double c, double v2, double dt_max) {
  if (b >= 0) return kNever;
  if (c <= 0) return 0;
  if (c >= -2 * b * dt_max) return kNever;
  const double disc = b * b - v2 * c;
  if (disc <= 0) return kNever;
  return c / (-b + std::sqrt(disc));
}

inline double pair_contact_time_before(const Vec3& dr, const Vec3& dv, double sigma2,
                                       double dt_max) {
  return pair_contact_time_of(dot(dr, dv), norm2(dr) - sigma2, norm2(dv), dt_max);
}

// The contact time without a bound (dt_max = kNever: -2 b dt_max is +inf, never reached).
inline double pair_contact_time(const Vec3& dr, const Vec3& dv, double sigma2) {
  return pair_contact_time_before(dr, dv, sigma2, kNever);
}

// Smooth inelastic collision of equal masses m: n is the unit vector from 2 to 1 at contact.
// v1' = v1 - (1+r)/2 (n.v12) n, v2' = v2 + (1+r)/2 (n.v12) n. Returns the kinetic energy lost,
// (1 - r^2) mu v_n^2 / 2 with mu = m/2; `dv1n` receives the normal velocity change of 1.
inline double collide_pair(Vec3& v1, Vec3& v2, const Vec3& n, double r, double m, double& dv1n) {
  const double vn = dot(n, v1 - v2);
  dv1n = -0.5 * (1 + r) * vn;
  v1 += dv1n * n;
  v2 -= dv1n * n;
  return 0.25 * m * (1 - r * r) * vn * vn;
}

// Time for a linear coordinate x (velocity v) to leave [lo, hi); 0 if already outside in the
// direction of motion (round-off), kNever if v = 0.
inline double linear_exit_time(double x, double v, double lo, double hi, int& side) {
  if (v > 0) {
    side = +1;
    return hi - x > 0 ? (hi - x) / v : 0;
  }
  if (v < 0) {
    side = -1;
    return x - lo > 0 ? (x - lo) / -v : 0;
  }
  side = 0;
  return kNever;
}

// Time for a parabola z + v t - g t^2 / 2 (g > 0) to leave [lo, hi); hi = +inf for an open
// top, lo = -inf for a layer with no lower face. A rising parabola that turns before hi
// leaves through lo at the later root; both roots are in cancellation-free form.
inline double parabolic_exit_time(double z, double v, double g, double lo, double hi, int& side) {
  if (v > 0 && std::isfinite(hi)) {
    const double h = hi - z;
    if (h <= 0) {
      side = +1;
      return 0;
    }
    const double disc = v * v - 2 * g * h;
    if (disc >= 0) {
      side = +1;
      return 2 * h / (v + std::sqrt(disc));
    }
  }
  if (!std::isfinite(lo)) {
    side = 0;
    return kNever;
  }
  side = -1;
  const double h = z - lo;  // > 0 inside the cell
  const double disc = v * v + 2 * g * h;
  if (disc <= 0) return 0;
  const double s = std::sqrt(disc);
  // Larger root of -g/2 t^2 + v t + h = 0.
  return v >= 0 ? (v + s) / g : (h > 0 ? 2 * h / (s - v) : 0);
}

}  // namespace core
