// Scaling laws of the S_d family (docs/PHYSICS.md section 2), checked against formulas coded here
// independently of core/scaling.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/scaling.h"

namespace {

// The two reference systems S_1 (params/reference/): r_1 = r_wall and F_1.
core::Reference reference(const char* family, double r1, double F1) {
  core::Reference r;
  r.family = family;
  r.r = r.r_wall = r1;
  r.F = F1;
  return r;
}
core::Reference dissipative() {
  return reference("dissipative", 0.9, 12);
}
core::Reference quasi_elastic() {
  return reference("quasi_elastic", 0.99, 32);
}
const std::vector<double> kPaperDiameters = {2, 1, 0.5, 0.25, 0.125, 0.0625};

TEST(Scaling, RestitutionAtOneEighthBothFamilies) {
  // r_d = sqrt(1 - (1 - r_1^2) d^2) at d = 1/8: typed out by hand.
  const double d = 0.125;
  EXPECT_NEAR(core::scale_system(dissipative(), d).r, std::sqrt(1 - 0.19 / 64), 1e-15);
  EXPECT_NEAR(core::scale_system(quasi_elastic(), d).r, std::sqrt(1 - 0.0199 / 64), 1e-15);
  EXPECT_NEAR(core::scale_system(dissipative(), d).r, 0.998514, 1e-6);
}

TEST(Scaling, EveryPaperDiameterMatchesTheFormulas) {
  for (const auto& ref : {dissipative(), quasi_elastic()}) {
    for (double d : kPaperDiameters) {
      const auto s = core::scale_system(ref, d);
      EXPECT_DOUBLE_EQ(s.l, 5 * d);
      EXPECT_DOUBLE_EQ(s.A, 0.1 * d);
      EXPECT_NEAR(s.omega, 30 / std::sqrt(d), 1e-12 * s.omega);
      EXPECT_NEAR(s.eps, (1 - ref.r * ref.r) * d * d, 1e-15);
      EXPECT_NEAR(s.t_c, 1e-5 * d, 1e-20);
      EXPECT_EQ(s.N, std::lround(ref.F * 25 / d));
      EXPECT_NEAR(s.F, ref.F / d, 1e-12);
      EXPECT_NEAR(s.mass, d * d * d, 1e-15);
      EXPECT_NEAR(s.period, 2 * M_PI / s.omega, 1e-15);
    }
  }
}

TEST(Scaling, ShakingStrengthAndGammaInvariant) {
  for (const auto& ref : {dissipative(), quasi_elastic()})
    for (double d : kPaperDiameters) {
      const auto s = core::scale_system(ref, d);
      EXPECT_NEAR(s.S_f, 9.0, 1e-12) << "d = " << d;
      EXPECT_NEAR(s.Gamma, 90.0, 1e-12) << "d = " << d;
    }
}

TEST(Scaling, ParticlesPerAreaScaleAsInverseCube) {
  for (const auto& ref : {dissipative(), quasi_elastic()}) {
    const double base = core::scale_system(ref, 1).N_per_area;
    EXPECT_NEAR(base, ref.F, 1e-12);
    for (double d : kPaperDiameters)
      EXPECT_NEAR(core::scale_system(ref, d).N_per_area * d * d * d, base, 1e-9 * base);
  }
  // Four decades in N/l^2 between d = 2 and d = 1/16 (factor 32^3 = 32768).
  EXPECT_GT(core::scale_system(dissipative(), 0.0625).N_per_area /
                core::scale_system(dissipative(), 2).N_per_area,
            1e4);
}

TEST(Scaling, Fig1VariantKeepsTheBase) {
  const auto s = core::scale_system(dissipative(), 0.25, 5);
  EXPECT_DOUBLE_EQ(s.l, 5);
  EXPECT_EQ(s.N, 12 * 4 * 25 * 16);  // F_d l^2 / d^2
}

TEST(Scaling, RejectsBadDiameters) {
  EXPECT_THROW(core::scale_system(dissipative(), 0), core::ParameterError);
  EXPECT_THROW(core::scale_system(dissipative(), -1), core::ParameterError);
  EXPECT_THROW(core::scale_system(dissipative(), NAN), core::ParameterError);
  // N = 300/d must be an integer: d = 0.7 gives 428.57...
  EXPECT_THROW(core::scale_system(dissipative(), 0.7), core::ParameterError);
  // eps_d = 0.19 d^2 >= 1 for d >= 2.295: d = 3 gives N = 100 but eps = 1.71.
  EXPECT_THROW(core::scale_system(dissipative(), 3), core::ParameterError);
  auto big_a = dissipative();
  big_a.A = 1.0;
  EXPECT_THROW(core::scale_system(big_a, 1), core::ParameterError);
}

}  // namespace
