// simulate with a chained start (RUN.json `start.profile`): the profile file is read,
// named in the summary and recorded in RUN.h5; a missing or malformed one is bad input (exit 2,
// the message names the RUN.json, the key and the FIELDS.h5, and nothing is written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "build.h"
#include "files.h"
#include "io/h5_file.h"
#include "io/run_h5.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

// simulate's exit code, stdout (the JSON summary) and stdout and stderr together
struct Result {
  int code;
  std::string summary, out;
};

class SimulateStart : public ::testing::Test {
 protected:
  // one folder per test: ctest -j runs the cases of this fixture in parallel processes
  test_support::ScratchDir dir{"simulate_start"};
  void SetUp() override {
    fs::create_directories(dir / "parent");
    fs::create_directories(dir / "child");
  }

  // The short d = 1 run of tests/coarsegrain, shortened further, starting from
  // ../parent/FIELDS.h5.
  fs::path run_json() {
    std::ifstream in(test_support::kSourceDir + "/tests/coarsegrain/leidenfrost_short.json");
    auto j = nlohmann::json::parse(in);
    j["run"]["t_eq"] = 2;
    j["run"]["t_meas"] = 4;
    j["start"] = {{"profile", "../parent/FIELDS.h5"}};
    const auto p = dir / "child" / "RUN.json";
    std::ofstream(p) << j.dump(2);
    return p;
  }
  // A FIELDS.h5 with a dense bed (phi 0.6, T 0.5) between z = 3 and 3 + 300 (pi/6)/(25 0.6);
  // with layer_peak, every 20th slab of the bed holds that packing fraction instead (the
  // slab-resolved peaks of a layered bed).
  void write_fields(double phi_bed, double layer_peak = 0) {
    std::vector<double> z, phi, T;
    for (int k = 0; k < 400; ++k) {
      z.push_back(0.025 + 0.05 * k);
      const bool bed = z.back() > 3 && z.back() < 3 + 300 * M_PI / 6 / (25 * 0.6);
      phi.push_back(!bed ? 0.0 : layer_peak > 0 && k % 20 == 0 ? layer_peak : phi_bed);
      T.push_back(bed ? 0.5 : 0.0);
    }
    io::H5Writer w((dir / "parent" / "FIELDS.h5").string());
    w.write("profiles/z", z);
    w.write("profiles/phi", phi);
    w.write("profiles/T", T);
    w.commit();
  }
  Result simulate(const fs::path& params) {
    const auto r =
        test_support::run_stage("simulate", "--quiet --params " + params.string() + " --out " +
                                                (dir / "child" / "RUN.h5").string());
    return {r.code, r.out, r.out + r.err};
  }
};

TEST_F(SimulateStart, RunsFromTheProfileAndRecordsIt) {
  write_fields(0.6);
  const auto r = simulate(run_json());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(test_support::last_line(r.summary));
  EXPECT_NE(j["start_profile"].get<std::string>().find("parent/FIELDS.h5"), std::string::npos);
  EXPECT_LT(j["energy_balance_rel_err"].get<double>(), 1e-9);
  const auto rec = io::read_run_h5_series((dir / "child" / "RUN.h5").string());
  EXPECT_NE(rec.run_json.find("\"profile\""), std::string::npos);  // RUN.json kept in RUN.h5
  // the bed starts where the profile puts it: z_cm(0) = 3 + half the bed height, within a layer
  const double bed = 300 * M_PI / 6 / (25 * 0.6);
  EXPECT_NEAR(rec.series.z_cm.front(), 3 + bed / 2, 0.5);
}

TEST_F(SimulateStart, LayerPeaksAboveClosePackingAreAccepted) {
  // The quick study's S_2 profile peaks at phi = 0.7504 in a layer (a slab through the
  // centres of a hexagonal layer can hold up to 0.9069); its S_1 must start from it.
  write_fields(0.6, 0.76);
  const auto r = simulate(run_json());
  ASSERT_EQ(r.code, 0) << r.out;
}

TEST_F(SimulateStart, MissingOrMalformedProfileIsBadInputAndWritesNothing) {
  const auto params = run_json();
  auto r = simulate(params);  // no parent FIELDS.h5 yet
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("RUN.json: key start.profile"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no such file"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "child" / "RUN.h5"));

  write_fields(-0.1);  // a negative packing fraction
  r = simulate(params);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("profiles/phi"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "child" / "RUN.h5"));

  write_fields(0.6, 0.95);  // denser than one hexagonal layer: not a packing fraction
  r = simulate(params);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("phi in [0, 0.9069]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "child" / "RUN.h5"));

  auto j = nlohmann::json::parse(std::ifstream(params));  // start.profile of the wrong type
  j["start"]["profile"] = 3;
  std::ofstream(params) << j.dump(2);
  r = simulate(params);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("key start.profile: must be a string"), std::string::npos) << r.out;
}

}  // namespace
