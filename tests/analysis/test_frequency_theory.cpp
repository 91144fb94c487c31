// analysis/frequency_theory.h on columns with closed-form answers: a slab of known mass on a
// uniform gas layer of known density and temperature (the paper's sqrt(g rho_g / m_s), the ideal
// and the Enskog-Carnahan-Starling springs), the isothermal ideal gas under a piston in
// equilibrium (omega^2 = g / h), the split rules' heights, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "analysis/frequency_theory.h"

namespace {

using analysis::SplitRule;

constexpr double kRho = 6 / std::numbers::pi;  // rho_p of docs/PHYSICS.md section 1

// The Carnahan-Starling contact value and its slope, written out here (not the closures' code).
double chi(double phi) {
  return (1 - phi / 2) / std::pow(1 - phi, 3);
}
double chi_slope(double phi) {
  return (2.5 - phi) / std::pow(1 - phi, 4);
}

// A two-layer column on slabs of dz from z = 0: gas phi_g at temperature T_g for z < h, bed
// phi_s for h <= z < h + H (temperature T_s), nothing above up to z_top.
struct TwoLayer {
  double dz = 0.05, h = 2, H = 8, z_top = 20;
  double phi_g = 0.1, T_g = 4, phi_s = 0.6, T_s = 0.1;
  std::vector<double> phi, T;
  analysis::ColumnProfile column() {
    const int K = static_cast<int>(std::lround(z_top / dz));
    phi.assign(static_cast<std::size_t>(K), 0.0);
    T.assign(static_cast<std::size_t>(K), 0.0);
    for (int k = 0; k < K; ++k) {
      const double zc = (k + 0.5) * dz;
      const auto u = static_cast<std::size_t>(k);
      if (zc < h) {
        phi[u] = phi_g;
        T[u] = T_g;
      } else if (zc < h + H) {
        phi[u] = phi_s;
        T[u] = T_s;
      }
    }
    analysis::ColumnProfile c;
    c.z_lo = 0;
    c.dz = dz;
    c.phi = phi;
    c.T = T;
    c.g = 1;
    c.rho_p = kRho;
    c.restitution = 0.9;
    c.d = 0.04;             // below 2 dz: no smoothing of the equation of state
    c.split_smoothing = 0;  // nor of the rules
    c.mass_above = 0.3;
    return c;
  }
};

// The threshold fraction whose linear crossing between the last gas and the first bed slab
// centres lies exactly at their common edge h.
double exact_fraction(const TwoLayer& t) {
  return 0.5 * (t.phi_g + t.phi_s) / t.phi_s;
}

TEST(FrequencyTheory, TwoLayerColumnGivesTheAnalyticValues) {
  TwoLayer t;
  const auto c = t.column();
  const std::vector<SplitRule> rules = {{"steepest", SplitRule::Kind::steepest_rise, 0},
                                        {"exact", SplitRule::Kind::threshold, exact_fraction(t)}};
  const auto v = analysis::frequency_theory(c, rules);
  EXPECT_DOUBLE_EQ(v.phi_max, t.phi_s);
  const double e = c.restitution, m_s = kRho * t.phi_s * t.H + c.mass_above;
  const double p = kRho * t.phi_g * t.T_g * (1 + 2 * (1 + e) * t.phi_g * chi(t.phi_g));
  // phi dp/dphi at fixed T of p = rho phi T (1 + 2 (1 + e) phi chi)
  const double phi_p_phi = kRho * t.phi_g * t.T_g *
                           (1 + 4 * (1 + e) * t.phi_g * chi(t.phi_g) +
                            2 * (1 + e) * t.phi_g * t.phi_g * chi_slope(t.phi_g));
  ASSERT_EQ(v.splits.size(), 2u);
  for (const auto& s : v.splits) {
    ASSERT_TRUE(s.found);
    EXPECT_NEAR(s.z_b, t.h, 1e-12);
    EXPECT_NEAR(s.M_g, kRho * t.phi_g * t.h, 1e-12);
    EXPECT_NEAR(s.rho_g, kRho * t.phi_g, 1e-12);
    EXPECT_NEAR(s.m_s, m_s, 1e-12);
    EXPECT_NEAR(s.omega_paper, std::sqrt(kRho * t.phi_g / m_s), 1e-12);
    EXPECT_NEAR(s.p_gas, p, 1e-12);
    // the load: the bed plus, on average over the layer, half the gas
    EXPECT_NEAR(s.p_load, m_s + 0.5 * kRho * t.phi_g * t.h, 1e-12);
    EXPECT_NEAR(s.omega_spring_ideal, std::sqrt(kRho * t.phi_g * t.T_g / (t.h * m_s)), 1e-12);
    EXPECT_NEAR(s.omega_spring, std::sqrt(phi_p_phi / (t.h * m_s)), 1e-12);
  }
  // the dense gas is stiffer than the ideal one: at phi = 0.1, e = 0.9 by a factor
  // 1 + 4 (1.9)(0.1) chi + 2 (1.9)(0.01) chi' = 1 + 0.990 + 0.139 = 2.129 in omega^2
  EXPECT_NEAR(std::pow(v.splits[0].omega_spring / v.splits[0].omega_spring_ideal, 2), 2.1294, 1e-4);
}

// The default rules on the same column: steepest_rise at the step; the half-maximum crossing by
// linear interpolation between the slab centres 1.975 (0.1) and 2.025 (0.6): 1.995, so the gas
// takes the last 0.045 of the last gas slab; three quarters: 2.0175, into the bed's first slab.
TEST(FrequencyTheory, DefaultRulesOnTwoLayers) {
  TwoLayer t;
  const auto c = t.column();
  const auto rules = analysis::default_split_rules();
  ASSERT_EQ(rules.size(), 3u);
  EXPECT_EQ(rules[0].name, "phi_half");
  EXPECT_EQ(rules[1].name, "phi_three_quarters");
  EXPECT_EQ(rules[2].name, "steepest_rise");
  const auto v = analysis::frequency_theory(c, rules);
  const double z_half = 1.975 + 0.05 * (0.3 - 0.1) / 0.5;
  const double z_3q = 1.975 + 0.05 * (0.45 - 0.1) / 0.5;
  EXPECT_NEAR(v.splits[0].z_b, z_half, 1e-12);
  EXPECT_NEAR(v.splits[0].M_g, kRho * t.phi_g * z_half, 1e-12);
  EXPECT_NEAR(v.splits[1].z_b, z_3q, 1e-12);
  EXPECT_NEAR(v.splits[1].M_g, kRho * (t.phi_g * t.h + t.phi_s * (z_3q - t.h)), 1e-12);
  EXPECT_NEAR(v.splits[1].m_s, kRho * t.phi_s * (t.H - (z_3q - t.h)) + c.mass_above, 1e-12);
  EXPECT_NEAR(v.splits[2].z_b, t.h, 1e-12);
  for (const auto& s : v.splits) EXPECT_NEAR(s.M_g + s.m_s, kRho * 5.0 + 0.3, 1e-12);
}

// The isothermal ideal gas under a piston: p h = M_g T at fixed gas mass, so dp/dh = -p/h and
// omega^2 = p / (m_s h); in equilibrium the piston's weight g m_s equals p, so omega^2 = g / h.
// A dilute gas (phi = 1e-4) whose pressure carries the bed: the ideal spring gives sqrt(g / h),
// the Enskog one differs by its first virial correction, omega^2 ratio 1 + 4 (1 + e) phi.
TEST(FrequencyTheory, IsothermalIdealGasUnderAPiston) {
  TwoLayer t;
  t.phi_g = 1e-4;
  t.h = 3;
  t.H = 2;
  t.phi_s = 0.5;
  auto c = t.column();
  c.mass_above = 0;
  const double m_s = kRho * t.phi_s * t.H;
  t.T_g = m_s / (kRho * t.phi_g);  // p = rho phi T = g m_s
  c = t.column();
  c.mass_above = 0;
  const std::vector<SplitRule> rules = {{"steepest", SplitRule::Kind::steepest_rise, 0}};
  const auto s = analysis::frequency_theory(c, rules).splits[0];
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.z_b, t.h, 1e-12);
  EXPECT_NEAR(s.omega_spring_ideal, std::sqrt(1.0 / t.h), 1e-12);
  const double virial = 1 + 4 * (1 + c.restitution) * t.phi_g;
  EXPECT_NEAR(s.omega_spring * s.omega_spring / (s.omega_spring_ideal * s.omega_spring_ideal),
              virial, 5e-7);  // the next terms: 2.9e-7
  // and the paper's estimate, with no temperature in it, is far below: rho_g = 1.9e-4
  EXPECT_NEAR(s.omega_paper, std::sqrt(kRho * t.phi_g / m_s), 1e-15);
}

