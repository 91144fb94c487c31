// The S_d family: scaling a reference system S_1 to particle diameter d (docs/PHYSICS.md
// section 2). Units: lengths in d_1, time in sqrt(d_1/g), mass in m_1 (a particle of diameter d
// has m = d^3).
#pragma once
#include <stdexcept>
#include <string>

#include "core/floor.h"

namespace core {

// A parameter outside its allowed range; `key` names it, `what()` says the value and the range.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The hand-written reference system S_1 of one family (params/reference/<family>.json).
struct Reference {
  std::string family;
  double l = 5;  // base side l_1 [d_1]
  // The floor: vibrating (A_1, omega_1) or thermal (T_floor; A = omega = 0, no drive).
  FloorKind floor = FloorKind::vibrating;
  double A = 0.1;       // floor amplitude A_1 [d_1]
  double omega = 30;    // floor angular frequency omega_1 [sqrt(g/d_1)]
  double T_floor = 0;   // thermal floor temperature T_w [g d_1], d-invariant (not scaled)
  double r = 0.9;       // particle-particle restitution r_1
  double r_wall = 0.9;  // particle-floor restitution r_w,1 (default: equal to r)
  double F = 12;        // filling layers F_1 = N d^2 / l^2
  double t_c = 1e-5;    // TC-model contact duration t_c,1 [sqrt(d_1/g)]
  double g = 1;         // gravity [g]
  double z_top = 60;    // height of the profile column and cell grid [d_1], d-invariant
};

// One member S_d of the family with every derived number of docs/PHYSICS.md section 2.
struct ScaledSystem {
  double d = 1;
  long N = 0;           // N_d = F_d l_d^2 / d^2
  double l = 0;         // base side l_d
  double F = 0;         // filling layers F_d = F_1 / d
  double eps = 0;       // eps_d = (1 - r_1^2) d^2
  double r = 1;         // r_d = sqrt(1 - eps_d)
  double eps_wall = 0;  // same scaling for the floor
  double r_wall = 1;
  FloorKind floor = FloorKind::vibrating;
  double T_floor = 0;  // thermal: T_w, the same for every d
  double A = 0;        // A_d = A_1 d (0 with a thermal floor, as are omega, u_b, S_f, Gamma)
  double omega = 0;    // omega_d = omega_1 d^(-1/2)
  double t_c = 0;      // t_c,d = t_c,1 d
  double g = 1;
  double u_b = 0;         // A omega
  double S_f = 0;         // A^2 omega^2 / (g d), invariant
  double Gamma = 0;       // A omega^2 / g, invariant
  double N_per_area = 0;  // N / l^2, ~ d^-3
  double period = 0;      // 2 pi / omega; 0 without a drive (omega = 0)
  double mass = 0;        // d^3
};

// Scales `ref` to diameter d. base_override > 0 keeps the base side fixed at that value
// (the paper's Fig. 1 variant, l = 5 d_1) instead of l_d = l_1 d.
// Throws ParameterError when d <= 0, eps_d >= 1, N_d is not an integer or A_d >= d.
ScaledSystem scale_system(const Reference& ref, double d, double base_override = 0);

}  // namespace core
