// Sphere-slab volumes (core/slab_volume.h) against the closed form of spherical caps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/slab_volume.h"
#include "test_rng.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

double sphere_volume(double d) {
  return kPi * d * d * d / 6;
}

// Oracle: the volume of a cap of height h of a sphere of radius R, pi h^2 (3R - h) / 3.
double cap(double R, double h) {
  if (h <= 0) return 0;
  if (h >= 2 * R) return 4 * kPi * R * R * R / 3;
  return kPi * h * h * (3 * R - h) / 3;
}
// Oracle: volume inside [a, b) as the difference of the caps below b and below a.
double slab_by_caps(double zc, double d, double a, double b) {
  const double R = d / 2;
  return cap(R, b - (zc - R)) - cap(R, a - (zc - R));
}

TEST(SlabVolume, KnownCapValues) {
  // d = 1, cap of height 1/4: pi (1/16)(3/2 - 1/4)/3 = 5 pi / 192
  EXPECT_NEAR(core::sphere_slab_volume(0, 1, 0.25, 10), 5 * kPi / 192, 1e-15);
  EXPECT_NEAR(core::sphere_cap_volume_below(0, 1, -0.25), 5 * kPi / 192, 1e-15);
  // the upper hemisphere, the whole sphere, nothing
  EXPECT_NEAR(core::sphere_slab_volume(3, 2, 3, 4), 2 * kPi / 3, 1e-14);
  EXPECT_NEAR(core::sphere_slab_volume(3, 2, -5, 5), 4 * kPi / 3, 1e-14);
  EXPECT_EQ(core::sphere_slab_volume(3, 2, 4, 6), 0.0);
  EXPECT_EQ(core::sphere_slab_volume(3, 2, 0, 2), 0.0);
  // a thin slab through the centre: pi R^2 h (1 - h^2 / (12 R^2)) for [-h/2, h/2]
  const double R = 0.5, h = 0.05;
  EXPECT_NEAR(core::sphere_slab_volume(1, 1, 1 - h / 2, 1 + h / 2),
              kPi * R * R * h * (1 - h * h / (12 * R * R)), 1e-16);
}

TEST(SlabVolume, RandomSlabsAgainstCaps) {
  test_support::Rng rng(11);
  for (int t = 0; t < 20000; ++t) {
    const double d = rng.uniform(0.05, 2.0);
    const double zc = rng.uniform(-1, 1);
    double a = rng.uniform(-2, 2), b = rng.uniform(-2, 2);
    if (a > b) std::swap(a, b);
    const double v = core::sphere_slab_volume(zc, d, a, b);
    ASSERT_NEAR(v, slab_by_caps(zc, d, a, b), 1e-13 * sphere_volume(d)) << "t = " << t;
    ASSERT_GE(v, 0.0);
  }
}

// Spheres straddling several slabs of a grid: every visited slab against the caps, the sum
// against the sphere volume, and the set of visited slabs against the slabs the sphere spans.
TEST(SlabVolume, GridStraddlingSeveralSlabs) {
  test_support::Rng rng(12);
  const double z_lo = -0.1, dz = 0.05;
  const int n = 400;  // up to z = 19.9
  std::vector<double> slabs(n);
  for (int t = 0; t < 5000; ++t) {
    const double d = rng.uniform(0.03, 3.0);
    const double zc = rng.uniform(z_lo + d / 2, 15.0);  // wholly inside the grid
    std::fill(slabs.begin(), slabs.end(), 0.0);
    int visited = 0, k_min = n, k_max = -1;
    core::for_each_slab_volume(zc, d, z_lo, dz, n, [&](int k, double v) {
      ++visited;
      k_min = std::min(k_min, k);
      k_max = std::max(k_max, k);
      slabs[k] += v;
    });
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double a = z_lo + k * dz, b = z_lo + (k + 1) * dz;
      ASSERT_NEAR(slabs[k], slab_by_caps(zc, d, a, b), 1e-13 * sphere_volume(d)) << t << " " << k;
      sum += slabs[k];
    }
    ASSERT_NEAR(sum, sphere_volume(d), 1e-13 * sphere_volume(d));
    const int expect_lo = static_cast<int>(std::floor((zc - d / 2 - z_lo) / dz));
    const int expect_hi = static_cast<int>(std::floor((zc + d / 2 - z_lo) / dz));
    ASSERT_GE(k_min, expect_lo);
    ASSERT_LE(k_max, expect_hi);
    ASSERT_GE(visited, expect_hi - expect_lo);  // all but possibly a zero-volume end slab
    ASSERT_GE(visited, static_cast<int>(d / dz) - 1);
  }
}

// The floor region: a sphere resting on the lowest edge keeps all its volume; one reaching
// below the grid keeps exactly the part above z_lo; one above the column top only its part below.
TEST(SlabVolume, FloorAndColumnTop) {
  const double z_lo = -0.1, dz = 0.05, d = 1;
  const int n = 100;  // top at 4.9
  std::vector<double> slabs(n, 0.0);
  core::add_sphere_to_slabs(z_lo + 0.5, d, z_lo, dz, n, slabs.data());
  double sum = 0;
  for (double v : slabs) sum += v;
  EXPECT_NEAR(sum, sphere_volume(d), 1e-15);
  EXPECT_NEAR(slabs[0], slab_by_caps(z_lo + 0.5, d, z_lo, z_lo + dz), 1e-16);

  std::fill(slabs.begin(), slabs.end(), 0.0);
  core::add_sphere_to_slabs(z_lo + 0.3, d, z_lo, dz, n, slabs.data(), 2.0);  // weight 2
  sum = 0;
  for (double v : slabs) sum += v;
  EXPECT_NEAR(sum, 2 * (sphere_volume(d) - cap(0.5, 0.2)), 1e-15);  // 0.2 below z_lo

  std::fill(slabs.begin(), slabs.end(), 0.0);
  const double top = z_lo + n * dz;
  core::add_sphere_to_slabs(top - 0.1, d, z_lo, dz, n, slabs.data());
  sum = 0;
  for (double v : slabs) sum += v;
  EXPECT_NEAR(sum, cap(0.5, 0.6), 1e-15);

  std::fill(slabs.begin(), slabs.end(), 0.0);
  core::add_sphere_to_slabs(top + 0.6, d, z_lo, dz, n, slabs.data());
  core::add_sphere_to_slabs(z_lo - 0.6, d, z_lo, dz, n, slabs.data());
  for (double v : slabs) EXPECT_EQ(v, 0.0);
}

// A sphere smaller than a slab, and edges through the sphere's poles.
TEST(SlabVolume, SmallSphereAndPoles) {
  const double z_lo = 0, dz = 0.5;
  std::vector<double> slabs(10, 0.0);
  core::add_sphere_to_slabs(1.25, 0.25, z_lo, dz, 10, slabs.data());
  EXPECT_NEAR(slabs[2], sphere_volume(0.25), 1e-16);
  std::fill(slabs.begin(), slabs.end(), 0.0);
  core::add_sphere_to_slabs(1.5, 1.0, z_lo, dz, 10, slabs.data());  // poles at edges 1 and 2
  EXPECT_NEAR(slabs[2], 2 * kPi / 24, 1e-15);
  EXPECT_NEAR(slabs[3], 2 * kPi / 24, 1e-15);
  EXPECT_EQ(slabs[1], 0.0);
  EXPECT_EQ(slabs[4], 0.0);
}

}  // namespace
