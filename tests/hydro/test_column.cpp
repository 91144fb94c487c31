// The column solver (stages/lib/hydro/column.h): closed-form atmospheres, the boundary conditions
// (mass, top flux, wall flux) and the constitutive relations met by the solution, and
// convergence for every S_d of the paper study.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/scaling.h"
#include "hydro/column.h"
#include "io/params.h"

namespace {

constexpr double pi = std::numbers::pi;
const double rho_p = 6 / pi;

hydro::ColumnSystem elastic(double filling) {
  hydro::ColumnSystem s;
  s.d = 1;
  s.r = 1;
  s.r_wall = 1;
  s.g = 1;
  s.filling = filling;
  return s;
}

hydro::SolveOptions floor_T(double T0) {
  hydro::SolveOptions o;
  o.floor = hydro::FloorModel::floor_temperature;
  o.T_floor = T0;
  return o;
}

hydro::ColumnSystem scaled(const std::string& family, double d) {
  const auto ref =
      io::read_reference(std::string(PROJECT_SOURCE_DIR) + "/params/reference/" + family + ".json");
  return hydro::column_system(core::scale_system(ref, d));
}

TEST(HydroColumn, ElasticIsothermalDiluteAtmosphereIsExponential) {
  // e = 1: no dissipation, so q = 0 and T = T0 everywhere; dilute: phi = phi0 exp(-g z / T0)
  // with phi0 = g F / T0 (the mass constraint). Excluded volume corrects phi by ~4 phi0.
  const double F = 1e-3, T0 = 10;
  const auto s = hydro::solve_column(elastic(F), floor_T(T0));
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LT(std::abs(s.q0), 1e-12 * s.p0 * std::sqrt(T0));
  const double phi0 = F / T0;
  EXPECT_NEAR(s.phi0 / phi0, 1.0, 5e-4);
  std::vector<double> z;
  for (double x = 0; x <= 8 * T0; x += 0.37) z.push_back(x);
  const auto smp = hydro::sample_column(s, z);
  for (std::size_t k = 0; k < z.size(); ++k) {
    EXPECT_NEAR(smp.T[k], T0, 1e-9 * T0) << z[k];
    EXPECT_NEAR(smp.phi[k] / (phi0 * std::exp(-z[k] / T0)), 1.0, 5e-4) << z[k];
  }
  EXPECT_LT(std::abs(s.mass_error), 1e-6);
}

TEST(HydroColumn, ElasticIsothermalDenseAtmosphereFollowsCarnahanStarling) {
  // Isothermal hydrostatics with p = rho_p T phi Z(phi): dz = -(T/g) d(phi Z) / phi, so
  // z(phi) = (T/g) int_phi^phi0 (phi Z)'(x) / x dx. phi0 ~ 0.36: a dense floor.
  const double F = 5, T0 = 2;
  const auto s = hydro::solve_column(elastic(F), floor_T(T0));
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_GT(s.phi0, 0.3);
  auto dphiZ = [](double x) {  // d/dx [x (1 + x + x^2 - x^3)/(1 - x)^3]
    const double h = 1e-6;
    auto f = [](double y) { return y * (1 + y + y * y - y * y * y) / std::pow(1 - y, 3); };
    return (f(x + h) - f(x - h)) / (2 * h);
  };
  for (double phi : {0.3, 0.2, 0.1, 0.01, 1e-4}) {
    // Simpson in ln x from phi to phi0
    const int n = 2000;
    const double a = std::log(phi), b = std::log(s.phi0), h = (b - a) / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double x = std::exp(a + i * h);
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * dphiZ(x);  // (phi Z)'(x) / x dx = (phi Z)'(x) d ln x
    }
    const double z = T0 * sum * h / 3;
    const auto smp = hydro::sample_column(s, {z});
    EXPECT_NEAR(smp.phi[0] / phi, 1.0, 1e-5) << "phi " << phi << " at z " << z;
  }
}

TEST(HydroColumn, BoundaryConditionsAndConstitutiveRelationsHold) {
  const auto sys = scaled("dissipative", 0.5);
  hydro::SolveOptions o;  // wall_input
  const auto s = hydro::solve_column(sys, o);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_EQ(s.mu_scale, 1.0);
  EXPECT_TRUE(s.fallback_reason.empty());
  // floor: q(0) is the wall model's flux at the solution's floor state
  EXPECT_NEAR(s.q0 / hydro::wall_flux(s.phi0, s.T0, sys, o), 1.0, 1e-8);
  // mass: p(0) = rho_p g F and the profile integrates to F (trapezoid on a fine grid)
  EXPECT_NEAR(s.p0, rho_p * sys.g * sys.filling, 1e-12 * s.p0);
  std::vector<double> z;
  const double dz = 1e-3;
  for (double x = 0; x < s.z_end + 20; x += dz) z.push_back(x);
  const auto smp = hydro::sample_column(s, z);
  double mass = 0, sink = 0;
  hydro::ClosureParams c = s.closure;
  for (std::size_t k = 0; k + 1 < z.size(); ++k) {
    mass += 0.5 * dz * (smp.phi[k] + smp.phi[k + 1]);
    sink += 0.5 * dz *
            (hydro::evaluate(smp.phi[k], smp.T[k], c).sink +
             hydro::evaluate(smp.phi[k + 1], smp.T[k + 1], c).sink);
  }
  EXPECT_NEAR(mass / sys.filling, 1.0, 1e-6);
  // top: q -> 0, so the column dissipates exactly what the floor injects
  EXPECT_LT(std::abs(s.q_end_rel), 1e-8);
  EXPECT_NEAR(sink / s.q0, 1.0, 1e-5);
  EXPECT_LT(std::abs(s.energy_residual), 1e-6);
  EXPECT_LT(std::abs(s.mass_error), 1e-6);
  // interior: hydrostatics dp/dz = -rho_p phi g and Fourier's law with the mu term, by finite
  // differences of the sampled profile
  for (double x : {0.5, 2.0, 5.0, 8.0, 10.0}) {
    const double h = 1e-4;
    const auto q3 = hydro::sample_column(s, {x - h, x, x + h});
    const double p_m = hydro::pressure(q3.phi[0], q3.T[0], c);
    const double p_p = hydro::pressure(q3.phi[2], q3.T[2], c);
    EXPECT_NEAR((p_p - p_m) / (2 * h) / (-rho_p * q3.phi[1] * sys.g), 1.0, 1e-5) << x;
    const auto st = hydro::evaluate(q3.phi[1], q3.T[1], c);
    const double dT = (q3.T[2] - q3.T[0]) / (2 * h), dphi = (q3.phi[2] - q3.phi[0]) / (2 * h);
    const double q = -st.kappa * dT - st.mu_phi * dphi;
    EXPECT_NEAR(q / q3.q[1], 1.0, 1e-5) << x;
  }
  // the floor_T mode at the wall solution's T(0) is the same solution
  const auto s2 = hydro::solve_column(sys, floor_T(s.T0));
  ASSERT_TRUE(s2.converged) << s2.message;
  EXPECT_NEAR(s2.q0 / s.q0, 1.0, 1e-8);
  EXPECT_NEAR(s2.wall_residual, 0.0, 1e-8);
}

