// The floors of the engine. The vibrating floor z_w(t) = A sin(omega t + phase): its exact
// contact search and its collision rule (this class). The thermal floor: a plane at rest at
// z = 0 whose contact search is this class's with A = 0 and `flat` (flat_contact_time: the
// closed-form root of a parabola on a plane at rest), and whose collision rule is the engine's
// re-emission from the wall Maxwellian of temperature T_w (Engine::process_thermal_floor;
// docs/PHYSICS.md section 3).
#pragma once
#include <cstdint>

#include "core/geometry.h"

namespace core {

// vibrating: the sinusoidal floor and its restitution r_wall; thermal: the plane at rest that
// re-emits every particle touching it with a velocity of the wall Maxwellian at T_w.
enum class FloorKind : std::uint8_t { vibrating, thermal };
const char* floor_kind_name(FloorKind kind);

class Floor {
 public:
  Floor() = default;
  // flat: the cheap approximation of the speed-error study: contacts with a plane fixed
  // at z = 0 that gives particles the exact floor's velocity (see contact_time and Engine).
  Floor(double A, double omega, double phase, double radius, double g, bool flat = false);
  // The plane at rest at z = 0 (the thermal floor's contact search): no drive, the flat
  // search, surface() = z() = v() = 0.
  static Floor at_rest(double radius, double g) { return Floor(0, 0, 0, radius, g, true); }

  // Re-bases local time: t_local = 0 is global time t_epoch. The phase is reduced modulo
  // 2 pi in long double, so z_w keeps full precision in long runs (t ~ 1e5, omega ~ 170).
  void set_epoch(double t_epoch);

  double z(double t) const;  // floor height at local time t (of the drive, also when flat)
  double v(double t) const;  // floor velocity at local time t
  double surface(double t) const { return flat_ ? 0 : z(t); }  // where spheres touch it
  bool flat() const { return flat_; }
  double A() const { return A_; }
  double omega() const { return omega_; }
  bool moving() const { return A_ > 0 && omega_ > 0; }

  // Earliest local time in [t0, t_max] at which a sphere centre on the parabola
  // z(t) = z0 + vz (t - t0) - g (t - t0)^2 / 2 touches the floor while approaching it, or kNever.
  // Guaranteed: f(t) = z(t) - radius - z_w(t) has |f''| <= g + A omega^2 = M, so stepping by the
  // largest h with f + f' h - M h^2/2 >= 0 never steps over a root; steps shrink quadratically
  // near a transversal root and the search ends when f < tol (gap below 1e-12 diameters).
  // Touching without approaching (grazing, or just after a collision) is not a contact.
  double contact_time(double t0, double z0, double vz, double t_max) const;

  // The floor's collision rule: the normal velocity after a contact at local time t of a
  // sphere arriving with vz, restitution rw, in the frame of the moving floor. Flat floor:
  // where the real floor would recede faster than the sphere falls, the rule would send it
  // down through the plane; it is reflected as by a floor at rest instead.
  double bounce(double t, double vz, double rw) const {
    const double vw = v(t);
    const double vz_new = vw - rw * (vz - vw);
    return flat_ && vz_new <= 0 ? -rw * vz : vz_new;
  }

  // Search iterations of all contact_time calls (for the benchmark and tests).
  mutable long iterations = 0;

 private:
  double A_ = 0, omega_ = 0, phase_ = 0, radius_ = 0.5, g_ = 1;
  double phase0_ = 0;  // omega t_epoch + phase, reduced to [0, 2 pi)
  double bound_ = 1;   // M = g + A omega^2
  double tol_ = 1e-12;
  bool flat_ = false;
  double flat_contact_time(double t0, double z0, double vz, double t_max) const;
};

}  // namespace core