// A gas whose temperature falls linearly, T = T0 (1 - z / (2 h)): the ideal spring's integral is
// rho phi_g <T> h with <T> = (3/4) T0 (exact on slabs: the midpoint rule is exact for a line).
TEST(FrequencyTheory, IdealSpringAveragesTheTemperature) {
  TwoLayer t;
  auto c = t.column();
  const double T0 = 5;
  for (std::size_t k = 0; k < t.T.size(); ++k) {
    const double zc = (static_cast<double>(k) + 0.5) * t.dz;
    if (zc < t.h) t.T[k] = T0 * (1 - zc / (2 * t.h));
  }
  const std::vector<SplitRule> rules = {{"steepest", SplitRule::Kind::steepest_rise, 0}};
  const auto s = analysis::frequency_theory(c, rules).splits[0];
  const double m_s = kRho * t.phi_s * t.H + c.mass_above;
  EXPECT_NEAR(s.omega_spring_ideal, std::sqrt(kRho * t.phi_g * 0.75 * T0 / (t.h * m_s)), 1e-12);
}

// A linear ramp phi = a z below a plateau: a threshold's crossing is exact under linear
// interpolation, phi_max f / a; the smoothing leaves a line unchanged away from the ends, so the
// crossing holds with smoothing too.
TEST(FrequencyTheory, ThresholdOnARamp) {
  const double dz = 0.05, a = 0.05;
  std::vector<double> phi(400, 0.0), T(400, 1.0);
  for (std::size_t k = 0; k < phi.size(); ++k) {
    const double zc = (static_cast<double>(k) + 0.5) * dz;
    phi[k] = zc < 10 ? a * zc : (zc < 15 ? 0.5 : 0.0);
  }
  analysis::ColumnProfile c;
  c.dz = dz;
  c.phi = phi;
  c.T = T;
  c.rho_p = kRho;
  c.d = 0.04;
  for (const double w : {0.0, 1.0}) {
    c.split_smoothing = w;
    const auto v = analysis::frequency_theory(c, analysis::default_split_rules());
    const double phi_max = v.phi_max;
    EXPECT_NEAR(v.splits[0].z_b, 0.5 * phi_max / a, 1e-9) << w;
    EXPECT_NEAR(v.splits[1].z_b, 0.75 * phi_max / a, 1e-9) << w;
  }
  // the smoothing: a line stays a line inside, a constant stays constant everywhere
  const auto s = analysis::smooth_profile(phi, dz, 1.0);  // 21 slabs, twice
  for (std::size_t k = 25; k < 170; ++k) EXPECT_NEAR(s[k], phi[k], 1e-12) << k;
  const std::vector<double> flat(50, 0.3);
  for (const double x : analysis::smooth_profile(flat, dz, 1.0)) EXPECT_NEAR(x, 0.3, 1e-15);
  EXPECT_EQ(analysis::smooth_profile(phi, dz, 0.09), phi);  // w < 2 dz: unchanged
}

