// The steady, flux-free granular Leidenfrost column in 1D (the paper's eqs. 3):
//   dp/dz = -rho_p phi g,   dq/dz = -I(phi, T),   q = -kappa dT/dz - mu_n dn/dz,
// with the closures of closures.h, on z >= 0 above a floor at z = 0 (its mean position).
// Boundary conditions:
//   mass:  the integral of phi over z equals the filling F = N pi d^3 / (6 l^2); because
//          hydrostatics integrates exactly, this is p(0) = rho_p g F, imposed at the floor;
//   top:   q -> 0 as z -> infinity (no energy leaves through the open top);
//   floor: either (floor_temperature) T(0) = a given value, or (wall_input) q(0) equals the
//          energy flux of a small-amplitude sinusoidally vibrating floor into a Maxwellian gas,
//          J = rho_w [ (1 + r_w) (u_b^2 / 2) sqrt(2 T0 / pi) - (1 - r_w^2) T0^(3/2) / sqrt(2 pi) ],
//          u_b = A omega, rho_w the mass density at the floor: p(0) / T0 (the hard-wall contact
//          theorem, default) or rho_p phi(0) (bulk). Derivation in docs/CONTINUUM.md.
// Method: shooting. The state (ln p, ln T, q) is integrated upward from the floor with an adaptive
// Dormand-Prince 5(4) Runge-Kutta; phi is recovered from (p, T) by inverting the equation of state,
// and (dphi/dz, dT/dz) from the 2x2 linear system [hydrostatics; heat flux] (Eigen). For a given
// T0, q(0) is bracketed and bisected: too large a q(0) makes T collapse to 0 at finite height with
// q > 0, too small a one makes q < 0 (q only decreases, so it never returns to 0); the limit is
// the solution with q -> 0 at the top. In wall_input mode an outer Brent iteration on ln T0 solves
// J_wall(T0) = q(0; T0). Units: docs/PHYSICS.md section 1 (lengths d_1, time sqrt(d_1/g),
// mass m_1).
#pragma once
#include <string>
#include <vector>

#include "core/fields_record.h"
#include "core/run_params.h"
#include "core/scaling.h"
#include "hydro/closures.h"

