// io/fields_h5.h: the halves of the window and the frequency theory written and read back
// exactly (NaN of a split not found included), in FIELDS.h5 and in fields/totals.csv and
// fields/frequency_theory.csv; a file without them (an older code) reads with present = false;
// bad values are refused naming the file and the dataset or attribute.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "files.h"
#include "io/csv.h"
#include "io/errors.h"
#include "io/fields_h5.h"

namespace fs = std::filesystem;

namespace {

core::Quantity q(double v, double e) {
  return {v, e, 0.5 * e, e};
}

// A small but complete record: 4 slabs, totals, halves and two split rules (one not found).
core::FieldsRecord record() {
  core::FieldsRecord r;
  r.error_rule = "test";
  r.inputs = {"a/RUN.h5", "b/RUN.h5"};
  r.seeds = {"101", "102"};
  r.d = 0.5;
  r.l = 2.5;
  r.mass = 0.125;
  r.g = 1;
  r.N = 960;
  r.r = 0.975;
  r.r_wall = 0.975;
  r.A = 0.05;
  r.omega = 42.4;
  r.dz_run = 0.05;
  auto& p = r.profiles;
  p.z_lo = -0.05;
  p.dz = 0.05;
  p.n_slabs = 4;
  p.z = {-0.025, 0.025, 0.075, 0.125};
  p.phi = {{0, 0.1, 0.3, 0.5}, {0, 1e-3, 1e-3, 1e-3}, {0, 1e-3, 1e-3, 1e-3}, {0, 0, 0, 0}};
  p.T = {{0, 4, 2, 1}, {0, 0.1, 0.1, 0.1}, {0, 0.1, 0.1, 0.1}, {0, 0, 0, 0}};
  p.u_z = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  r.totals.I_d = q(0.2, 0.001);
  r.totals.T_tot = q(1.5, 0.004);
  r.totals.runs = 2;
  r.totals.blocks = 40;
  r.totals.t_meas = 800;
  auto& h = r.halves;
  h.present = true;
  h.I_d = {q(0.199, 0.0012), q(0.201, 0.0013), q(0.002, 0.0018), 4};
  h.J_in = {q(0.2, 0.0011), q(0.2005, 0.0011), q(0.0005, 0.0016), 37.5};
  h.T_tot = {q(1.49, 0.005), q(1.51, 0.006), q(0.02, 0.008), 1};
  auto& f = r.frequency;
  f.present = true;
  f.smoothing = 1;
  f.restitution = 0.975;
  f.phi_max = q(0.62, 0.002);
  f.z_max = q(23.5, 0.3);
  core::SplitTheory s;
  s.rule = "phi_half";
  s.fraction = 0.5;
  s.found = 1;
  s.z_b = q(4.3, 0.1);
  s.M_g = q(2.2, 0.05);
  s.rho_g = q(0.51, 0.01);
  s.m_s = q(29.8, 0.05);
  s.p_gas = q(31.0, 0.4);
  s.p_load = q(30.9, 0.05);
  s.omega_paper = q(0.13, 0.002);
  s.omega_spring = {0.62, NAN, 0.01, NAN};  // an error unknown: a split lost in one sample
  s.omega_spring_ideal = q(0.26, 0.003);
  f.splits.push_back(s);
  core::SplitTheory none;
  none.rule = "steepest_rise";
  const double nan = NAN;
  for (auto* x : {&none.z_b, &none.M_g, &none.rho_g, &none.m_s, &none.p_gas, &none.p_load,
                  &none.omega_paper, &none.omega_spring, &none.omega_spring_ideal})
    *x = {nan, nan, nan, nan};
  f.splits.push_back(none);
  return r;
}

void expect_same(const core::Quantity& a, const core::Quantity& b, const std::string& what) {
  auto same = [](double x, double y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
  EXPECT_TRUE(same(a.value, b.value)) << what << ": " << a.value << " vs " << b.value;
  EXPECT_TRUE(same(a.err, b.err)) << what;
  EXPECT_TRUE(same(a.err_seeds, b.err_seeds)) << what;
  EXPECT_TRUE(same(a.err_blocks, b.err_blocks)) << what;
}

TEST(FieldsH5, HalvesAndFrequencyTheoryRoundTrip) {
  const test_support::ScratchDir dir("fields_h5_roundtrip");
  const auto path = (dir / "FIELDS.h5").string();
  const auto r = record();
  io::write_fields_h5(path, r);
  const auto b = io::read_fields_h5(path);
  ASSERT_TRUE(b.halves.present);
  for (const auto& [x, y] : {std::pair{&r.halves.I_d, &b.halves.I_d},
                             {&r.halves.J_in, &b.halves.J_in},
                             {&r.halves.T_tot, &b.halves.T_tot}}) {
    expect_same(x->first, y->first, "first");
    expect_same(x->second, y->second, "second");
    expect_same(x->change, y->change, "change");
    EXPECT_EQ(x->change_dof, y->change_dof);
  }
  ASSERT_TRUE(b.frequency.present);
  EXPECT_EQ(b.frequency.smoothing, 1.0);
  EXPECT_EQ(b.frequency.restitution, 0.975);
  expect_same(b.frequency.phi_max, r.frequency.phi_max, "phi_max");
  expect_same(b.frequency.z_max, r.frequency.z_max, "z_max");
  ASSERT_EQ(b.frequency.splits.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto &x = r.frequency.splits[k], &y = b.frequency.splits[k];
    EXPECT_EQ(x.rule, y.rule);
    EXPECT_EQ(x.fraction, y.fraction);
    EXPECT_EQ(x.found, y.found);
    expect_same(x.z_b, y.z_b, "z_b");
    expect_same(x.M_g, y.M_g, "M_g");
    expect_same(x.rho_g, y.rho_g, "rho_g");
    expect_same(x.m_s, y.m_s, "m_s");
    expect_same(x.p_gas, y.p_gas, "p_gas");
    expect_same(x.p_load, y.p_load, "p_load");
    expect_same(x.omega_paper, y.omega_paper, "omega_paper");
    expect_same(x.omega_spring, y.omega_spring, "omega_spring");
    expect_same(x.omega_spring_ideal, y.omega_spring_ideal, "omega_spring_ideal");
  }
  // the CSVs: the halves appended to totals.csv, one row per rule in frequency_theory.csv
  const auto totals = io::read_csv((dir / "fields" / "totals.csv").string());
  auto column = [](const io::CsvTable& t, const std::string& name) {
    for (std::size_t c = 0; c < t.header.size(); ++c)
      if (t.header[c] == name) return t.columns[c];
    ADD_FAILURE() << "no column " << name;
    return std::vector<double>{};
  };
  EXPECT_EQ(column(totals, "I_d [m_1 g^(3/2) d_1^(-3/2)]")[0], 0.2);  // unchanged
  EXPECT_EQ(column(totals, "I_d_change [m_1 g^(3/2) d_1^(-3/2)]")[0], 0.002);
  EXPECT_EQ(column(totals, "T_tot_second_err [g d_1]")[0], 0.006);
  EXPECT_EQ(column(totals, "J_in_change_dof [1]")[0], 37.5);
  const auto ft = io::read_csv((dir / "fields" / "frequency_theory.csv").string());
  EXPECT_EQ(column(ft, "rule [1]"), (std::vector<double>{0, 1}));
  EXPECT_EQ(column(ft, "found [1]"), (std::vector<double>{1, 0}));
  EXPECT_EQ(column(ft, "omega_paper [sqrt(g/d_1)]")[0], 0.13);
  EXPECT_TRUE(std::isnan(column(ft, "omega_paper [sqrt(g/d_1)]")[1]));
  EXPECT_EQ(column(ft, "omega_spring_ideal_err [sqrt(g/d_1)]")[0], 0.003);
  bool named = false;
  for (const auto& c : ft.comment)
    if (c.find("0 phi_half 1 steepest_rise") != std::string::npos) named = true;
  EXPECT_TRUE(named);
}

TEST(FieldsH5, WithoutHalvesOrTheoryReadsAsAbsent) {
  const test_support::ScratchDir dir("fields_h5_older");
  const auto path = (dir / "FIELDS.h5").string();
  auto r = record();
  r.halves.present = false;
  r.frequency.present = false;
  io::write_fields_h5(path, r);
  const auto b = io::read_fields_h5(path);
  EXPECT_FALSE(b.halves.present);
  EXPECT_FALSE(b.frequency.present);
  EXPECT_TRUE(b.frequency.splits.empty());
  EXPECT_EQ(b.totals.I_d.value, 0.2);
}

// Each bad value: InputError naming the file and the dataset or attribute.
TEST(FieldsH5, BadHalvesOrTheoryAreRefused) {
  const test_support::ScratchDir dir("fields_h5_bad");
  const auto path = (dir / "FIELDS.h5").string();
  auto expect_bad = [&](core::FieldsRecord r, const std::string& fragment) {
    io::write_fields_h5(path, r);
    try {
      io::read_fields_h5(path);
      ADD_FAILURE() << "accepted: " << fragment;
    } catch (const io::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(fragment), std::string::npos) << m;
    }
  };
  auto r = record();
  r.frequency.splits[0].found = 2;
  expect_bad(r, "frequency_theory/found");
  r = record();
  r.frequency.splits[0].z_b.value = NAN;
  expect_bad(r, "frequency_theory/z_b: NaN at index 0 of a found split (phi_half)");
  r = record();
  r.frequency.splits[0].m_s.err = -1;
  expect_bad(r, "frequency_theory/m_s_err");
  r = record();
  r.frequency.splits[1].omega_paper.value = INFINITY;
  expect_bad(r, "frequency_theory/omega_paper");
  r = record();
  r.halves.I_d.change.value = INFINITY;
  expect_bad(r, "totals/I_d_change");
  r = record();
  r.halves.T_tot.change_dof = -1;
  expect_bad(r, "totals/T_tot_change_dof");
  r = record();
  r.frequency.phi_max.value = NAN;
  expect_bad(r, "frequency_theory/phi_max");
}

}  // namespace
