#include "claims/profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "claims/criteria.h"

namespace claims {

double interpolate(const Profile& p, double z, double outside, double* err) {
  const auto& Z = p.z;
  if (Z.empty() || z > Z.back() + 1e-9) {
    if (err) *err = 0;
    return outside;
  }
  if (z <= Z.front()) {
    if (err) *err = p.err.front();
    return p.y.front();
  }
  const auto it = std::upper_bound(Z.begin(), Z.end(), z);
  const auto k = static_cast<std::size_t>(it - Z.begin());
  if (k >= Z.size()) {
    if (err) *err = p.err.back();
    return p.y.back();
  }
  const double w = (z - Z[k - 1]) / (Z[k] - Z[k - 1]);
  if (err) *err = (1 - w) * p.err[k - 1] + w * p.err[k];
  return (1 - w) * p.y[k - 1] + w * p.y[k];
}

Distance profile_distance(const Profile& a, const Profile& ref, const std::vector<bool>* mask) {
  double s2 = 0, r2 = 0, var = 0, var4 = 0, num_var = 0, dmax = 0, rmax = 0;
  Distance d;
  for (std::size_t k = 0; k < ref.z.size(); ++k) {
    if (mask && !(*mask)[k]) continue;
    double ea = 0;
    const double va = interpolate(a, ref.z[k], 0.0, &ea);
    const double dk = va - ref.y[k];
    const double sk = ea * ea + ref.err[k] * ref.err[k];
    s2 += dk * dk;
    r2 += ref.y[k] * ref.y[k];
    var += sk;
    var4 += sk * sk;
    num_var += dk * dk * sk;
    dmax = std::max(dmax, std::abs(dk));
    rmax = std::max(rmax, std::abs(ref.y[k]));
    ++d.points;
  }
  if (d.points == 0 || !(r2 > 0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan, nan, d.points};
  }
  const double m = std::sqrt(r2);
  const double d2 = std::max(s2 - var, 0.0);
  const double sd = std::sqrt(4 * num_var + 2 * var4);
  d.l2_raw = std::sqrt(s2) / m;
  d.l2 = std::sqrt(d2) / m;
  d.l2_err = d2 > sd ? sd / (2 * std::sqrt(d2) * m) : std::sqrt(sd) / m;
  d.max = dmax / rmax;
  d.noise = std::sqrt(var) / m;
  return d;
}

std::vector<bool> dense_mask(const Profile& phi_a, const Profile& phi_ref) {
  std::vector<bool> m(phi_ref.z.size());
  for (std::size_t k = 0; k < m.size(); ++k)
    m[k] = phi_ref.y[k] >= kPhiMinForT && interpolate(phi_a, phi_ref.z[k], 0.0) >= kPhiMinForT;
  return m;
}

}  // namespace claims
