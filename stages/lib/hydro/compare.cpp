#include "hydro/compare.h"

#include <algorithm>
#include <cmath>

namespace hydro {

FloorTemperature floor_temperature(const std::vector<double>& z, const std::vector<double>& phi,
                                   const std::vector<double>& T, double d) {
  FloorTemperature f;
  f.z_hi = d / 10;
  for (std::size_t k = 0; k < z.size(); ++k)
    if (z[k] >= 0) {
      f.z_hi = std::max(f.z_hi, z[k]);
      break;
    }
  double sum = 0, wsum = 0;
  for (std::size_t k = 0; k < z.size(); ++k)
    if (z[k] >= 0 && z[k] <= f.z_hi && phi[k] > 0) sum += phi[k] * T[k], wsum += phi[k];
  f.ok = wsum > 0 && sum > 0;
  if (f.ok) f.T = sum / wsum;
  return f;
}

Distance profile_distance(const std::vector<double>& z, const std::vector<double>& phi,
                          const std::vector<double>& T, const ColumnSample& s, double mask_phi,
                          double z_min) {
  Distance d;
  double sp = 0, sT = 0, np = 0, nT = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (z[k] < z_min || phi[k] < mask_phi) continue;
    const double dp = s.phi[k] - phi[k], dT = s.T[k] - T[k];
    sp += dp * dp, sT += dT * dT, np += phi[k] * phi[k], nT += T[k] * T[k];
    d.phi_Linf = std::max(d.phi_Linf, std::abs(dp));
    d.T_Linf = std::max(d.T_Linf, std::abs(dT));
    ++d.n;
  }
  if (d.n > 0) {
    d.phi_L2 = std::sqrt(sp / static_cast<double>(d.n));
    d.T_L2 = std::sqrt(sT / static_cast<double>(d.n));
    d.phi_rel_L2 = std::sqrt(sp / np);
    d.T_rel_L2 = std::sqrt(sT / nT);
  }
  return d;
}

}  // namespace hydro
