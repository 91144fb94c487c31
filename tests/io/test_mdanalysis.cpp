// Independent reader: MDAnalysis's H5MDReader (tests/io/mdanalysis_check.py) must read the
// positions, velocities and box of every frame of a RUN.h5 that we wrote from known values.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/number_text.h"
#include "io/run_h5.h"
#include "stage_runner.h"
#include "synthetic_record.h"

namespace fs = std::filesystem;

namespace {

std::string triples(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); i += 3)
    s += (i ? ", [" : "[") + core::number_text(v[i]) + ", " + core::number_text(v[i + 1]) + ", " +
         core::number_text(v[i + 2]) + "]";
  return s + "]";
}

// The expected.json of mdanalysis_check.py for `r`, with every position shifted by `shift`.
std::string expected_json(const core::RunRecord& r, double shift) {
  std::string s = "{\"n_atoms\": " + std::to_string(r.N) + ",\n \"boundary\": " +
                  (r.scene == "box" ? "[\"periodic\", \"periodic\", \"periodic\"]"
                                    : "[\"periodic\", \"periodic\", \"none\"]") +
                  ",\n \"frames\": [";
  const double lx = r.scene == "box" ? r.L : r.l, lz = r.scene == "box" ? r.L : r.z_top;
  for (std::size_t t = 0; t < r.snapshots.size(); ++t) {
    const auto& snap = r.snapshots[t];
    auto pos = snap.position;
    for (auto& x : pos) x += shift;
    s += std::string(t ? ",\n  " : "\n  ") + "{\"step\": " + std::to_string(snap.step) +
         ", \"time\": " + core::number_text(snap.time) + ", \"edges\": [" + core::number_text(lx) +
         ", " + core::number_text(lx) + ", " + core::number_text(lz) +
         "], \"positions\": " + triples(pos) + ", \"velocities\": " + triples(snap.velocity) + "}";
  }
  return s + "]}\n";
}

// mdanalysis_check.py on `h5` against `json`: its exit code, with its output on failure.
int run_check(const std::string& python, const fs::path& h5, const fs::path& json) {
  const auto r = test_support::run({python, "-W", "ignore::DeprecationWarning",
                                    test_support::kSourceDir + "/tests/io/mdanalysis_check.py",
                                    h5.string(), json.string()});
  if (r.code != 0) std::printf("%s%s", r.out.c_str(), r.err.c_str());
  return r.code;
}

}  // namespace

TEST(MdanalysisReadsRunH5, PositionsVelocitiesAndBoxOfEveryFrame) {
  const std::string python = test_support::python_with("MDAnalysis, h5py");
  ASSERT_FALSE(python.empty()) << "no python3 with MDAnalysis and h5py (Debian "
                                  "python3-mdanalysis, python3-h5py)";
  const test_support::ScratchDir dir("mdanalysis");
  for (const std::string scene : {"leidenfrost", "box"}) {
    SCOPED_TRACE(scene);
    // Known positions inside the box: particle i in frame t at (0.5 + i, 1 + 0.25 t, 2 + i t).
    auto rec = h5test::synthetic_record(scene, 6, 4, 20, 2, 5);
    rec.l = 6.0;
    rec.z_top = 9.5;
    rec.L = 8.0;
    for (std::size_t t = 0; t < rec.snapshots.size(); ++t)
      for (std::size_t i = 0; i < 6; ++i) {
        const double ti = static_cast<double>(t), ii = static_cast<double>(i);
        rec.snapshots[t].position[3 * i] = 0.5 + ii;
        rec.snapshots[t].position[3 * i + 1] = 1.0 + 0.25 * ti;
        rec.snapshots[t].position[3 * i + 2] = 2.0 + ii * ti;
        rec.snapshots[t].velocity[3 * i] = -ii;
        rec.snapshots[t].velocity[3 * i + 1] = 0.125 * ti;
        rec.snapshots[t].velocity[3 * i + 2] = 3.0;
      }
    const auto h5 = dir / (scene + ".h5");
    io::write_run_h5(h5.string(), rec);
    std::ofstream(dir / "expected.json") << expected_json(rec, 0.0);
    EXPECT_EQ(run_check(python, h5, dir / "expected.json"), 0);
    // The check can fail: positions off by 0.01 must be reported.
    std::ofstream(dir / "wrong.json") << expected_json(rec, 0.01);
    EXPECT_EQ(run_check(python, h5, dir / "wrong.json"), 1);
  }
}
