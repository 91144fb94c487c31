#include "core/slab_volume.h"

namespace core {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double sphere_slab_volume(double zc, double d, double a, double b) {
  const double R = 0.5 * d;
  const double ua = std::clamp(a - zc, -R, R);
  const double ub = std::clamp(b - zc, -R, R);
  if (ub <= ua) return 0;
  return kPi * (ub - ua) * (R * R - (ua * ua + ua * ub + ub * ub) / 3.0);
}

double sphere_cap_volume_below(double zc, double d, double h) {
  const double R = 0.5 * d;
  const double c = std::clamp(h - zc + R, 0.0, 2 * R);  // height of the cap below the plane
  return kPi * c * c * (3 * R - c) / 3.0;
}

void add_sphere_to_slabs(double zc, double d, double z_lo, double dz, int n, double* slabs,
                         double weight) {
  for_each_slab_volume(zc, d, z_lo, dz, n, [&](int k, double v) { slabs[k] += weight * v; });
}

}  // namespace core
