// CONTINUUM.h5: the record round-trips through its writer and reader, and the reader refuses
// every bad value with a message naming the file and the dataset or attribute.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "files.h"
#include "io/continuum_h5.h"
#include "io/errors.h"

namespace {

using test_support::ScratchDir;

core::ContinuumMode mode(const std::string& name, double scale) {
  core::ContinuumMode m;
  m.name = name;
  m.message = "converged";
  m.end_reason = "mass";
  m.T_floor_source = "measured";
  m.converged = true;
  m.mu_scale = 1;
  m.T_floor = 7.25 * scale;
  m.z = {-0.05, 0.05, 0.15, 0.25};
  m.phi = {0, 0.31 * scale, 0.45, 0.12};
  m.T = {0, 7.1 * scale, 5.5, 9.0};
  m.q = {0, -3.5, 2.25, 1e-9};
  double v = scale;
  for (const auto& [name_, member] : core::kContinuumNumbers) m.numbers.*member = v += 0.5;
  m.n_compared = 3;
  m.outer_iterations = 11;
  m.inner_iterations = 240;
  m.integrations = 251;
  return m;
}

core::ContinuumRecord record() {
  core::ContinuumRecord r;
  r.fields = "d1_2/FIELDS.h5";
  r.closures = "Garzo-Dufty";
  r.method = "shooting";
  r.wall_model = "dilute wall";
  r.wall_density = "contact";
  r.comparison = "over z >= 0";
  r.d = 0.5;
  r.l = 2.5;
  r.filling = 6;
  r.mask_phi = 1e-3;
  r.N = 600;
  r.modes = {mode("wall_input", 1), mode("floor_T", 0.9)};
  return r;
}

// Writes `r` and expects the reader to refuse it naming every one of `parts`.
void expect_refused(const core::ContinuumRecord& r, const std::vector<std::string>& parts) {
  const ScratchDir dir("continuum_h5");
  const auto path = (dir / "CONTINUUM.h5").string();
  io::write_continuum_h5(path, r);
  try {
    io::read_continuum_h5(path);
    ADD_FAILURE() << "no InputError thrown";
  } catch (const io::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg << " lacks " << p;
  }
}

}  // namespace

TEST(ContinuumH5, RoundTripsTheRecord) {
  const ScratchDir dir("continuum_h5");
  const auto path = (dir / "CONTINUUM.h5").string();
  const auto want = record();
  io::write_continuum_h5(path, want);
  const auto got = io::read_continuum_h5(path);
  EXPECT_FALSE(got.code_version.empty());
  EXPECT_EQ(got.fields, want.fields);
  EXPECT_EQ(got.closures, want.closures);
  EXPECT_EQ(got.wall_density, want.wall_density);
  EXPECT_EQ(got.comparison, want.comparison);
  EXPECT_EQ(got.d, want.d);
  EXPECT_EQ(got.l, want.l);
  EXPECT_EQ(got.N, want.N);
  EXPECT_EQ(got.filling, want.filling);
  EXPECT_EQ(got.mask_phi, want.mask_phi);
  ASSERT_EQ(got.modes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& a = got.modes[i];
    const auto& b = want.modes[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.converged, b.converged);
    EXPECT_EQ(a.T_floor, b.T_floor);
    EXPECT_EQ(a.T_floor_source, b.T_floor_source);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(a.phi, b.phi);
    EXPECT_EQ(a.T, b.T);
    EXPECT_EQ(a.q, b.q);
    for (const auto& [name, member] : core::kContinuumNumbers)
      EXPECT_EQ(a.numbers.*member, b.numbers.*member) << name;
    EXPECT_EQ(a.integrations, b.integrations);
  }
}

TEST(ContinuumH5, ReadsAFileWithOneMode) {
  const ScratchDir dir("continuum_h5");
  const auto path = (dir / "CONTINUUM.h5").string();
  auto r = record();
  r.modes.erase(r.modes.begin());
  io::write_continuum_h5(path, r);
  const auto got = io::read_continuum_h5(path);
  ASSERT_EQ(got.modes.size(), 1u);
  EXPECT_EQ(got.modes[0].name, "floor_T");
}

TEST(ContinuumH5, RefusesBadValues) {
  const std::vector<
      std::pair<std::function<void(core::ContinuumRecord&)>, std::vector<std::string>>>
      cases = {
          {[](auto& r) { r.d = 0; }, {"attribute d", "need > 0"}},
          {[](auto& r) { r.l = NAN; }, {"attribute l", "need > 0"}},
          {[](auto& r) { r.N = 0; }, {"attribute N = 0", "need >= 1"}},
          {[](auto& r) { r.modes.clear(); }, {"neither group wall_input nor floor_T"}},
          {[](auto& r) { r.modes[0].phi[2] = 1.5; }, {"wall_input/phi[2] = 1.5", "[0, 1]"}},
          {[](auto& r) { r.modes[1].T[1] = -1; }, {"floor_T/T[1] = -1", "[0, inf]"}},
          {[](auto& r) { r.modes[1].q[3] = INFINITY; }, {"floor_T/q[3]", "finite"}},
          {[](auto& r) { r.modes[0].T.pop_back(); }, {"wall_input/T: 3 values, expected 4"}},
          {[](auto& r) { r.modes[0].T_floor = NAN; },
           {"wall_input attribute T_floor", "must be a finite number"}},
      };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(i);
    auto r = record();
    cases[i].first(r);
    expect_refused(r, cases[i].second);
  }
}
