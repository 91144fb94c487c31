// The continuum (steady hydrodynamics) solution of one S_d in its two floor modes: the content of
// CONTINUUM.h5 (hydro/ solves it, io/continuum_h5.h reads and writes it). Layout and units:
// docs/FORMATS.md.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace core {

// The scalar results of one mode: the solver's boundary values and diagnostics, then the
// distances to the simulation over z >= 0 and (suffix _zd) over z >= d.
struct ContinuumNumbers {
  double phi0 = 0, p0 = 0, q0 = 0, J_wall = 0, wall_residual = 0, z_end = 0, p_end_rel = 0,
         q_end_rel = 0, mass_quadrature = 0, mass_error = 0, energy_residual = 0,
         min_well_posed = 0;
  double phi_L2 = 0, phi_Linf = 0, phi_rel_L2 = 0, T_L2 = 0, T_Linf = 0, T_rel_L2 = 0;
  double phi_L2_zd = 0, phi_Linf_zd = 0, phi_rel_L2_zd = 0, T_L2_zd = 0, T_Linf_zd = 0,
         T_rel_L2_zd = 0;
};

// Every ContinuumNumbers field by its attribute name, in the order the file lists them.
using ContinuumNumber = std::pair<const char*, double ContinuumNumbers::*>;
inline constexpr std::array<ContinuumNumber, 24> kContinuumNumbers = {{
    {"phi0", &ContinuumNumbers::phi0},
    {"p0", &ContinuumNumbers::p0},
    {"q0", &ContinuumNumbers::q0},
    {"J_wall", &ContinuumNumbers::J_wall},
    {"wall_residual", &ContinuumNumbers::wall_residual},
    {"z_end", &ContinuumNumbers::z_end},
    {"p_end_rel", &ContinuumNumbers::p_end_rel},
    {"q_end_rel", &ContinuumNumbers::q_end_rel},
    {"mass_quadrature", &ContinuumNumbers::mass_quadrature},
    {"mass_error", &ContinuumNumbers::mass_error},
    {"energy_residual", &ContinuumNumbers::energy_residual},
    {"min_well_posed", &ContinuumNumbers::min_well_posed},
    {"phi_L2", &ContinuumNumbers::phi_L2},
    {"phi_Linf", &ContinuumNumbers::phi_Linf},
    {"phi_rel_L2", &ContinuumNumbers::phi_rel_L2},
    {"T_L2", &ContinuumNumbers::T_L2},
    {"T_Linf", &ContinuumNumbers::T_Linf},
    {"T_rel_L2", &ContinuumNumbers::T_rel_L2},
    {"phi_L2_zd", &ContinuumNumbers::phi_L2_zd},
    {"phi_Linf_zd", &ContinuumNumbers::phi_Linf_zd},
    {"phi_rel_L2_zd", &ContinuumNumbers::phi_rel_L2_zd},
    {"T_L2_zd", &ContinuumNumbers::T_L2_zd},
    {"T_Linf_zd", &ContinuumNumbers::T_Linf_zd},
    {"T_rel_L2_zd", &ContinuumNumbers::T_rel_L2_zd},
}};

// One floor mode: "wall_input" (T(0) solved from the floor's energy input) or "floor_T" (T(0) =
// the simulation's floor temperature). Profiles on the FIELDS z grid, 0 below the floor.
struct ContinuumMode {
  std::string name, message, fallback_reason, end_reason, T_floor_source;
  bool converged = false;
  double mu_scale = 0, T_floor = 0;
  std::vector<double> z, phi, T, q;
  ContinuumNumbers numbers;
  std::int64_t n_compared = 0, outer_iterations = 0, inner_iterations = 0, integrations = 0;
};

struct ContinuumRecord {
  std::string code_version, fields, closures, method, wall_model, wall_density, comparison;
  double d = 0, l = 0, filling = 0, mask_phi = 0;
  std::int64_t N = 0;
  std::vector<ContinuumMode> modes;
};

}  // namespace core
