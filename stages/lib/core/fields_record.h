// The coarse-grained fields of one S_d (the content of FIELDS.h5; analysis/fields.h computes
// them, io/fields_h5.h reads and writes them). Layout and units: docs/FORMATS.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace core {

struct Quantity {
  double value = 0;
  double err = 0;  // max(err_seeds, err_blocks)
  double err_seeds = 0;
  double err_blocks = 0;
};

struct ProfileColumn {
  std::vector<double> value, err, err_seeds, err_blocks;
};

// Slab k of the merged grid covers [z_lo + k dz, z_lo + (k+1) dz); z holds the slab centres.
// T and u_z are 0 where no material was ever seen (phi = 0).
struct FieldProfiles {
  double z_lo = 0, dz = 0;
  int n_slabs = 0;
  int merge = 1;  // run slabs per slab
  std::vector<double> z;
  ProfileColumn phi, T, u_z;
};

// Time-averaged vertical momentum balance of the material whose centres lie above each edge
// z_edge (every merged-grid edge above the bottom one), per unit base area [m_1 g / d_1^2]:
//   kinetic      <sum_i m v_z^2 delta(z_i - z_edge)> / l^2, the two run slabs beside the edge
//   collisional  impulse carried upward across the edge by pair collisions / (time l^2)
//   weight       g (mass with centres above the edge, incl. above the column) / l^2
//   residual     kinetic + collisional - weight (0 in a steady state), residual_err its error.
// applies = 1 where the floor cannot touch material above the edge or in the run slab below it
// (z_edge > -z_lo + d/2 + dz_run, and -z_lo >= A).
struct HydrostaticCheck {
  std::vector<double> z_edge, kinetic, collisional, weight, residual, residual_err;
  std::vector<std::int64_t> applies;
  int n_checked = 0;    // edges with applies = 1 and weight >= 1% of N m g / l^2
  double max_pull = 0;  // max |residual| / residual_err over those edges
  double max_rel = 0;   // max |residual| / (N m g / l^2) over those edges
};

struct FieldTotals {
  Quantity I_d;             // D / (l^2 t_meas)          [m_1 g d_1 / (d_1^2 sqrt(d_1/g))]
  Quantity J_in;            // W / (l^2 t_meas)
  Quantity I_d_over_d;      // I_d / d
  Quantity T_tot;           // (1/3)(<v^2> - |<v>|^2) over all particles and samples [g d_1]
  Quantity I_d_over_dT;     // I_d / (d T*_tot)
  Quantity J_minus_I;       // J_in - I_d
  Quantity energy_closure;  // |J_in - I_d| / I_d, err = err(J_in - I_d) / I_d
  Quantity N_recovered;     // <sum_k phi_k l^2 dz / V_particle>_t
  double N_above_top = 0;   // <particles with centre above the column>_t
  double N = 0;
  double N_rel_error = 0;  // |N_recovered + N_above_top - N| / N
  double t_meas = 0;       // measured time summed over seeds
  int runs = 0;
  int blocks = 0;  // profile blocks over all seeds
};

// The totals I_d, J_in and T*_tot over the first and the second half of each seed's measurement
// window (analysis/fields.h; docs/PHYSICS.md section 4, "Steadiness by halves"), and their
// change = second - first. Each is computed per seed and then averaged over the seeds: err_seeds
// is the seeds' standard error (0 for one seed), err_blocks = sqrt(sum_r err_r^2) / R from each
// seed's blocked jackknife (64 chunks of the window for I_d and J_in, the profile blocks for
// T*_tot), err = max(err_seeds, err_blocks) as for the whole window. change_dof: the degrees of
// freedom of change.err, R - 1 when err_seeds sets it, else the Welch-Satterthwaite combination
// of the seeds' (jackknife bins - 1). NaN where a half has no data (a window too short to
// halve). In FIELDS.h5: attributes totals/<X>_first, <X>_second, <X>_change (each with _err,
// _err_seeds, _err_blocks) and <X>_change_dof, X = I_d, J_in, T_tot.
struct HalvesTotal {
  Quantity first, second, change;  // units of the whole-window total
  double change_dof = 0;
};