namespace hydro {

// One S_d as the continuum sees it.
struct ColumnSystem {
  double d = 1;        // diameter [d_1]
  double r = 1;        // particle-particle restitution
  double r_wall = 1;   // particle-floor restitution
  double g = 1;        // gravity [g]
  double filling = 0;  // F = integral of phi dz = N pi d^3 / (6 l^2) [d_1]
  double A = 0;        // floor amplitude [d_1]
  double omega = 0;    // floor angular frequency [sqrt(g/d_1)]
};

// From a RUN.json system section (leidenfrost scene), a scaled S_d, or the system a FIELDS.h5
// carries.
ColumnSystem column_system(const core::SystemParams& s);
ColumnSystem column_system(const core::ScaledSystem& s);
ColumnSystem column_system(const core::FieldsRecord& f);

enum class FloorModel { wall_input, floor_temperature };
enum class WallDensity { contact, bulk };
const char* floor_model_name(FloorModel m);
const char* wall_density_name(WallDensity w);

struct SolveOptions {
  FloorModel floor = FloorModel::wall_input;
  double T_floor = 0;  // floor_temperature mode: T(0) [g d_1]
  WallDensity wall_density = WallDensity::contact;
  double phi_f = 0.49, phi_c = 0.64;  // see ClosureParams
  double mu_scale = 1;                // see ClosureParams
  // When the solution with mu is not regular (the heat-flux system turns singular in the dense
  // bed, see solve_column), solve again with mu = 0 and record why in fallback_reason.
  bool mu_fallback = true;
  double rtol = 1e-10;   // Runge-Kutta relative tolerance per step
  double p_stop = 1e-9;  // the column ends where p < p_stop p(0)
  double z_max = 1e4;    // hard limit of the integration [d_1]
  double q_tol = 1e-13;  // relative width of the final q(0) bracket
  double T_tol = 1e-11;  // relative accuracy of T0 in wall_input mode
};

// The solution on the integrator's own nodes (accepted steps), z ascending from 0.
struct ColumnNodes {
  std::vector<double> z, phi, T, q, p;
  std::vector<double> dphi, dT, dq;  // derivatives d/dz at the nodes
};

struct ColumnSolution {
  bool converged = false;
  std::string message;  // why not, when not converged
  FloorModel floor = FloorModel::wall_input;
  double p0 = 0, phi0 = 0, T0 = 0,
         q0 = 0;               // floor values; q0 = energy input [m_1 g^(3/2) d_1^(-3/2)]
  double J_wall = 0;           // the wall model's flux at (phi0, T0) (both modes)
  double z_end = 0;            // where the integration of the final profile stopped
  std::string end_reason;      // "pressure" (p < p_stop p0), "z_max", "q<0", "T->0"
  double p_end_rel = 0;        // p(z_end) / p0: the mass fraction above z_end (converged: < 1e-5;
                               // sample_column continues it as an isothermal tail)
  double q_end_rel = 0;        // q(z_end) / q0: the top flux residual
  double wall_residual = 0;    // (q0 - J_wall) / J_wall (wall_input mode; 0 by construction there
                               // up to T_tol, informative in floor_temperature mode)
  double mass_quadrature = 0;  // integral of phi over the nodes (Hermite-Simpson) plus the tail
  double mass_error = 0;       // (mass_quadrature - F) / F
  double energy_residual = 0;  // (integral of I dz - q0) / q0: the global energy balance
  double min_well_posed =
      0;                     // min over nodes of det / (kappa p_phi): > 0 keeps the system solvable
  int outer_iterations = 0;  // wall_input: Brent steps on T0 (incl. bracketing)
  int inner_iterations = 0;  // q(0) bisection steps summed over all T0
  int integrations = 0;      // ODE integrations in total
  double mu_scale = 1;       // the mu scale of this solution (0 after a fallback)
  std::string fallback_reason;  // empty unless the mu = 0 fallback was used
  ColumnNodes nodes;
  ClosureParams closure;
  double g = 1;
};

// Solves the column; never throws for a physical failure (converged = false and message say
// why); throws std::invalid_argument for parameters out of range (non-positive d, filling, g, T,
// restitutions outside (0, 1], phi_f >= phi_c).
ColumnSolution solve_column(const ColumnSystem& sys, const SolveOptions& opt);

// The wall model's energy flux into the gas (see the header comment).
double wall_flux(double phi0, double T0, const ColumnSystem& sys, const SolveOptions& opt);

// The solution at heights z (any order): cubic Hermite between nodes; phi = T = q = 0 below the
// floor (z < 0); above z_end the isothermal dilute tail phi = phi_end exp(-g (z - z_end)/T_end).
struct ColumnSample {
  std::vector<double> phi, T, q;
};
ColumnSample sample_column(const ColumnSolution& s, const std::vector<double>& z);

// One-line descriptions of the closures, the method and the wall model, for the provenance of
// the continuum stage's outputs.
inline constexpr const char* kClosures =
    "Revised Enskog, Garzo & Dufty PRE 59, 5895 (1999), first Sonine approximation (as in MFIX "
    "GD_1999): p = rho_p phi T [1 + 2 (1 + e) phi chi], kappa = kappa_0 kappa*, "
    "mu_n = (T kappa_0 / n) mu*, I = (3/2) rho_p phi T zeta_0* nu_0; chi: Carnahan-Starling "
    "below phi_f = 0.49, chi_CS(phi_f) (phi_c - phi_f)/(phi_c - phi) above (phi_c = 0.64)";
inline constexpr const char* kMethod =
    "shooting from the floor on (ln p, ln T, q) with adaptive Dormand-Prince 5(4) (rtol 1e-10); "
    "p(0) = rho_p g F (mass); q(0) bracketed and bisected to 1e-13 so that q -> 0 at the top "
    "(too high: T -> 0 at finite z; too low: q < 0); wall_input: Brent on ln T(0) for "
    "q(0) = J_wall; the column ends where p < 1e-9 p(0)";
inline constexpr const char* kWall =
    "small-amplitude sinusoidal floor, Maxwellian gas at the floor, to O(u_b^2): "
    "J = rho_w [(1 + r_w)(u_b^2/2) sqrt(2 T0/pi) - (1 - r_w^2) T0^(3/2)/sqrt(2 pi)], "
    "u_b = A omega; rho_w = p(0)/T0 (contact theorem; --wall-density bulk: rho_p phi(0))";

}  // namespace hydro
