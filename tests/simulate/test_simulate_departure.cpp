// simulate and a RUN.json that departs from its family's scaling (a hand edit, N = 151 where
// the scaling gives 150): the run goes ahead, as the user may mean it, but says so on stderr and
// in its log, lists the departures in the JSON summary and records them in RUN.h5 (attribute
// departures); a RUN.json as scale writes it runs without a word about it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "build.h"
#include "core/scaling.h"
#include "files.h"
#include "io/params.h"
#include "io/run_h5.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

// The S_2 (N = 150) of a family (dissipative unless named) as scale writes it, run for t = 2.
nlohmann::json scaled_run(const std::string& family = "dissipative") {
  const auto ref =
      io::read_reference(test_support::kSourceDir + "/params/reference/" + family + ".json");
  core::RunSettings r;
  r.seed = 1;
  r.t_eq = 0;
  r.t_meas = 2;
  r.dt_block = 1;
  r.dt_snap = 0;
  return io::to_json(io::scaled_run_file(ref, core::scale_system(ref, 2), r, "test", "scaled"));
}

TEST(SimulateDeparture, AHandEditIsSaidInTheSummaryAndKeptInRunH5) {
  const test_support::ScratchDir dir("simulate_departure");
  const auto params = dir / "RUN.json", out = dir / "RUN.h5";
  auto j = scaled_run();
  test_support::write_file(params, j.dump(2));
  auto r = test_support::run_stage(
      "simulate", "--params " + params.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("departs"), std::string::npos) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(test_support::last_line(r.out)).contains("departures"));
  EXPECT_EQ(io::read_run_h5_attributes(out.string()).origin.departures, "");

  // N = 151 by hand: the finished RUN.h5 is replaced (the run goes ahead), with a word.
  j["system"]["N"] = 151;
  test_support::write_file(params, j.dump(2));
  r = test_support::run_stage(
      "simulate", "--params " + params.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string said = params.string() +
                           " departs from the scaling of its family dissipative: system.N = 151 "
                           "(the scaling gives 150); running it as written";
  EXPECT_NE(r.err.find("simulate: " + out.string() + ": " + said), std::string::npos) << r.err;
  EXPECT_NE(test_support::slurp(out.string() + ".log").find(said), std::string::npos);
  const nlohmann::json expected = {{"system.N", {{"value", 151}, {"scaled", 150}}}};
  EXPECT_EQ(nlohmann::json::parse(test_support::last_line(r.out))["departures"], expected);
  const auto rec = io::read_run_h5_attributes(out.string());
  EXPECT_EQ(rec.N, 151);
  EXPECT_EQ(nlohmann::json::parse(rec.origin.departures), expected);
}

// The thermal family's S_2 as scale writes it runs with no word of a departure (the floor's
// kind and T_w recomputed from the provenance) and a floor at rest; its T edited by hand is one.
TEST(SimulateDeparture, TheThermalFloorIsCheckedAgainstItsFamily) {
  const test_support::ScratchDir dir("simulate_departure_thermal");
  const auto params = dir / "RUN.json", out = dir / "RUN.h5";
  auto j = scaled_run("dissipative_thermal");
  ASSERT_EQ(j["system"]["floor"], nlohmann::json({{"kind", "thermal"}, {"T", 10.0}}));
  test_support::write_file(params, j.dump(2));
  auto r = test_support::run_stage(
      "simulate", "--params " + params.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("departs"), std::string::npos) << r.err;
  const auto summary = nlohmann::json::parse(test_support::last_line(r.out));
  EXPECT_FALSE(summary.contains("departures"));
  EXPECT_GT(summary["collisions_floor"].get<long>(), 0);
  EXPECT_LT(summary["energy_balance_rel_err"].get<double>(), 1e-9);
  for (double z : io::read_run_h5_series(out.string()).series.floor_z) EXPECT_EQ(z, 0.0);
  j["system"]["floor"]["T"] = 12.0;
  test_support::write_file(params, j.dump(2));
  r = test_support::run_stage(
      "simulate", "--params " + params.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("departs from the scaling of its family dissipative_thermal: "
                       "system.floor.T = 12.0 (the scaling gives 10.0)"),
            std::string::npos)
      << r.err;
}

// A provenance that cannot be checked (its reference damaged) is said, and the run goes ahead.
TEST(SimulateDeparture, AnUncheckableProvenanceIsSaid) {
  const test_support::ScratchDir dir("simulate_departure_uncheckable");
  auto j = scaled_run();
  j["provenance"]["reference"]["r"] = "0.9";
  test_support::write_file(dir / "RUN.json", j.dump(2));
  const auto r =
      test_support::run_stage("simulate", "--params " + (dir / "RUN.json").string() + " --out " +
                                              (dir / "RUN.h5").string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("cannot check the run against its family's scaling: " +
                       (dir / "RUN.json").string() +
                       " (provenance.reference): key r: must be a number, got \"0.9\""),
            std::string::npos)
      << r.err;
}

}  // namespace
