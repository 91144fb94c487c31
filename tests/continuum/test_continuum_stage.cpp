// The continuum stage binary (build/bin/continuum) on a synthetic FIELDS.h5: the simulated
// profiles are replaced by a continuum solution of the same S_d, so the floor_T mode at that
// solution's floor temperature must come back at distance ~0; the measured floor temperature;
// the output layout; and bad input (exit 2, a message naming the problem, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/scaling.h"
#include "hydro/column.h"
#include "io/csv.h"
#include "io/h5_file.h"
#include "io/params.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

test_support::Outcome run(const std::string& args) {
  return test_support::run_stage("continuum", args);
}

class ContinuumStage : public ::testing::Test {
 protected:
  test_support::ScratchDir dir{"continuum_stage"};
  core::ScaledSystem sd;
  hydro::ColumnSolution truth;
  std::vector<double> z;

  void SetUp() override {
    const auto ref =
        io::read_reference(std::string(PROJECT_SOURCE_DIR) + "/params/reference/dissipative.json");
    sd = core::scale_system(ref, 0.5);
    io::RunFile rf;
    auto& p = rf.params;
    p.scene = core::Scene::leidenfrost;
    p.system.d = sd.d;
    p.system.N = sd.N;
    p.system.r = sd.r;
    p.system.r_wall = sd.r_wall;
    p.system.t_c = sd.t_c;
    p.system.g = sd.g;
    p.system.l = sd.l;
    p.system.floor = {sd.A, sd.omega, 0};
    rf.provenance = {{"family", "dissipative"}};
    std::ofstream(dir / "RUN.json") << io::to_json(rf).dump(2);
    hydro::SolveOptions o;
    o.floor = hydro::FloorModel::floor_temperature;
    o.T_floor = 6.5;
    truth = hydro::solve_column(hydro::column_system(sd), o);
    ASSERT_TRUE(truth.converged) << truth.message;
    for (double x = -0.075; x < 30; x += 0.05) z.push_back(x);
    write_fields(dir / "FIELDS.h5", [](auto&) {});
  }
  // FIELDS.h5 holding the truth profiles; `edit` may change the datasets/attributes first.
  template <class Edit>
  void write_fields(const fs::path& path, Edit edit) {
    auto smp = hydro::sample_column(truth, z);
    struct F {
      std::vector<double> z, phi, T;
      double d, l;
      std::int64_t N;
      bool drop_T = false;
    } f{z, smp.phi, smp.T, sd.d, sd.l, sd.N};
    for (std::size_t k = 0; k < z.size(); ++k)
      if (f.phi[k] == 0) f.T[k] = 0;
    edit(f);
    io::H5Writer w(path.string());
    w.attr("/", "d", f.d);
    w.attr("/", "l", f.l);
    w.attr("/", "N", f.N);
    for (const auto& [name, v] : {std::pair<const char*, double>{"mass", sd.d * sd.d * sd.d},
                                  {"g", sd.g},
                                  {"r", sd.r},
                                  {"r_wall", sd.r_wall},
                                  {"A", sd.A},
                                  {"omega", sd.omega}})
      w.attr("/", name, v);
    w.write("profiles/z", f.z);
    w.write("profiles/phi", f.phi);
    if (!f.drop_T) w.write("profiles/T", f.T);
    w.write("profiles/phi_err", std::vector<double>(f.z.size(), 0.001));
    w.write("profiles/T_err", std::vector<double>(f.z.size(), 0.01));
    w.attr("totals", "J_in", truth.q0);
    w.commit();
  }
  std::string args(const fs::path& fields, const fs::path& out) const {
    return "--fields " + fields.string() + " --out " + out.string();
  }
};

