// An engine-produced RUN.h5 read by an independent H5MD reader: MDAnalysis's H5MDReader, via
// tests/io/mdanalysis_check.py (float32 inside MDAnalysis: relative tolerance 1e-6). The
// simulate binary writes RUN.h5 for a Leidenfrost and a box run; the expected positions,
// velocities, box edges, times and steps of every frame come from io::read_run_h5, and those
// in turn must equal bit for bit the snapshots of the same run made in this process
// (core::Simulation), so the chain engine -> file -> MDAnalysis is checked end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/simulation.h"
#include "io/params.h"
#include "io/run_h5.h"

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

std::string find_python() {
  for (const std::string candidate : {"/usr/bin/python3", "python3"})
    if (std::system(
            (candidate + " -W ignore -c 'import MDAnalysis, h5py' > /dev/null 2>&1").c_str()) == 0)
      return candidate;
  return "";
}

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(MdanalysisReadsEngineRunH5, LeidenfrostAndBox) {
  const std::string python = find_python();
  ASSERT_FALSE(python.empty()) << "no python3 with MDAnalysis and h5py (Debian python3-mdanalysis)";
  const auto dir = fs::temp_directory_path() / ("engine_mda_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const std::string name : {"mda_leidenfrost", "mda_box"}) {
    SCOPED_TRACE(name);
    const std::string params = PROJECT_SOURCE_DIR "/tests/simulate/" + name + ".json";
    const auto h5 = dir / (name + ".h5");
    ASSERT_EQ(run(std::string(BIN_DIR "/simulate --quiet --params ") + params + " --out " +
                  h5.string() + " > /dev/null"),
              0);
    const auto rec = io::read_run_h5(h5.string());
    ASSERT_EQ(rec.snapshots.size(), 5u);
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
    }
    // MDAnalysis reads the same frames; and it would notice positions off by 0.01.
    std::ofstream(dir / "expected.json") << expected_json(rec, 0);
    std::ofstream(dir / "wrong.json") << expected_json(rec, 0.01);
    const std::string check = python +
                              " -W ignore::DeprecationWarning " PROJECT_SOURCE_DIR
                              "/tests/io/mdanalysis_check.py '" +
                              h5.string() + "' '";
    EXPECT_EQ(run(check + (dir / "expected.json").string() + "'"), 0);
    EXPECT_EQ(run(check + (dir / "wrong.json").string() + "' 2> /dev/null"), 1);
  }
  fs::remove_all(dir);
}

}  // namespace