// Layering of period d (a d = 2 bed has peaks one diameter apart) is averaged out before the
// rules look for the maximum and the steepest rise: the smoothed split of a layered step stays
// within a slab of the unlayered one.
TEST(FrequencyTheory, LayeringDoesNotMoveTheSplit) {
  TwoLayer t;
  auto c = t.column();
  for (std::size_t k = 0; k < t.phi.size(); ++k) {
    const double zc = (static_cast<double>(k) + 0.5) * t.dz;
    if (zc >= t.h && zc < t.h + t.H) t.phi[k] += 0.15 * std::cos(2 * std::numbers::pi * (zc - t.h));
  }
  c.split_smoothing = 1.0;
  c.d = 1.0;
  const auto v = analysis::frequency_theory(c, analysis::default_split_rules());
  EXPECT_NEAR(v.phi_max, t.phi_s, 0.01);
  EXPECT_NEAR(v.splits[2].z_b, t.h, t.dz);
  EXPECT_NEAR(v.splits[0].z_b, t.h, 0.5);  // the smoothed step crosses its middle near h
}

TEST(FrequencyTheory, NoSplitWhereThereIsNoGas) {
  // a bed lying on the floor: phi largest in the lowest slab, no gas below any threshold
  std::vector<double> phi(100, 0.0), T(100, 0.5);
  for (std::size_t k = 0; k < 60; ++k) phi[k] = 0.6 - 0.005 * static_cast<double>(k);
  analysis::ColumnProfile c;
  c.dz = 0.05;
  c.phi = phi;
  c.T = T;
  c.rho_p = kRho;
  c.d = 0.04;
  c.split_smoothing = 0;
  for (const auto& s : analysis::frequency_theory(c, analysis::default_split_rules()).splits) {
    EXPECT_FALSE(s.found);
    EXPECT_TRUE(std::isnan(s.omega_paper));
    EXPECT_TRUE(std::isnan(s.omega_spring));
  }
  // an empty column
  std::fill(phi.begin(), phi.end(), 0.0);
  for (const auto& s : analysis::frequency_theory(c, analysis::default_split_rules()).splits)
    EXPECT_FALSE(s.found);
  // a split below the floor's mean height: not found
  TwoLayer t;
  auto c2 = t.column();
  c2.z_floor = 2.5;
  for (const auto& s : analysis::frequency_theory(c2, analysis::default_split_rules()).splits)
    EXPECT_FALSE(s.found);
}

