#include "core/floor.h"

#include <cmath>
#include <numbers>

namespace core {

Floor::Floor(double A, double omega, double phase, double radius, double g)
    : A_(A), omega_(omega), phase_(phase), radius_(radius), g_(g) {
  bound_ = g_ + A_ * omega_ * omega_;
  tol_ = 2e-12 * radius_;
  set_epoch(0);
}

void Floor::set_epoch(double t_epoch) {
  const long double two_pi = 2 * std::numbers::pi_v<long double>;
  long double p = std::fmod(static_cast<long double>(omega_) * t_epoch + phase_, two_pi);
  if (p < 0) p += two_pi;
  phase0_ = static_cast<double>(p);
}

double Floor::z(double t) const {
  return A_ * std::sin(phase0_ + omega_ * t);
}
double Floor::v(double t) const {
  return A_ * omega_ * std::cos(phase0_ + omega_ * t);
}

double Floor::contact_time(double t0, double z0, double vz, double t_max) const {
  const double M = bound_;
  double h = 0;  // time since t0
  const double h_max = t_max - t0;
  while (h <= h_max) {
    ++iterations;
    const double t = t0 + h;
    const double f = z0 + vz * h - 0.5 * g_ * h * h - radius_ - z(t);
    const double fp = vz - g_ * h - v(t);
    if (f <= tol_) {
      if (fp < 0) return t;  // touching and approaching: the contact
      // Touching but separating: f' stays >= 0 for fp / M, so no root before that.
      h += std::max(fp / M, std::sqrt(2 * tol_ / M));
      continue;
    }
    // Largest step keeping the lower bound f + fp s - M s^2 / 2 non-negative.
    h += (fp + std::sqrt(fp * fp + 2 * M * f)) / M;
  }
  return kNever;
}

}  // namespace core
