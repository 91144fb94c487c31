// Closures (stages/lib/hydro/closures.h) against their known limits: the dilute ideal gas, the
// elastic limit, Chapman-Enskog dilute transport, Carnahan-Starling, the Enskog sink written
// in its Jenkins-Savage form, the contact value above freezing, and the equation-of-state inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hydro/closures.h"

namespace {

constexpr double pi = std::numbers::pi;

hydro::ClosureParams params(double e, double d) {
  hydro::ClosureParams c;
  c.e = e;
  c.d = d;
  return c;
}

TEST(HydroClosures, DiluteLimitIsTheIdealGas) {
  // p = n m T = rho_p phi T as phi -> 0, for any e and d
  for (double e : {0.5, 0.9, 1.0})
    for (double d : {1.0, 0.25}) {
      const auto c = params(e, d);
      const double phi = 1e-8, T = 3.7;
      const auto s = hydro::evaluate(phi, T, c);
      const double n = 6 * phi / (pi * d * d * d), m = 6 / pi * pi * d * d * d / 6;
      EXPECT_NEAR(s.p / (n * m * T), 1.0, 1e-7);
      EXPECT_NEAR(s.p_T, s.p / T, 1e-12 * s.p / T);
    }
}

TEST(HydroClosures, ElasticDiluteConductivityIsChapmanEnskog) {
  // first Sonine Chapman-Enskog: kappa = (75/64) (k_B / d^2) sqrt(kT/(pi m)); per unit mass
  // temperature T = kT/m this is (75 m / (64 d^2)) sqrt(T / pi)
  for (double d : {2.0, 1.0, 0.0625})
    for (double T : {0.1, 5.0}) {
      const auto c = params(1.0, d);
      const auto s = hydro::evaluate(1e-9, T, c);
      const double m = d * d * d;  // docs/PHYSICS.md section 1: rho_p = 6/pi, m = d^3
      const double kappa_ce = 75 * m / (64 * d * d) * std::sqrt(T / pi);
      EXPECT_NEAR(s.kappa / kappa_ce, 1.0, 1e-7) << "d " << d << " T " << T;
      EXPECT_NEAR(s.kappa_star, 1.0, 1e-7);
      // and the viscosity reference eta_0 = (5/16) sqrt(m kT / pi) / d^2
      EXPECT_NEAR(hydro::eta0(T, c), 5.0 / 16 * std::sqrt(m * m * T / pi) / (d * d), 1e-12);
    }
}

TEST(HydroClosures, ElasticLimitHasNoCoolingAndNoDensityGradientFlux) {
  for (double phi : {0.01, 0.3, 0.55, 0.62}) {
    const auto s = hydro::evaluate(phi, 2.0, params(1.0, 1.0));
    EXPECT_EQ(s.zeta, 0.0);
    EXPECT_EQ(s.sink, 0.0);
    EXPECT_EQ(s.mu_star, 0.0);
    EXPECT_EQ(s.mu_n, 0.0);
    EXPECT_GT(s.kappa, 0.0);
  }
  EXPECT_EQ(hydro::sonine_c(1.0), 0.0);
}

TEST(HydroClosures, ElasticPressureIsCarnahanStarling) {
  // e = 1: 1 + 4 phi chi_CS = (1 + phi + phi^2 - phi^3)/(1 - phi)^3 (below freezing)
  for (double phi : {0.05, 0.2, 0.35, 0.48}) {
    const double Z = hydro::pressure(phi, 1.0, params(1.0, 1.0)) / (6 / pi * phi);
    const double cs = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
    EXPECT_NEAR(Z, cs, 1e-12 * cs) << phi;
  }
}

TEST(HydroClosures, SinkIsTheEnskogDissipationRate) {
  // I = (12 / sqrt(pi)) (1 - e^2) rho_p phi^2 chi T^(3/2) / d (1 + 3 c*/32), an independent
  // form (Jenkins-Savage/Lun with the Garzo-Dufty Sonine factor) of (3/2) rho_p phi T zeta
  for (double e : {0.49, 0.9, 0.99})
    for (double phi : {0.01, 0.3, 0.6}) {
      const double d = 0.5, T = 1.3;
      const auto c = params(e, d);
      const auto s = hydro::evaluate(phi, T, c);
      const double chi = hydro::contact_value(phi, c);
      const double I = 12 / std::sqrt(pi) * (1 - e * e) * (6 / pi) * phi * phi * chi *
                       std::pow(T, 1.5) / d * (1 + 3 * hydro::sonine_c(e) / 32);
      EXPECT_NEAR(s.sink / I, 1.0, 1e-12);
      EXPECT_GT(s.sink, 0.0);
    }
  // c* at e = 0.9 (Garzo-Dufty): 32 (0.1)(1 - 1.62) / (81 - 15.3 + 2.43)
  EXPECT_NEAR(hydro::sonine_c(0.9), 32 * 0.1 * (1 - 1.62) / (81 - 15.3 + 2.43), 1e-15);
}

TEST(HydroClosures, ContactValueIsContinuousAtFreezingAndDivergesAtClosePacking) {
  const auto c = params(0.9, 1.0);
  const double below = hydro::contact_value(c.phi_f - 1e-12, c);
  const double above = hydro::contact_value(c.phi_f, c);
  EXPECT_NEAR(below, above, 1e-9 * above);
  EXPECT_NEAR(above, (1 - 0.49 / 2) / std::pow(0.51, 3), 1e-12);
  // chi (phi_c - phi) is constant above freezing
  for (double phi : {0.5, 0.6, 0.63, 0.6399})
    EXPECT_NEAR(hydro::contact_value(phi, c) * (c.phi_c - phi), above * (c.phi_c - c.phi_f), 1e-12);
  // slopes by central differences on both branches
  for (double phi : {0.2, 0.45, 0.55, 0.62}) {
    const double h = 1e-6;
    const double fd =
        (hydro::contact_value(phi + h, c) - hydro::contact_value(phi - h, c)) / (2 * h);
    EXPECT_NEAR(hydro::contact_value_slope(phi, c) / fd, 1.0, 1e-6) << phi;
  }
}

TEST(HydroClosures, PressureDerivativeMatchesFiniteDifferences) {
  const auto c = params(0.9, 1.0);
  for (double phi : {0.05, 0.3, 0.52, 0.62}) {
    const double T = 0.7, h = 1e-7;
    const auto s = hydro::evaluate(phi, T, c);
    const double fd = (hydro::pressure(phi + h, T, c) - hydro::pressure(phi - h, T, c)) / (2 * h);
    EXPECT_NEAR(s.p_phi / fd, 1.0, 1e-6) << phi;
  }
}

TEST(HydroClosures, EquationOfStateInverse) {
  const auto c = params(0.9, 1.0);
  for (double phi : {1e-10, 1e-3, 0.2, 0.49, 0.5, 0.6, 0.639, 0.6399999})
    for (double T : {0.01, 1.0, 30.0}) {
      const double p = hydro::pressure(phi, T, c);
      EXPECT_NEAR(hydro::phi_from_pressure(p, T, c), phi, 1e-12 * phi + 1e-15) << phi << " " << T;
      EXPECT_NEAR(hydro::phi_from_pressure(p, T, c, 0.3), phi, 1e-12 * phi + 1e-15);
    }
  EXPECT_EQ(hydro::phi_from_pressure(0, 1, c), 0.0);
}

TEST(HydroClosures, InelasticDenseCoefficientsArePositive) {
  // a dissipative gas conducts (kappa > 0) and its mu is positive (heat flows down the density
  // gradient, Garzo-Dufty fig. 2 behaviour) across the densities of the column
  for (double e : {0.5, 0.9, 0.99})
    for (double phi : {0.01, 0.2, 0.4, 0.55}) {
      const auto s = hydro::evaluate(phi, 1.0, params(e, 1.0));
      EXPECT_GT(s.kappa, 0);
      EXPECT_GT(s.mu_star, 0) << e << " " << phi;
      EXPECT_GT(s.zeta, 0);
    }
}

}  // namespace