// A gas slab at random close packing (phi >= 0.64, where the Enskog pressure diverges): the
// spring is undefined (NaN), the paper's estimate and the ideal spring are not.
TEST(FrequencyTheory, SpringUndefinedAtClosePacking) {
  TwoLayer t;
  t.phi_s = 0.9;
  t.phi_g = 0.65;
  const auto c = t.column();
  const std::vector<SplitRule> rules = {{"exact", SplitRule::Kind::threshold, exact_fraction(t)}};
  const auto s = analysis::frequency_theory(c, rules).splits[0];
  ASSERT_TRUE(s.found);
  EXPECT_TRUE(std::isnan(s.omega_spring));
  EXPECT_TRUE(std::isnan(s.p_gas));
  EXPECT_TRUE(std::isfinite(s.omega_paper));
  EXPECT_TRUE(std::isfinite(s.omega_spring_ideal));
}

TEST(FrequencyTheory, BadInputIsRefusedWithItsName) {
  TwoLayer t;
  const auto good = t.column();
  const auto rules = analysis::default_split_rules();
  EXPECT_EQ(analysis::check_column(good, rules), "");
  auto expect_bad = [&](analysis::ColumnProfile c, const std::vector<SplitRule>& r,
                        const std::string& fragment) {
    const auto m = analysis::check_column(c, r);
    EXPECT_NE(m.find(fragment), std::string::npos) << m;
    EXPECT_THROW(analysis::frequency_theory(c, r), std::invalid_argument) << fragment;
  };
  auto c = good;
  const std::vector<double> short_T(3, 1.0);
  c.T = short_T;
  expect_bad(c, rules, "T: 3 slabs");
  std::vector<double> neg(t.phi);
  neg[5] = -0.1;
  c = good;
  c.phi = neg;
  expect_bad(c, rules, "phi: every value");
  std::vector<double> nan_T(t.T);
  nan_T[7] = NAN;
  c = good;
  c.T = nan_T;
  expect_bad(c, rules, "T: every value");
  c = good;
  c.dz = 0;
  expect_bad(c, rules, "dz = 0");
  c = good;
  c.restitution = 1.5;
  expect_bad(c, rules, "restitution = 1.5");
  c = good;
  c.restitution = 0;
  expect_bad(c, rules, "restitution = 0");
  c = good;
  c.rho_p = -1;
  expect_bad(c, rules, "rho_p = -1");
  c = good;
  c.mass_above = -1;
  expect_bad(c, rules, "mass_above = -1");
  c = good;
  c.split_smoothing = NAN;
  expect_bad(c, rules, "split_smoothing");
  expect_bad(good, {{"one", SplitRule::Kind::threshold, 1.0}}, "split rule one: fraction = 1");
  expect_bad(good, {{"", SplitRule::Kind::steepest_rise, 0}}, "without a name");
  c = good;
  c.phi = {};
  expect_bad(c, rules, "no slabs");
}

}  // namespace