TEST_F(ContinuumStage, ReproducesItsOwnSolutionAndWritesTheLayout) {
  const auto out = dir / "out" / "CONTINUUM.h5";
  fs::create_directories(out.parent_path());
  const auto r = run(args(dir / "FIELDS.h5", out) + " --floor-T 6.5");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["floor_T"]["phi_Linf"].get<double>(), 1e-6);
  EXPECT_LT(j["floor_T"]["T_Linf"].get<double>(), 1e-6);
  EXPECT_GT(j["floor_T"]["n_compared"].get<long>(), 100);
  EXPECT_LT(j["floor_T"]["T_Linf_zd"].get<double>(), 1e-6);
  EXPECT_LE(j["wall_input"]["T_Linf_zd"].get<double>(), j["wall_input"]["T_Linf"].get<double>());
  EXPECT_NEAR(j["floor_T"]["T_floor"].get<double>(), 6.5, 1e-12);
  EXPECT_NEAR(j["floor_T"]["q0"].get<double>(), truth.q0, 1e-9 * truth.q0);
  // the wall_input mode solves its own T(0) and differs from the truth
  EXPECT_GT(j["wall_input"]["T_L2"].get<double>(), 1e-3);
  EXPECT_LT(std::abs(j["wall_input"]["mass_error"].get<double>()), 1e-6);
  EXPECT_NEAR(j["J_in_sim"].get<double>(), truth.q0, 1e-12);

  io::H5Reader h(out.string());
  for (const std::string g : {"wall_input", "floor_T"}) {
    EXPECT_EQ(h.doubles(g + "/z"), z);
    EXPECT_EQ(h.doubles(g + "/phi").size(), z.size());
    EXPECT_EQ(h.doubles(g + "/T").size(), z.size());
    EXPECT_EQ(h.attr_int(g, "converged"), 1);
    EXPECT_LT(std::abs(h.attr_double(g, "q_end_rel")), 1e-6);
  }
  EXPECT_NE(h.attr_string("/", "closures").find("Garzo"), std::string::npos);
  const auto phi = h.doubles("floor_T/phi");
  EXPECT_EQ(phi[0], 0.0);  // below the floor
  const auto csv = io::read_csv((out.parent_path() / "continuum.csv").string());
  ASSERT_EQ(csv.header.size(), 11u);
  EXPECT_EQ(csv.header[0], "z [d_1]");
  EXPECT_EQ(csv.columns[0], z);
}

TEST_F(ContinuumStage, AcceptsRoundOffBelowZeroInT) {
  // coarsegrain's T = (1/3)(<v^2> - |<v>|^2) can be -3e-16 in a slab of resting particles
  write_fields(dir / "ulp.h5", [](auto& f) { f.T[400] = -3e-16; });
  const auto r = run(args(dir / "ulp.h5", dir / "C.h5") + " --floor-T 6.5");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(ContinuumStage, MeasuresTheFloorTemperatureNextToTheFloor) {
  const auto out = dir / "CONTINUUM.h5";
  const auto r = run(args(dir / "FIELDS.h5", out));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // slab centres in [0, max(d/10, first slab)] = {0.025}: the truth's T there
  const auto smp = hydro::sample_column(truth, {0.025});
  EXPECT_NEAR(j["floor_T"]["T_floor"].get<double>(), smp.T[0], 1e-12);
}

TEST_F(ContinuumStage, BadInputExitsTwoAndWritesNothing) {
  const auto out = dir / "bad" / "CONTINUUM.h5";
  fs::create_directories(out.parent_path());
  auto expect_bad = [&](const std::string& a, const std::string& fragment) {
    const auto r = run(a);
    EXPECT_EQ(r.code, 2) << a << "\n" << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.parent_path() / "continuum.csv"));
  };
  expect_bad(args(dir / "missing.h5", out), "missing.h5");
  write_fields(dir / "noN.h5", [](auto& f) { f.N = 0; });
  expect_bad(args(dir / "noN.h5", out), "must be positive");
  write_fields(dir / "noT.h5", [](auto& f) { f.drop_T = true; });
  expect_bad(args(dir / "noT.h5", out), "profiles/T");
  write_fields(dir / "neg.h5", [](auto& f) { f.phi[10] = -0.1; });
  expect_bad(args(dir / "neg.h5", out), "phi in [0, 0.9069]");
  write_fields(dir / "negT.h5", [](auto& f) { f.T[100] = -0.01; });
  expect_bad(args(dir / "negT.h5", out), "profiles/T");
  write_fields(dir / "empty.h5", [](auto& f) {
    for (auto& x : f.phi) x = 0;
  });
  expect_bad(args(dir / "empty.h5", out), "--floor-T");
  expect_bad(args(dir / "FIELDS.h5", out) + " --mu-scale 2", "--mu-scale");
  expect_bad(args(dir / "FIELDS.h5", out) + " --floor-T -1", "--floor-T");
  expect_bad(args(dir / "FIELDS.h5", out) + " --wall-density foo", "--wall-density");
}

}  // namespace
