// Equilibrium elastic hard spheres in the box scene: pressure and collision rate.
//
// N = 500 (FCC 4 * 5^3 start, melted during t_eq), kT = 1, packing fractions 0.1, 0.2, 0.3, 0.45.
// Z = PV / (N kT) from the collisional virial and the collision rate per particle are computed
// from Simulation::box_ticks() exactly as stages/simulate/main.cpp does, with block-averaged
// standard errors (analysis::mean_blocked) over ticks of 0.25 time units.
//
// References:
// - Carnahan & Starling, J. Chem. Phys. 51, 635 (1969): Z_CS = (1 + phi + phi^2 - phi^3) / (1 -
// phi)^3.
//   Against MD (Kolafa, Labik & Malijevsky, PCCP 6, 2335 (2004), whose fit
//   Z = (1 + phi + phi^2 - 2/3 (phi^3 + phi^4)) / (1 - phi)^3 reproduces their data to ~1e-4)
//   CS lies below the simulation data by 0.01% at phi = 0.1, 0.1% at 0.3 and 0.2% at 0.45. Our
//   tolerance: 4 standard errors plus 0.5% for phi <= 0.3 and plus 2% at phi = 0.45 (finite-N
//   and start-up effects of a short run with N = 500 included).
// - Enskog collision rate with the CS contact value g(sigma) = (1 - phi/2) / (1 - phi)^3:
//   rate = 4 sqrt(pi) n sigma^2 g(sigma) sqrt(kT/m), n = 6 phi / (pi sigma^3). Same tolerance.
// - The exact equilibrium identity Z - 1 = (sqrt(pi) sigma / 6) sqrt(m / kT) * rate (each
//   elastic collision adds m sigma |v_n| to the virial and the collision-weighted mean of |v_n|
//   is sqrt(pi kT / m)): within 4 standard errors plus 1/N. With zero total momentum the pair
//   relative velocity has variance 2 kT' / m with kT' = 2K / (3 (N - 1)), so with kT = 2K/(3N)
//   the right side carries the factor sqrt(N / (N - 1)) (0.1% at N = 500); 1/N covers the
//   remaining microcanonical corrections.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/statistics.h"
#include "core/simulation.h"
#include "run_params_util.h"

namespace {

struct BoxResult {
  analysis::Estimate Z, rate, identity;  // identity: (Z - 1) / [(sqrt(pi)/6) sqrt(m/kT) rate]
  double kT = 0;
};

BoxResult run_box(double phi, double t_meas, std::uint64_t seed) {
  auto p = enginetest::box_params(500, phi, 1, 0, seed);
  p.run.t_eq = 10;
  p.run.t_meas = t_meas;
  p.run.dt_tick = 0.25;
  core::Simulation sim(p, "{}");
  EXPECT_TRUE(sim.run({}));
  const auto& b = sim.box_ticks();
  const double N = static_cast<double>(p.system.N), m = 1, sigma = 1;
  std::vector<double> z, rate, ident;
  double kT_sum = 0;
  for (std::size_t k = 0; k < b.duration.size(); ++k) {
    // As stages/simulate/main.cpp: Z = 1 + virial / (2 K t), rate = 2 pairs / (N t).
    z.push_back(1 + b.virial[k] / (2 * b.kinetic[k] * b.duration[k]));
    rate.push_back(2 * b.pairs[k] / (N * b.duration[k]));
    const double kT = 2 * b.kinetic[k] / (3 * N);
    kT_sum += kT;
    ident.push_back((z.back() - 1) / (std::sqrt(M_PI) * sigma / 6 * std::sqrt(m / kT) *
                                      rate.back() * std::sqrt(N / (N - 1))));
  }
  BoxResult r;
  r.Z = analysis::mean_blocked(z);
  r.rate = analysis::mean_blocked(rate);
  r.identity = analysis::mean_blocked(ident);
  r.kT = kT_sum / static_cast<double>(b.duration.size());
  // Elastic: the kinetic energy is conserved exactly (up to round-off).
  EXPECT_NEAR(r.kT, 1.0, 1e-12);
  return r;
}

void check_phi(double phi, double t_meas, double systematic) {
  const auto r = run_box(phi, t_meas, 3);
  const double z_cs = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
  const double g_cs = (1 - phi / 2) / std::pow(1 - phi, 3);
  const double n = 6 * phi / M_PI;
  const double rate_e = 4 * std::sqrt(M_PI) * n * g_cs * std::sqrt(r.kT);
  std::printf(
      "phi = %.2f: Z = %.4f +- %.4f (CS %.4f, %+.2f%%), rate = %.4f +- %.4f (Enskog-CS "
      "%.4f, %+.2f%%), identity ratio %.5f +- %.5f\n",
      phi, r.Z.value, r.Z.err, z_cs, 100 * (r.Z.value / z_cs - 1), r.rate.value, r.rate.err, rate_e,
      100 * (r.rate.value / rate_e - 1), r.identity.value, r.identity.err);
  // The errors must be small enough for the comparison to mean something.
  EXPECT_LT(r.Z.err, 0.01 * z_cs);
  EXPECT_LT(r.rate.err, 0.01 * rate_e);
  EXPECT_NEAR(r.Z.value, z_cs, 4 * r.Z.err + systematic * z_cs);
  EXPECT_NEAR(r.rate.value, rate_e, 4 * r.rate.err + systematic * rate_e);
  EXPECT_NEAR(r.identity.value, 1.0, 4 * r.identity.err + 1.0 / 500);
}

// Run lengths give ~1e5 collisions each.
TEST(EquilibriumHardSpheres, Phi010) {
  check_phi(0.10, 200, 0.005);
}
TEST(EquilibriumHardSpheres, Phi020) {
  check_phi(0.20, 80, 0.005);
}
TEST(EquilibriumHardSpheres, Phi030) {
  check_phi(0.30, 40, 0.005);
}
TEST(EquilibriumHardSpheres, Phi045) {
  check_phi(0.45, 20, 0.02);
}

}  // namespace
