// Revised Enskog closures (Garzo & Dufty 1999); see closures.h and docs/CONTINUUM.md.
#include "hydro/closures.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hydro {

namespace {
constexpr double pi = std::numbers::pi;

double chi_cs(double phi) {
  return (1 - phi / 2) / ((1 - phi) * (1 - phi) * (1 - phi));
}
// d/dphi of (1 - phi/2)/(1 - phi)^3 = (5/2 - phi) / (1 - phi)^4
double chi_cs_slope(double phi) {
  const double u = 1 - phi;
  return (2.5 - phi) / (u * u * u * u);
}
}  // namespace

double material_density(const ClosureParams& c) {
  return c.rho_p > 0 ? c.rho_p : 6 / pi;
}

double contact_value(double phi, const ClosureParams& c) {
  if (phi < c.phi_f) return chi_cs(phi);
  return chi_cs(c.phi_f) * (c.phi_c - c.phi_f) / (c.phi_c - phi);
}

double contact_value_slope(double phi, const ClosureParams& c) {
  if (phi < c.phi_f) return chi_cs_slope(phi);
  const double u = c.phi_c - phi;
  return chi_cs(c.phi_f) * (c.phi_c - c.phi_f) / (u * u);
}

double sonine_c(double e) {
  return 32 * (1 - e) * (1 - 2 * e * e) / (81 - 17 * e + 30 * e * e * (1 - e));
}

double eta0(double T, const ClosureParams& c) {
  const double m = material_density(c) * pi * c.d * c.d * c.d / 6;
  return 5 * m / (16 * c.d * c.d) * std::sqrt(T / pi);
}

double kappa0(double T, const ClosureParams& c) {
  return 15.0 / 4.0 * eta0(T, c);
}

double pressure(double phi, double T, const ClosureParams& c) {
  return material_density(c) * phi * T * (1 + 2 * (1 + c.e) * phi * contact_value(phi, c));
}

LocalState evaluate(double phi, double T, const ClosureParams& c) {
  LocalState s;
  s.phi = phi;
  s.T = T;
  const double e = c.e, d = c.d, rho = material_density(c);
  const double chi = contact_value(phi, c), chip = contact_value_slope(phi, c);
  s.chi = chi;
  s.chi_slope = chip;
  const double pstar = 1 + 2 * (1 + e) * phi * chi;  // p / (n T m)
  s.p = rho * phi * T * pstar;
  s.p_T = rho * phi * pstar;
  s.p_phi = rho * T * (1 + 4 * (1 + e) * phi * chi + 2 * (1 + e) * phi * phi * chip);

  const double cs = sonine_c(e);
  const double zeta0s = 5.0 / 12.0 * chi * (1 - e * e) * (1 + 3 * cs / 32);
  const double nu_k = chi / 3 * (1 + e) * (1 + 33.0 / 16.0 * (1 - e) + (19 - 3 * e) / 1024 * cs);
  const double kappa_k =
      2.0 / 3.0 *
      (1 + 0.5 * (1 + pstar) * cs +
       0.6 * phi * chi * (1 + e) * (1 + e) * (2 * e - 1 + ((1 + e) / 2 - 5 / (3 * (1 + e))) * cs)) /
      (nu_k - 2 * zeta0s);
  const double kappa_s = kappa_k * (1 + 1.2 * phi * chi * (1 + e)) +
                         256.0 / 25.0 * (phi * phi / pi) * chi * (1 + e) * (1 + 7 * cs / 32);
  const double mu_k = 2 *
                      ((1 + phi * chip) * zeta0s * kappa_k +
                       (pstar / 3 + 2.0 / 3.0 * phi * (1 + e) * (chi + phi * chip)) * cs -
                       0.8 * phi * chi * (1 + phi * chip / 2) * (1 + e) *
                           (e * (1 - e) + 0.25 * (4.0 / 3.0 + e * (1 - e)) * cs)) /
                      (2 * nu_k - 3 * zeta0s);
  const double mu_s = c.mu_scale * mu_k * (1 + 1.2 * phi * chi * (1 + e));

  const double k0 = kappa0(T, c);
  const double n = 6 * phi / (pi * d * d * d);
  s.kappa_star = kappa_s;
  s.mu_star = mu_s;
  s.zeta_star = zeta0s;
  s.kappa = k0 * kappa_s;
  // mu_n = T kappa_0 mu* / n, so mu_n dn/dz = T kappa_0 mu* d ln(phi)/dz.
  s.mu_lnphi = T * k0 * mu_s;
  s.mu_phi = phi > 0 ? s.mu_lnphi / phi : 0;
  s.mu_n = phi > 0 ? s.mu_lnphi / n : 0;
  const double nu0 = 96 * phi * std::sqrt(T / pi) / (5 * d);
  s.zeta = zeta0s * nu0;
  s.sink = 1.5 * rho * phi * T * s.zeta;
  return s;
}

double phi_from_pressure(double p, double T, const ClosureParams& c, double guess) {
  if (!(p >= 0) || !(T > 0)) throw std::invalid_argument("phi_from_pressure: need p >= 0, T > 0");
  const double target = p / (material_density(c) * T);  // phi [1 + 2 (1 + e) phi chi]
  if (target == 0) return 0;
  const double a = 2 * (1 + c.e);
  auto f = [&](double x) { return x * (1 + a * x * contact_value(x, c)) - target; };
  auto fp = [&](double x) {
    return 1 + 2 * a * x * contact_value(x, c) + a * x * x * contact_value_slope(x, c);
  };
  double lo = 0, hi = c.phi_c;  // f(lo) < 0 < f(hi -> phi_c)
  double x = (guess > 0 && guess < c.phi_c) ? guess : std::min(target, 0.5 * c.phi_c);
  for (int it = 0; it < 200; ++it) {
    const double fx = f(x);
    if (fx == 0) return x;
    if (fx < 0)
      lo = x;
    else
      hi = x;
    double xn = x - fx / fp(x);
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::abs(xn - x) <= 1e-15 * x || hi - lo <= 1e-15 * hi) return xn;
    x = xn;
  }
  return x;
}

}  // namespace hydro
