// An engine-produced RUN.h5 read by an independent H5MD reader: MDAnalysis's H5MDReader, via
// tests/io/mdanalysis_check.py (float32 inside MDAnalysis: relative tolerance 1e-6). The
// simulate binary writes RUN.h5 for a Leidenfrost and a box run; the expected positions,
// velocities, box edges, times and steps of every frame come from io::read_run_h5, and those
// in turn must equal bit for bit the snapshots of the same run made in this process
// (core::Simulation), so the chain engine -> file -> MDAnalysis is checked end to end.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/simulation.h"
#include "io/params.h"
#include "io/run_h5.h"
#include "stage_runner.h"

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string triples(const std::vector<double>& v, double shift) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); i += 3)
    s += (i ? ", [" : "[") + num(v[i] + shift) + ", " + num(v[i + 1] + shift) + ", " +
         num(v[i + 2] + shift) + "]";
  return s + "]";
}

// The expected.json of tests/io/mdanalysis_check.py, positions shifted by `shift`.
std::string expected_json(const core::RunRecord& r, double shift) {
  const bool box = r.scene == "box";
  const double lx = box ? r.L : r.l, lz = box ? r.L : r.z_top;
  std::string s = "{\"n_atoms\": " + std::to_string(r.N) + ",\n \"boundary\": " +
                  (box ? "[\"periodic\", \"periodic\", \"periodic\"]"
                       : "[\"periodic\", \"periodic\", \"none\"]") +
                  ",\n \"frames\": [";
  for (std::size_t t = 0; t < r.snapshots.size(); ++t) {
    const auto& snap = r.snapshots[t];
    s += std::string(t ? ",\n  " : "\n  ") + "{\"step\": " + std::to_string(snap.step) +
         ", \"time\": " + num(snap.time) + ", \"edges\": [" + num(lx) + ", " + num(lx) + ", " +
         num(lz) + "], \"positions\": " + triples(snap.position, shift) +
         ", \"velocities\": " + triples(snap.velocity, 0) + "}";
  }
  return s + "]}\n";
}

TEST(MdanalysisReadsEngineRunH5, LeidenfrostAndBox) {
  const std::string python = test_support::python_with("MDAnalysis, h5py");
  ASSERT_FALSE(python.empty()) << "no python3 with MDAnalysis and h5py (Debian python3-mdanalysis)";
  const test_support::ScratchDir dir("simulate_mdanalysis");
  for (const std::string name : {"mda_leidenfrost", "mda_box"}) {
    SCOPED_TRACE(name);
    const std::string params = test_support::kSourceDir + "/tests/simulate/" + name + ".json";
    const auto h5 = dir / (name + ".h5");
    const auto made =
        test_support::run_stage("simulate", "--quiet --params " + params + " --out " + h5.string());
    ASSERT_EQ(made.code, 0) << made.err;
    const auto rec = io::read_run_h5(h5.string());
    ASSERT_EQ(rec.snapshots.size(), 6u);  // the initial state, then every dt_snap to the end
    // The file holds exactly what the engine produced (the same run in this process).
    const auto file = io::read_run_file(params);
    core::Simulation sim(file.params, "{}");
    ASSERT_TRUE(sim.run({}));
    const auto& mine = sim.record().snapshots;
    ASSERT_EQ(mine.size(), rec.snapshots.size());
    for (std::size_t t = 0; t < mine.size(); ++t) {
      EXPECT_EQ(mine[t].time, rec.snapshots[t].time);
      EXPECT_EQ(mine[t].step, rec.snapshots[t].step);
      EXPECT_EQ(mine[t].position, rec.snapshots[t].position) << "frame " << t;
      EXPECT_EQ(mine[t].velocity, rec.snapshots[t].velocity) << "frame " << t;
      EXPECT_EQ(mine[t].image, rec.snapshots[t].image) << "frame " << t;
    }
    // MDAnalysis reads the same frames; and it would notice positions off by 0.01.
    std::ofstream(dir / "expected.json") << expected_json(rec, 0);
    std::ofstream(dir / "wrong.json") << expected_json(rec, 0.01);
    const auto check = [&](const fs::path& json) {
      return test_support::run({python, "-W", "ignore::DeprecationWarning",
                                test_support::kSourceDir + "/tests/io/mdanalysis_check.py",
                                h5.string(), json.string()});
    };
    const auto right = check(dir / "expected.json");
    EXPECT_EQ(right.code, 0) << right.out << right.err;
    EXPECT_EQ(check(dir / "wrong.json").code, 1);
  }
}

}  // namespace