TEST(HydroColumn, HotterFloorNeedsMoreInput) {
  // the floor_T solution's q(0) grows with T(0) (more dissipation in a hotter, taller column)
  const auto sys = scaled("quasi_elastic", 1);
  double prev = 0;
  for (double T0 : {10.0, 20.0, 40.0}) {
    const auto s = hydro::solve_column(sys, floor_T(T0));
    ASSERT_TRUE(s.converged) << s.message;
    EXPECT_GT(s.q0, prev);
    prev = s.q0;
  }
}

TEST(HydroColumn, SingularMuTermFallsBackToMuZeroAndSaysSo) {
  // dissipative d = 1 (e = 0.9): with the Garzo-Dufty mu the effective conductivity
  // kappa - mu_phi p_T / p_phi vanishes in the dense bed (phi ~ 0.616) and no regular profile
  // reaches the top; the solver reports it, and by default solves again with mu = 0.
  const auto sys = scaled("dissipative", 1);
  hydro::SolveOptions strict;
  strict.mu_fallback = false;
  const auto bad = hydro::solve_column(sys, strict);
  EXPECT_FALSE(bad.converged);
  EXPECT_LT(bad.min_well_posed, 1e-3);
  const auto s = hydro::solve_column(sys, hydro::SolveOptions{});
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_EQ(s.mu_scale, 0.0);
  EXPECT_NE(s.fallback_reason.find("singular"), std::string::npos);
  EXPECT_NEAR(s.min_well_posed, 1.0, 1e-12);  // mu = 0: det = kappa p_phi phi exactly
}

TEST(HydroColumn, EveryPaperStudySystemConverges) {
  const auto study = io::read_study(std::string(PROJECT_SOURCE_DIR) + "/params/study/paper.json");
  int n = 0;
  for (const auto& [family, diameters] : study.diameters) {
    for (double d : diameters) {
      const auto sys = scaled(family, d);
      const auto s = hydro::solve_column(sys, hydro::SolveOptions{});
      ASSERT_TRUE(s.converged) << family << " d " << d << ": " << s.message;
      EXPECT_LT(std::abs(s.mass_error), 1e-5);
      EXPECT_LT(std::abs(s.q_end_rel), 1e-6);
      EXPECT_LT(std::abs(s.wall_residual), 1e-8);
      EXPECT_GT(s.T0, 0);
      const auto s2 = hydro::solve_column(sys, floor_T(0.8 * s.T0));
      ASSERT_TRUE(s2.converged) << family << " d " << d << " floor_T: " << s2.message;
      EXPECT_LT(s2.q0, s.q0);  // a colder floor needs less input
      ++n;
    }
  }
  EXPECT_EQ(study.diameters.size(), 2u);  // both families
  EXPECT_GE(n, 8);
}

TEST(HydroColumn, BadParametersThrow) {
  auto sys = elastic(1);
  EXPECT_THROW(hydro::solve_column(sys, floor_T(-1)), std::invalid_argument);
  EXPECT_THROW(hydro::solve_column(sys, hydro::SolveOptions{}), std::invalid_argument);  // no A
  sys.filling = 0;
  EXPECT_THROW(hydro::solve_column(sys, floor_T(1)), std::invalid_argument);
  sys = elastic(1);
  sys.r = 1.2;
  EXPECT_THROW(hydro::solve_column(sys, floor_T(1)), std::invalid_argument);
}

TEST(HydroColumn, SampleIsEmptyBelowTheFloor) {
  const auto s = hydro::solve_column(elastic(0.1), floor_T(1));
  ASSERT_TRUE(s.converged);
  const auto smp = hydro::sample_column(s, {-0.5, -1e-9, 0.0});
  EXPECT_EQ(smp.phi[0], 0.0);
  EXPECT_EQ(smp.T[1], 0.0);
  EXPECT_NEAR(smp.phi[2], s.phi0, 1e-15);
  EXPECT_NEAR(smp.T[2], 1.0, 1e-15);
}

}  // namespace
