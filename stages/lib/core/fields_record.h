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
};

}  // namespace core
