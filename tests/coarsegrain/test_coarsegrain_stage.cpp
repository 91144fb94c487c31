// build/bin/coarsegrain on synthetic RUN.h5 files: a good pair of seeds gives the exact phi of
// the particles put in; every kind of bad input exits 2 with a message naming the file and
// writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/profile_sampler.h"
#include "core/slab_volume.h"
#include "files.h"
#include "io/csv.h"
#include "io/fields_h5.h"
#include "io/h5_file.h"
#include "io/run_h5.h"
#include "leidenfrost_record.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

test_support::Outcome run(const std::string& args) {
  return test_support::run_stage("coarsegrain", args);
}

// A leidenfrost record: 3 particles at fixed heights, velocities alternating by sample.
core::RunRecord record(std::uint64_t seed, double d = 1, std::int64_t N = 3, double z_top = 6) {
  const double dz = 0.05, A = 0.1, l = 5;
  const double z_lo = core::ProfileSampler::z_lo_for(A, dz);
  core::ProfileSampler s(d, d * d * d, dz, z_lo, z_top);
  core::ProfileBlocks pb;
  std::vector<double> pos, vel;
  for (std::int64_t i = 0; i < N; ++i) {
    const auto x = static_cast<double>(i);
    pos.insert(pos.end(), {1.0 + x, 2.0, 1.0 + 1.5 * x});
  }
  for (int b = 0; b < 10; ++b) {
    for (int k = 0; k < 5; ++k) {
      vel.clear();
      for (std::int64_t i = 0; i < N; ++i) vel.insert(vel.end(), {0.0, 0.0, k % 2 ? 1.0 : -1.0});
      s.add_sample(pos, vel);
    }
    s.close_block(10 + b, 1, pb);
  }
  auto r = test_support::leidenfrost_record(d, l, N, 10, 10);
  // coarsegrain copies the restitutions and the floor drive from the run's RUN.json
  r.run_json = test_support::slurp(fs::path(test_support::kSourceDir) /
                                   "tests/coarsegrain/leidenfrost_short.json");
  r.seed = seed;
  r.code_version = "test";
  r.z_top = z_top;
  r.events = {{"pair", 0}, {"floor", 0}};
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.01 * i;
    auto& ts = r.series;
    ts.time.push_back(t);
    ts.step.push_back(i);
    ts.z_cm.push_back(2.5);
    ts.kinetic_energy.push_back(1.5);
    ts.potential_energy.push_back(7.5);
    ts.dissipated_energy.push_back(0.5 * t);
    ts.floor_work.push_back(0.5 * t + 0.01 * std::sin(t));
    ts.floor_z.push_back(A * std::sin(30 * t));
  }
  core::Snapshot snap;
  snap.time = 20;
  snap.step = 2000;
  snap.position = pos;
  snap.velocity = vel;
  r.snapshots.push_back(snap);
  r.profiles = pb;
  return r;
}

class CoarsegrainStage : public ::testing::Test {
 protected:
  void SetUp() override {
    io::write_run_h5((dir / "s1.h5").string(), record(1));
    io::write_run_h5((dir / "s2.h5").string(), record(2));
  }
  std::string p(const std::string& name) const { return (dir / name).string(); }
  // exit 2, the message names `file` and contains `fragment`, nothing written
  void expect_bad(const std::string& args, const std::string& file, const std::string& fragment) {
    const auto r = run("--out " + p("out/FIELDS.h5") + " " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    std::printf("  %s", r.err.c_str());
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "FIELDS.h5"));
    EXPECT_FALSE(fs::exists(dir / "out" / "fields"));
    if (fs::exists(dir / "out")) {
      EXPECT_TRUE(fs::is_empty(dir / "out"));
    }
  }
  test_support::ScratchDir dir{"coarsegrain_stage"};
};

