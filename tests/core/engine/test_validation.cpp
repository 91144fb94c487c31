// The validation pass: no overlap beyond 1e-10 d and no particle below the floor by
// more than 1e-10 d, checked over the whole state (Engine::validate_all) and, when switched on,
// at every event for the particles of that event (a violation throws std::logic_error).
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/simulation.h"
#include "engine_test_util.h"
#include "run_params_util.h"

namespace {

using namespace enginetest;

TEST(Validation, ValidateAllReportsOverlapsBeyondTheTolerance) {
  const Vec3 c{3, 3, 3}, ex{1, 0, 0};
  for (const double overlap : {0.1, 1e-6, 2e-10}) {
    Engine e(box_config(6), {make_particle(c, {}), make_particle(c + (1 - overlap) * ex, {}),
                             make_particle({0.5, 0.5, 0.5}, {})});
    e.predict_all(1);
    EXPECT_EQ(e.validate_all(0), "particles 0 and 1 overlap") << overlap;
  }
  // Across the periodic faces too.
  Engine wrap(box_config(6), {make_particle({0.2, 3, 3}, {}), make_particle({5.5, 3, 3}, {})});
  wrap.predict_all(1);
  EXPECT_EQ(wrap.validate_all(0), "particles 0 and 1 overlap");
  // Within the tolerance: valid.
  for (const double overlap : {5e-11, 0.0, -1e-3}) {
    Engine e(box_config(6), {make_particle(c, {}), make_particle(c + (1 - overlap) * ex, {})});
    e.predict_all(1);
    EXPECT_EQ(e.validate_all(0), "") << overlap;
  }
  // An overlap that develops in flight is found at the time asked for.
  Engine later(box_config(6), {make_particle(c, {}), make_particle(c + 1.5 * ex, {-1, 0, 0})});
  later.predict_all(1);
  EXPECT_EQ(later.validate_all(0), "");
  EXPECT_EQ(later.validate_all(0.8), "particles 0 and 1 overlap");
}

TEST(Validation, ValidateAllReportsParticlesBelowTheFloor) {
  const double A = 0.1, w = 30;
  for (const double depth : {0.2, 1e-6, 2e-10}) {
    Engine e(floor_config(4, A, w, 0),
             {make_particle({1, 1, 3}, {}), make_particle({2, 2, 0.5 - depth}, {})});
    e.predict_all(1);
    EXPECT_EQ(e.validate_all(0), "particle 1 below the floor") << depth;
  }
  Engine ok(floor_config(4, A, w, 0), {make_particle({2, 2, 0.5 - 5e-11}, {})});
  ok.predict_all(1);
  EXPECT_EQ(ok.validate_all(0), "");
  // The moving floor catches up with a particle at rest 0.05 above its mean position.
  EXPECT_EQ(ok.validate_all(M_PI / 2 / w), "particle 0 below the floor");
}

// With validation on, an event whose particle overlaps a third one throws. Particles 1 and 2
// overlap by 0.01 d and recede slowly (no event between them); particle 0 hits 1 at t = 0.5.
TEST(Validation, CheckAtEventFindsAnOverlapWithAThirdParticle) {
  std::vector<Particle> p = {make_particle({1, 3, 3}, {1, 0, 0}),
                             make_particle({2.5, 3, 3}, {0, 0, 0}),
                             make_particle({2.5, 3.99, 3}, {0, 1e-3, 0})};
  Engine e(box_config(8, 1), p);
  e.set_validation(true);
  e.predict_all(core::kNever);
  e.schedule_caller(1e300);
  bool thrown = false;
  for (int k = 0; k < 100 && !thrown; ++k) {
    try {
      e.step();
    } catch (const std::logic_error& err) {
      thrown = true;
      EXPECT_NE(std::string(err.what()).find("overlap"), std::string::npos) << err.what();
    }
  }
  EXPECT_TRUE(thrown);
  // The same events without validation raise nothing.
  Engine quiet(box_config(8, 1), p);
  quiet.predict_all(core::kNever);
  quiet.schedule_caller(1e300);
  EXPECT_NO_THROW(for (int k = 0; k < 100; ++k) quiet.step());
}

// A particle already below the floor and sinking collides with the floor at once; the check
// at that event reports it.
TEST(Validation, CheckAtEventFindsAParticleBelowTheFloor) {
  Engine e(floor_config(4, 0.1, 30, 0, 0.9, 0.9, 0, false),
           {make_particle({2, 2, 0.45}, {0, 0, -1})});
  e.set_validation(true);
  e.predict_all(core::kNever);
  e.schedule_caller(1e300);
  try {
    e.step();
    FAIL() << "no validation error";
  } catch (const std::logic_error& err) {
    EXPECT_NE(std::string(err.what()).find("below the floor"), std::string::npos) << err.what();
  }
}

// A clean Leidenfrost run (d = 1, N = 200, l = 5, Gamma = 90) with validation on at every event
// and at every tick raises nothing over many events; Simulation throws if it finds anything.
// The dense lattice start makes lists of pair entries fill, go stale and meet crossings: this
// run found an overlap when the engine still added entries after the end of a list that had
// been full (Engine::pair_bound).
TEST(Validation, CleanLeidenfrostRunRaisesNothing) {
  auto p = leidenfrost_params(200, 5, 0.9, 1e-5, 11);
  p.run.t_eq = 10;
  p.run.t_meas = 60;
  core::Simulation sim(p, "{}", true);
  ASSERT_NO_THROW(ASSERT_TRUE(sim.run({})));
  const auto& c = sim.engine().counts();
  std::printf("validated Leidenfrost run: %lld events (%lld pair, %lld floor)\n",
              static_cast<long long>(c.total()), static_cast<long long>(c.pair),
              static_cast<long long>(c.floor));
  EXPECT_GT(c.total(), 150000);
  EXPECT_GT(c.floor, 1000);
  EXPECT_EQ(sim.engine().validate_all(sim.engine().now()), "");
}

}  // namespace