struct FieldHalves {
  bool present = false;  // false: read from a FIELDS.h5 written before the halves existed
  HalvesTotal I_d;       // [m_1 g d_1 / (d_1^2 sqrt(d_1/g))], as FieldTotals::I_d
  HalvesTotal J_in;      // as FieldTotals::J_in
  HalvesTotal T_tot;     // [g d_1], as FieldTotals::T_tot (halves by profile block)
};

// The LFO frequency's theory from the measured profile, for one gas/bed split rule
// (analysis/frequency_theory.h; docs/PHYSICS.md section 4, "The frequency's theory"). The gas is
// the material below the split height z_b, the bed (the paper's solid region) everything above
// it; the gas layer's height is h = z_b (above the floor's mean height z = 0). Every Quantity
// follows the error rule of the profiles (per-seed evaluation and a blocked jackknife). In
// FIELDS.h5: group frequency_theory, one entry per rule in each dataset named as the member
// (with _err, _err_seeds, _err_blocks twins); attributes rules (the names), smoothing,
// restitution, phi_max and z_max (with their error twins).
struct SplitTheory {
  std::string rule;     // "phi_half", "phi_three_quarters" or "steepest_rise"
  double fraction = 0;  // threshold / phi_max for the threshold rules, 0 for steepest_rise
  int found = 0;        // 1 if the pooled profile has such a split; else the values are NaN
  // [d_1] the split height, = the gas layer's height h
  Quantity z_b;
  // [m_1 / d_1^2] gas mass per base area, rho_p int_{z < z_b} phi dz
  Quantity M_g;
  // [m_1 / d_1^3] the gas density M_g / h
  Quantity rho_g;
  // [m_1 / d_1^2] bed mass per base area: above z_b, with the particles above the column
  Quantity m_s;
  // [m_1 g / d_1^2] (1/h) int_gas p(phi, T*) dz, the mean Enskog pressure of the gas
  Quantity p_gas;
  // [m_1 g / d_1^2] (g/h) int_0^{z_b} (mass per base area above z) dz, the mean load on the gas
  // in hydrostatic balance: what p_gas would be if the isotropic Enskog pressure carried the bed
  Quantity p_load;
  // [sqrt(g / d_1)] sqrt(g rho_g / m_s): the paper's omega_0^t read as a squared frequency
  Quantity omega_paper;
  // [sqrt(g / d_1)] sqrt(int_gas phi dp/dphi|_T* dz / (h^2 m_s)): the bed on the dense gas's
  // isothermal compressibility (Enskog-Carnahan-Starling p)
  Quantity omega_spring;
  // [sqrt(g / d_1)] the same spring with the ideal gas p = rho_p phi T*
  Quantity omega_spring_ideal;
};

struct FrequencyTheory {
  bool present = false;    // false: read from a FIELDS.h5 written before the theory existed
  double smoothing = 0;    // [d_1] width of the smoothing that finds z_b and phi_max, max(d, 1)
  double restitution = 0;  // [1] e of the equation of state (the runs' system.r)
  Quantity phi_max;        // [1] maximum of the smoothed phi(z)
  Quantity z_max;          // [d_1] its height
  std::vector<SplitTheory> splits;
};

// FIELDS.h5: the fields with the system they belong to. The system's restitutions and floor
// drive are those of the runs' RUN.json, so the continuum stage needs no RUN.json.
struct FieldsRecord {
  std::string code_version, error_rule;
  std::vector<std::string> inputs, seeds;  // the RUN.h5 files and their seeds (as text)
  double d = 0, l = 0, mass = 0, g = 0;
  std::int64_t N = 0;
  double r = 0, r_wall = 0, A = 0, omega = 0;  // RUN.json system.r, r_wall, floor.A, floor.omega
  double dz_run = 0;                           // the runs' slab height
  FieldProfiles profiles;
  HydrostaticCheck hydrostatic;
  FieldTotals totals;
  FieldHalves halves;         // steadiness: the totals by halves of the window
  FrequencyTheory frequency;  // the LFO frequency's theory from phi(z), T*(z)
};

}  // namespace core