TEST_F(CoarsegrainStage, GoodSeedsGiveExactPhi) {
  const auto r = run("--out " + p("out/FIELDS.h5") + " --dz 0.1 " + p("s1.h5") + " " + p("s2.h5"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"I_d", "I_d_err", "J_in", "J_in_err", "T_tot", "T_tot_err",
                        "energy_closure", "energy_closure_err", "N_recovered", "N_recovered_err"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["N_recovered"].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(j["I_d"].get<double>(), 0.5 / 25, 1e-12);
  EXPECT_NEAR(j["T_tot"].get<double>(), (1.0 - 0.2 * 0.2) / 3.0, 1e-12);  // <v_z> = -1/5
  io::H5Reader h(p("out/FIELDS.h5"));
  const auto z = h.doubles("profiles/z"), phi = h.doubles("profiles/phi");
  EXPECT_DOUBLE_EQ(h.attr_double("/", "dz"), 0.1);
  ASSERT_EQ(z.size(), 61u);  // (6 + 0.1) / 0.1
  for (std::size_t k = 0; k < z.size(); ++k) {
    double v = 0;
    for (int i = 0; i < 3; ++i)
      v += core::sphere_slab_volume(1.0 + 1.5 * i, 1, z[k] - 0.05, z[k] + 0.05);
    EXPECT_NEAR(phi[k], v / (25 * 0.1), 1e-13) << k;
  }
  const auto csv = io::read_csv(p("out/fields/profiles.csv"));
  ASSERT_EQ(csv.header.size(), 7u);
  EXPECT_EQ(csv.header[0], "z [d_1]");
  EXPECT_EQ(csv.columns[1].size(), 61u);
  EXPECT_NEAR(csv.columns[1][20], phi[20], 1e-15);
  EXPECT_TRUE(fs::exists(dir / "out" / "fields" / "hydrostatic.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "fields" / "totals.csv"));
  // The reader returns what the degrees of freedom of the errors need: the seeds, the blocks,
  // and each total's two errors, of which its error is the larger.
  const auto f = io::read_fields_h5(p("out/FIELDS.h5"));
  EXPECT_EQ(f.seeds.size(), 2u);
  EXPECT_EQ(f.totals.runs, 2);
  EXPECT_EQ(f.totals.blocks, h.attr_int("/", "blocks"));
  EXPECT_GT(f.totals.blocks, 0);
  EXPECT_EQ(f.totals.T_tot.err_seeds, h.attr_double("totals", "T_tot_err_seeds"));
  EXPECT_EQ(f.totals.T_tot.err_blocks, h.attr_double("totals", "T_tot_err_blocks"));
  EXPECT_EQ(f.totals.T_tot.err, std::max(f.totals.T_tot.err_seeds, f.totals.T_tot.err_blocks));
  EXPECT_DOUBLE_EQ(f.totals.t_meas, h.attr_double("/", "t_meas_total"));
  // the halves of the window: D(t) = t / 2 is linear, so both halves dissipate 0.5 / 25 and the
  // change is 0; the velocities repeat in every block, so T*_tot does not change either
  ASSERT_TRUE(f.halves.present);
  EXPECT_NEAR(f.halves.I_d.first.value, 0.5 / 25, 1e-12);
  EXPECT_NEAR(f.halves.I_d.second.value, 0.5 / 25, 1e-12);
  EXPECT_NEAR(f.halves.I_d.change.value, 0.0, 1e-12);
  EXPECT_NEAR(f.halves.T_tot.change.value, 0.0, 1e-12);
  EXPECT_EQ(f.halves.I_d.change_dof, 1.0);  // two seeds, equal errors: the seeds' R - 1
  for (const char* k : {"I_d_change", "I_d_change_err", "J_in_change", "T_tot_change",
                        "omega_paper_phi_half", "omega_spring_steepest_rise"})
    EXPECT_TRUE(j.contains(k)) << k;
  // the frequency theory: one row per rule, in FIELDS.h5 and in fields/frequency_theory.csv
  ASSERT_TRUE(f.frequency.present);
  ASSERT_EQ(f.frequency.splits.size(), 3u);
  EXPECT_EQ(f.frequency.splits[0].rule, "phi_half");
  EXPECT_EQ(f.frequency.restitution, 0.9);  // leidenfrost_short.json system.r
  const auto ft = io::read_csv(p("out/fields/frequency_theory.csv"));
  ASSERT_EQ(ft.columns.size(), 24u);
  EXPECT_EQ(ft.columns[0].size(), 3u);
  const auto totals = io::read_csv(p("out/fields/totals.csv"));
  EXPECT_EQ(totals.header[0], "I_d [m_1 g^(3/2) d_1^(-3/2)]");  // the old columns first
  EXPECT_EQ(totals.header.back(), "T_tot_change_dof [1]");
}

TEST_F(CoarsegrainStage, MissingFile) {
  expect_bad(p("s1.h5") + " " + p("nope.h5"), p("nope.h5"), "no such file");
}

TEST_F(CoarsegrainStage, TruncatedFile) {
  const auto size = fs::file_size(dir / "s2.h5");
  fs::copy_file(dir / "s2.h5", dir / "cut.h5");
  fs::resize_file(dir / "cut.h5", size / 2);
  expect_bad(p("s1.h5") + " " + p("cut.h5"), p("cut.h5"), "");
}

TEST_F(CoarsegrainStage, CorruptFile) {
  std::ofstream(dir / "junk.h5") << "this is not an HDF5 file\n";
  expect_bad(p("junk.h5"), p("junk.h5"), "");
}

TEST_F(CoarsegrainStage, OtherScene) {
  auto r = record(3);
  r.scene = "ball";
  r.profiles = core::ProfileBlocks{};
  io::write_run_h5(p("ball.h5"), r);
  expect_bad(p("s1.h5") + " " + p("ball.h5"), p("ball.h5"), "leidenfrost");
}

TEST_F(CoarsegrainStage, DifferentSystemsMixed) {
  io::write_run_h5(p("d05.h5"), record(4, 0.5));
  expect_bad(p("s1.h5") + " " + p("d05.h5"), p("d05.h5"), "one S_d");
  io::write_run_h5(p("n4.h5"), record(5, 1, 4));
  expect_bad(p("s1.h5") + " " + p("n4.h5"), p("n4.h5"), "N = 4");
  io::write_run_h5(p("top.h5"), record(6, 1, 3, 8));
  expect_bad(p("s1.h5") + " " + p("top.h5"), p("top.h5"), "n_slabs");
}

TEST_F(CoarsegrainStage, SameSeedTwice) {
  fs::copy_file(dir / "s1.h5", dir / "copy.h5");
  expect_bad(p("s1.h5") + " " + p("copy.h5"), p("copy.h5"), "seed 1");
}

TEST_F(CoarsegrainStage, BadDz) {
  expect_bad("--dz 0.07 " + p("s1.h5"), p("s1.h5"), "not a multiple");
  expect_bad("--dz 100 " + p("s1.h5"), p("s1.h5"), "higher than the column");
  expect_bad("--dz 0.15 " + p("s1.h5"), p("s1.h5"), "not a multiple of 3");  // 122 slabs
  expect_bad("--dz -0.1 " + p("s1.h5"), "--dz", "must be > 0");
}

TEST_F(CoarsegrainStage, HelpAndUsage) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run(p("s1.h5")).code, 2);  // no --out
}

}  // namespace
