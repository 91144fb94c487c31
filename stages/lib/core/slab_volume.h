// Exact volume of a sphere inside horizontal slabs (docs/PHYSICS.md section 4: phi(z) from
// spherical caps). A sphere of diameter d, centre height zc, cut by the planes z = a and z = b
// (a < b): with u = z - zc clipped to [-R, R] (R = d/2),
//   V(a, b) = pi (u_b - u_a) (R^2 - (u_a^2 + u_a u_b + u_b^2) / 3),
// the integral of the disc area pi (R^2 - u^2) over [u_a, u_b]. This form has no cancellation for
// thin slabs; the tests check it against differences of spherical-cap volumes
// pi h^2 (3R - h) / 3. Lengths in d_1, volumes in d_1^3.
#pragma once
#include <algorithm>
#include <cmath>

namespace core {

// Volume of the sphere (centre zc, diameter d) between the planes z = a and z = b, a <= b.
double sphere_slab_volume(double zc, double d, double a, double b);

// Volume of the sphere (centre zc, diameter d) below the plane z = h (a spherical cap).
double sphere_cap_volume_below(double zc, double d, double h);

// For the uniform grid of n slabs [z_lo + k dz, z_lo + (k+1) dz), k = 0 .. n-1, calls
// f(k, V) for every slab k the sphere overlaps, V its volume in slab k (V >= 0). Parts of the
// sphere below z_lo or above z_lo + n dz are not visited. Edges are z_lo + k dz (computed by
// multiplication, never by accumulation), so the grid is the same for every particle.
template <class F>
inline void for_each_slab_volume(double zc, double d, double z_lo, double dz, int n, F&& f) {
  const double R = 0.5 * d;
  const double R2 = R * R;
  const double pi = 3.14159265358979323846;
  const double lo = std::floor((zc - R - z_lo) / dz);
  const double hi = std::floor((zc + R - z_lo) / dz);
  if (hi < 0 || lo >= n) return;
  const int k0 = lo < 0 ? 0 : static_cast<int>(lo);
  const int k1 = hi >= n ? n - 1 : static_cast<int>(hi);
  double ua = std::clamp(z_lo + k0 * dz - zc, -R, R);
  for (int k = k0; k <= k1; ++k) {
    const double ub = std::clamp(z_lo + (k + 1) * dz - zc, -R, R);
    const double v = pi * (ub - ua) * (R2 - (ua * ua + ua * ub + ub * ub) / 3.0);
    if (v > 0) f(k, v);
    ua = ub;
  }
}

// Adds weight * V(slab k) to slabs[k] for every slab of the grid the sphere overlaps.
void add_sphere_to_slabs(double zc, double d, double z_lo, double dz, int n, double* slabs,
                         double weight = 1.0);

}  // namespace core
