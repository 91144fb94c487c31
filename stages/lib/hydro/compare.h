// The continuum solution beside the simulation's coarse-grained profiles (docs/CONTINUUM.md):
// the floor temperature the floor_T mode starts from, and the distances between the profiles.
#pragma once
#include <vector>

#include "hydro/column.h"

namespace hydro {

// The simulation's floor temperature: the phi-weighted mean of T over the slabs next to the
// floor, centres in [0, z_hi] with z_hi = max(d/10, the first slab centre >= 0) (their volume
// belongs to the particles touching the floor, whose T the floor sets). ok = false when those
// slabs hold no particles or no temperature.
struct FloorTemperature {
  bool ok = false;
  double T = 0, z_hi = 0;
};
FloorTemperature floor_temperature(const std::vector<double>& z, const std::vector<double>& phi,
                                   const std::vector<double>& T, double d);

// Over the slabs z >= z_min where the simulation has phi >= mask_phi: RMS (L2), max (Linf) and
// relative (|delta|_2 / |sim|_2) differences of phi and T; n the slabs compared.
struct Distance {
  double phi_L2 = 0, phi_Linf = 0, phi_rel_L2 = 0, T_L2 = 0, T_Linf = 0, T_rel_L2 = 0;
  long n = 0;
};
Distance profile_distance(const std::vector<double>& z, const std::vector<double>& phi,
                          const std::vector<double>& T, const ColumnSample& s, double mask_phi,
                          double z_min);

}  // namespace hydro
