#include "core/scaling.h"

#include <cmath>
#include <numbers>

#include "core/number_text.h"

namespace core {

ScaledSystem scale_system(const Reference& ref, double d, double base_override) {
  if (!(d > 0) || !std::isfinite(d))
    throw ParameterError("d", "d = " + number_text(d) + " is not allowed: d must be in (0, inf)");
  ScaledSystem s;
  s.d = d;
  s.g = ref.g;
  s.l = base_override > 0 ? base_override : ref.l * d;
  s.F = ref.F / d;
  // N = F_d l^2 / d^2 exactly; a non-integer N would silently change the filling.
  const double n_exact = s.F * s.l * s.l / (d * d);
  const double n_round = std::round(n_exact);
  if (std::abs(n_exact - n_round) > 1e-9 * std::max(1.0, n_exact) || n_round < 1)
    throw ParameterError("d", "d = " + number_text(d) + " gives N_d = F_d l_d^2 / d^2 = " +
                                  number_text(n_exact) + ", which is not a positive integer");
  s.N = static_cast<long>(n_round);
  s.eps = (1 - ref.r * ref.r) * d * d;
  s.eps_wall = (1 - ref.r_wall * ref.r_wall) * d * d;
  if (s.eps >= 1)
    throw ParameterError("d", "d = " + number_text(d) + " gives eps_d = " + number_text(s.eps) +
                                  "; eps_d = (1 - r_1^2) d^2 must be below 1");
  if (s.eps_wall >= 1)
    throw ParameterError("d", "d = " + number_text(d) + " gives eps_wall_d = " +
                                  number_text(s.eps_wall) + "; it must be below 1");
  s.r = std::sqrt(1 - s.eps);
  s.r_wall = std::sqrt(1 - s.eps_wall);
  s.floor = ref.floor;
  if (ref.floor == FloorKind::thermal) {
    // No drive: whatever A and omega a Reference holds (its defaults) stay out of S_d.
    if (!(ref.T_floor > 0) || !std::isfinite(ref.T_floor))
      throw ParameterError("T_floor", "T_floor = " + number_text(ref.T_floor) +
                                          " is not allowed: it must be in (0, inf)");
    s.T_floor = ref.T_floor;  // d-invariant by design: T_w / T*_0 is the same in every S_d
  } else {
    s.A = ref.A * d;
    if (s.A >= d)
      throw ParameterError("A",
                           "A_d = " + number_text(s.A) + " must be below d = " + number_text(d));
    s.omega = ref.omega / std::sqrt(d);
  }
  s.t_c = ref.t_c * d;
  s.u_b = s.A * s.omega;
  s.S_f = s.A * s.A * s.omega * s.omega / (s.g * d);
  s.Gamma = s.A * s.omega * s.omega / s.g;
  s.N_per_area = static_cast<double>(s.N) / (s.l * s.l);
  s.period = s.omega > 0 ? 2 * std::numbers::pi / s.omega : 0;
  s.mass = d * d * d;
  return s;
}

}  // namespace core
