#include "core/floor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace core {

const char* floor_kind_name(FloorKind kind) {
  return kind == FloorKind::thermal ? "thermal" : "vibrating";
}

Floor::Floor(double A, double omega, double phase, double radius, double g, bool flat)
    : A_(A), omega_(omega), phase_(phase), radius_(radius), g_(g), flat_(flat) {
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

double Floor::flat_contact_time(double t0, double z0, double vz, double t_max) const {
  const double h0 = z0 - radius_;  // height above contact
  if (h0 <= tol_ && vz < 0) return t0;
  // Later root of h0 + vz s - g s^2 / 2 = 0 (cancellation-free when falling); a centre a
  // round-off below the plane gives disc slightly below vz^2, clamped.
  const double s = std::sqrt(std::max(0.0, vz * vz + 2 * g_ * h0));
  const double h = vz >= 0 || h0 <= 0 ? (vz + s) / g_ : 2 * h0 / (s - vz);
  return t0 + h <= t_max ? t0 + h : kNever;
}

double Floor::contact_time(double t0, double z0, double vz, double t_max) const {
  if (flat_) return flat_contact_time(t0, z0, vz, t_max);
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
