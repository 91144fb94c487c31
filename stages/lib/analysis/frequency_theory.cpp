#include "analysis/frequency_theory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/number_text.h"
#include "hydro/closures.h"

namespace analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double x) {
  return core::number_text(x, 12);
}

bool finite_nonnegative(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && x >= 0; });
}

// One pass of the running mean over n = 2m + 1 slabs, truncated at the column's ends.
std::vector<double> box_mean(std::span<const double> x, std::size_t m) {
  const std::size_t K = x.size();
  std::vector<double> out(K, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    const std::size_t lo = k >= m ? k - m : 0, hi = std::min(K - 1, k + m);
    double s = 0;
    for (std::size_t j = lo; j <= hi; ++j) s += x[j];
    out[k] = s / static_cast<double>(hi - lo + 1);
  }
  return out;
}

struct Profile {
  const ColumnProfile& c;
  std::vector<double> split_phi;  // smoothed over split_smoothing: finds z_b and phi_max
  std::vector<double> eos_phi;    // smoothed over d: where the equation of state is evaluated
  std::size_t k_max = 0;
  double centre(std::size_t k) const { return c.z_lo + (static_cast<double>(k) + 0.5) * c.dz; }
};

// The lowest slab k <= k_max whose smoothed phi reaches thr, or 0 if the first one already does
// (no gas below it): then z_b lies between the centres of k - 1 and k.
std::size_t first_reaching(const Profile& p, double thr) {
  std::size_t k = 0;
  while (k < p.k_max && p.split_phi[k] < thr) ++k;
  return k;
}

double threshold_height(const Profile& p, double fraction) {
  const auto& S = p.split_phi;
  const double thr = fraction * S[p.k_max];
  const std::size_t k = first_reaching(p, thr);
  if (k == 0) return kNaN;
  return p.centre(k - 1) + p.c.dz * (thr - S[k - 1]) / (S[k] - S[k - 1]);
}

// The steepest rise of the smoothed phi between its half-maximum crossing and its maximum, at
// the vertex of the parabola through the three differences around the largest one.
double steepest_rise_height(const Profile& p) {
  const auto& S = p.split_phi;
  const std::size_t k_half = first_reaching(p, 0.5 * S[p.k_max]);
  if (k_half == 0) return kNaN;
  std::size_t best = k_half - 1;
  auto rise = [&](std::size_t j) { return S[j + 1] - S[j]; };
  for (std::size_t j = k_half - 1; j + 1 <= p.k_max; ++j)
    if (rise(j) > rise(best)) best = j;
  double shift = 0;
  if (best >= 1 && best + 2 < S.size()) {
    const double a = rise(best - 1), b = rise(best), c = rise(best + 1);
    const double curv = a - 2 * b + c;
    if (curv < 0) shift = std::clamp(0.5 * (a - c) / curv, -0.5, 0.5);
  }
  return p.centre(best) + p.c.dz * (0.5 + shift);
}

SplitValues not_found() {
  return {false, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
}

// The masses and the gas integrals for a split at z_b.
SplitValues evaluate_split(const Profile& p, double z_b) {
  const auto& c = p.c;
  if (!std::isfinite(z_b) || !(z_b > c.z_floor)) return not_found();
  hydro::ClosureParams cp;
  cp.e = c.restitution;
  cp.d = c.d;
  cp.rho_p = c.rho_p;
  double gas = 0, bed = 0, I_p = 0, I_k = 0, I_ideal = 0, I_load = 0;
  bool eos_ok = true;
  for (std::size_t k = c.phi.size(); k-- > 0;) {  // from the top: `bed + gas` is the phi above
    const double lo = c.z_lo + static_cast<double>(k) * c.dz;
    const double w = std::clamp(z_b - lo, 0.0, c.dz);  // the slab's part below z_b
    bed += (c.dz - w) * c.phi[k];
    // the load at the middle of the slab's gas part above the floor's mean height (midpoint
    // rule): below it the floor is there half the time and the time-averaged load is not the
    // load on the gas
    const double w_load = std::max(0.0, std::min(z_b, lo + c.dz) - std::max(c.z_floor, lo));
    I_load += w_load * (bed + gas + 0.5 * w_load * c.phi[k]);
    gas += w * c.phi[k];
    const double phi = p.eos_phi[k], T = c.T[k];
    if (w <= 0 || !(phi > 0) || !(T > 0)) continue;  // no gas here: no pressure
    if (phi >= cp.phi_c) {
      eos_ok = false;
      continue;
    }
    const auto st = hydro::evaluate(phi, T, cp);
    I_p += w * st.p;
    I_k += w * phi * st.p_phi;
    I_ideal += w * c.rho_p * phi * T;
  }
  SplitValues v;
  v.found = true;
  v.z_b = z_b;
  v.M_g = c.rho_p * gas;
  v.m_s = c.rho_p * bed + c.mass_above;
  if (!(v.m_s > 0)) return not_found();  // nothing floats on this gas
  const double h = z_b - c.z_floor;
  v.rho_g = v.M_g / h;
  v.omega_paper = std::sqrt(c.g * v.rho_g / v.m_s);
  v.omega_spring_ideal = std::sqrt(I_ideal / (h * h * v.m_s));
  v.p_load = c.g * (c.rho_p * I_load / h + c.mass_above);
  v.p_gas = eos_ok ? I_p / h : kNaN;
  v.omega_spring = eos_ok ? std::sqrt(I_k / (h * h * v.m_s)) : kNaN;
  return v;
}

}  // namespace

