// Revised Enskog closures for a monodisperse gas of smooth inelastic hard spheres: Garzo & Dufty,
// Phys. Rev. E 59, 5895 (1999), first Sonine approximation, in the form MFIX implements
// (model/calc_mu_s.f, GD_1999). Every formula is written out in docs/CONTINUUM.md.
//
// Units: docs/PHYSICS.md section 1 (d_1 = g = m_1 = 1, rho_p = 6/pi). `T` is the granular
// temperature per unit mass, Theta = kT/m = (1/3)(<v^2> - <v>^2) [g d_1]; `phi` the packing
// fraction; `d` the particle diameter [d_1]; `e` the particle-particle restitution. The particle
// mass is m = rho_p pi d^3 / 6 and the number density n = 6 phi / (pi d^3).
//
// Heat flux convention: q = -kappa dT/dz - mu_n dn/dz, energy per unit area and time.
#pragma once

namespace hydro {

// The pair correlation at contact chi = g_0(phi): Carnahan-Starling (1 - phi/2)/(1 - phi)^3 for
// phi < phi_f; above it the form that diverges at random close packing (Torquato, Phys. Rev. E
// 51, 3170 (1995)): chi = chi_CS(phi_f) (phi_c - phi_f)/(phi_c - phi), phi_f <= phi < phi_c.
struct ClosureParams {
  double e = 1;         // particle-particle restitution, 0 < e <= 1
  double d = 1;         // diameter [d_1]
  double rho_p = 0;     // material density [m_1 / d_1^3]; 0 means 6/pi (docs/PHYSICS.md section 1)
  double phi_f = 0.49;  // freezing packing fraction: CS below, the diverging form above
  double phi_c = 0.64;  // random close packing, where chi diverges
  double mu_scale = 1;  // multiplies the Garzo-Dufty mu (1: as published; 0: the dn/dz heat
                        // flux neglected, as in most Leidenfrost continuum models)
};

// The value used for rho_p (6/pi when params.rho_p is 0).
double material_density(const ClosureParams& c);

// chi(phi) and d chi / d phi. phi must be in [0, phi_c).
double contact_value(double phi, const ClosureParams& c);
double contact_value_slope(double phi, const ClosureParams& c);

// Garzo-Dufty c* (the Sonine coefficient of the homogeneous cooling state, a_2):
// c* = 32 (1 - e)(1 - 2 e^2) / (81 - 17 e + 30 e^2 (1 - e)).
double sonine_c(double e);

// Everything the column equations need at one state (phi, T).
struct LocalState {
  double phi = 0, T = 0;
  double chi = 0, chi_slope = 0;  // chi and d chi / d phi
  double p = 0;         // pressure rho_p phi T [1 + 2 (1 + e) phi chi]          [m_1 g / d_1^2]
  double p_phi = 0;     // d p / d phi at fixed T
  double p_T = 0;       // d p / d T at fixed phi (= p / T)
  double kappa = 0;     // thermal conductivity: coefficient of -dT/dz in q
  double mu_n = 0;      // coefficient of -dn/dz in q (Garzo-Dufty mu = (T kappa_0 / n) mu*)
  double mu_phi = 0;    // coefficient of -dphi/dz in q: mu_n dn/dphi = mu_n 6 / (pi d^3)
  double mu_lnphi = 0;  // coefficient of -d ln(phi)/dz in q: phi mu_phi = T kappa_0 mu* (finite
                        // as phi -> 0, where mu_n and mu_phi diverge for e < 1)
  double sink = 0;      // energy dissipated per unit volume and time, I = (3/2) rho_p phi T zeta
  double zeta = 0;      // cooling rate zeta = zeta_0* nu_0 [1 / time]
  double kappa_star = 0, mu_star = 0, zeta_star = 0;  // the reduced coefficients
};

// Evaluates every closure at (phi, T); phi in [0, phi_c), T > 0.
LocalState evaluate(double phi, double T, const ClosureParams& c);

// The pressure alone, and its inverse in phi at fixed T: the phi in [0, phi_c) with
// pressure(phi, T) = p (p >= 0, T > 0); safeguarded Newton, relative accuracy ~1e-14.
double pressure(double phi, double T, const ClosureParams& c);
double phi_from_pressure(double p, double T, const ClosureParams& c, double guess = -1);

// Reference (dilute, elastic) values: eta_0 = (5 m / (16 d^2)) sqrt(T / pi),
// kappa_0 = (15/4) eta_0 = (75 m / (64 d^2)) sqrt(T / pi), the first Sonine Chapman-Enskog
// values; nu_0 = n T m / eta_0 = 96 phi sqrt(T / pi) / (5 d).
double eta0(double T, const ClosureParams& c);
double kappa0(double T, const ClosureParams& c);

}  // namespace hydro
