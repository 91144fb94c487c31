// The LFO frequency's theory from a measured profile phi(z), T*(z) (docs/PHYSICS.md section 4,
// "The frequency's theory"): the bed (the paper's solid region, mass per base area m_s) floats on
// a gas layer of height h and mass per base area M_g, the material below a split height z_b.
// Two estimates of the bed's frequency:
//   omega_paper   sqrt(g rho_g / m_s), rho_g = M_g / h: the paper's omega_0^t = g rho_g / m_s,
//                 which has the dimension of a squared frequency, read as omega^2;
//   omega_spring  sqrt(k / m_s), k = (1/h^2) int_gas phi dp/dphi|_T* dz: the bed as a mass on
//                 the gas layer's isothermal compressibility under a uniform compression of the
//                 layer at fixed gas mass, with the Enskog pressure
//                 p = rho_p phi T* (1 + 2 (1 + e) phi chi(phi)) (hydro/closures.h);
//   omega_spring_ideal  the same with p = rho_p phi T* (k = (1/h^2) int_gas p dz; for a uniform
//                 layer k = p / h, the isothermal piston).
// Beside them the gas's mean Enskog pressure p_gas = (1/h) int_gas p dz and the mean load it
// carries in hydrostatic balance, p_load = (g/h) int_{z_floor}^{z_b} (mass per base area above z)
// dz: where
// p_gas falls short of p_load, the isotropic pressure of the measured (phi, T*) does not carry
// the bed (the vertical velocities of a driven gas are the larger ones).
// The split rules (SplitRule) find z_b on the profile smoothed over `split_smoothing`: a threshold
// crossing (the lowest height below the maximum where the smoothed phi reaches fraction x its
// maximum) or the steepest rise of the smoothed phi between its half-maximum crossing and its
// maximum (the bed's lower edge). No I/O; units of docs/PHYSICS.md section 1.
#pragma once
#include <span>
#include <string>
#include <vector>

namespace analysis {

struct SplitRule {
  enum class Kind { threshold, steepest_rise };
  std::string name;
  Kind kind = Kind::threshold;
  double fraction = 0.5;  // threshold rules: the crossing at fraction * phi_max, in (0, 1)
};

// The three rules coarsegrain evaluates: phi_half (threshold 1/2), phi_three_quarters
// (threshold 3/4) and steepest_rise.
std::vector<SplitRule> default_split_rules();

// A column profile on slabs k = 0 .. K-1 covering [z_lo + k dz, z_lo + (k+1) dz).
struct ColumnProfile {
  double z_lo = 0, dz = 0;
  std::span<const double> phi;  // packing fraction per slab, >= 0
  std::span<const double> T;    // T* per slab [g d_1], >= 0 (0 where no material)
  double g = 1;                 // gravity [g]
  double rho_p = 0;             // material density [m_1 / d_1^3], > 0
  double restitution = 1;       // e of the equation of state, in (0, 1]
  double d = 1;                 // particle diameter [d_1]: the equation of state is evaluated
                                // on phi smoothed over d (no slab thinner than a particle
                                // carries a local density)
  double split_smoothing = 1;   // [d_1] smoothing width of the split rules, >= 0
  double z_floor = 0;           // the gas layer's lower end: h = z_b - z_floor
  double mass_above = 0;        // mass per base area above the last slab [m_1 / d_1^2], >= 0
};

struct SplitValues {
  bool found = false;  // false: no such split (the other values are NaN)
  double z_b = 0, M_g = 0, rho_g = 0, m_s = 0, p_gas = 0, p_load = 0;
  double omega_paper = 0, omega_spring = 0, omega_spring_ideal = 0;
};

struct TheoryValues {
  double phi_max = 0, z_max = 0;    // maximum of the smoothed phi and its height (slab centre)
  std::vector<SplitValues> splits;  // one per rule, in order
};

// What is wrong with the profile or a rule ("" if nothing).
std::string check_column(const ColumnProfile& c, const std::vector<SplitRule>& rules);

// Evaluates every rule. Throws std::invalid_argument with check_column's message. A split is
// not found when the rule's height is not above both the lowest slab centre and z_floor, or
// phi is 0 everywhere; the spring values (p_gas, omega_spring) are NaN when the smoothed phi
// of a gas slab reaches the closures' random close packing (where p diverges).
TheoryValues frequency_theory(const ColumnProfile& c, const std::vector<SplitRule>& rules);

// The smoothing of the rules and of the equation of state: a running mean over n slabs, n the
// odd number nearest to w / dz (n = 1, no smoothing, for w < 2 dz), applied twice (a triangular
// kernel; each pass averages over the slabs inside the column only). Layering of period w is
// averaged out, and a step keeps its position and gets one steepest point.
std::vector<double> smooth_profile(std::span<const double> x, double dz, double w);

}  // namespace analysis