std::vector<SplitRule> default_split_rules() {
  return {{"phi_half", SplitRule::Kind::threshold, 0.5},
          {"phi_three_quarters", SplitRule::Kind::threshold, 0.75},
          {"steepest_rise", SplitRule::Kind::steepest_rise, 0.0}};
}

std::vector<double> smooth_profile(std::span<const double> x, double dz, double w) {
  const double m = std::round((w / dz - 1) / 2);
  const auto half = static_cast<std::size_t>(std::clamp(m, 0.0, static_cast<double>(x.size())));
  if (half == 0) return {x.begin(), x.end()};
  return box_mean(box_mean(x, half), half);
}

std::string check_column(const ColumnProfile& c, const std::vector<SplitRule>& rules) {
  const std::size_t K = c.phi.size();
  if (K < 1) return "phi: no slabs";
  if (c.T.size() != K)
    return "T: " + std::to_string(c.T.size()) + " slabs, phi has " + std::to_string(K);
  if (!(c.dz > 0) || !std::isfinite(c.dz)) return "dz = " + num(c.dz) + ": must be > 0";
  if (!std::isfinite(c.z_lo) || !std::isfinite(c.z_floor))
    return "z_lo = " + num(c.z_lo) + ", z_floor = " + num(c.z_floor) + ": must be finite";
  if (!finite_nonnegative(c.phi)) return "phi: every value must be finite and >= 0";
  if (!finite_nonnegative(c.T)) return "T: every value must be finite and >= 0";
  if (!(c.g > 0) || !std::isfinite(c.g)) return "g = " + num(c.g) + ": must be > 0";
  if (!(c.rho_p > 0) || !std::isfinite(c.rho_p)) return "rho_p = " + num(c.rho_p) + ": must be > 0";
  if (!(c.restitution > 0 && c.restitution <= 1))
    return "restitution = " + num(c.restitution) + ": must be in (0, 1]";
  if (!(c.d > 0) || !std::isfinite(c.d)) return "d = " + num(c.d) + ": must be > 0";
  if (!(c.split_smoothing >= 0) || !std::isfinite(c.split_smoothing))
    return "split_smoothing = " + num(c.split_smoothing) + ": must be >= 0";
  if (!(c.mass_above >= 0) || !std::isfinite(c.mass_above))
    return "mass_above = " + num(c.mass_above) + ": must be >= 0";
  for (const auto& r : rules) {
    if (r.name.empty()) return "split rule: a rule without a name";
    if (r.kind == SplitRule::Kind::threshold && !(r.fraction > 0 && r.fraction < 1))
      return "split rule " + r.name + ": fraction = " + num(r.fraction) + ": must be in (0, 1)";
  }
  return "";
}

TheoryValues frequency_theory(const ColumnProfile& c, const std::vector<SplitRule>& rules) {
  if (auto m = check_column(c, rules); !m.empty())
    throw std::invalid_argument("frequency_theory: " + m);
  Profile p{c, smooth_profile(c.phi, c.dz, c.split_smoothing), smooth_profile(c.phi, c.dz, c.d)};
  const auto& S = p.split_phi;
  p.k_max = static_cast<std::size_t>(std::max_element(S.begin(), S.end()) - S.begin());
  TheoryValues out;
  out.phi_max = S[p.k_max];
  out.z_max = p.centre(p.k_max);
  for (const auto& r : rules) {
    if (!(out.phi_max > 0)) {
      out.splits.push_back(not_found());
      continue;
    }
    const double z_b = r.kind == SplitRule::Kind::threshold ? threshold_height(p, r.fraction)
                                                            : steepest_rise_height(p);
    out.splits.push_back(evaluate_split(p, z_b));
  }
  return out;
}

}  // namespace analysis
