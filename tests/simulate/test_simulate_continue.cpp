// Continue and branch through the simulate binary (docs/HOWTO.md, "Continue and branch").
// --extend: a finished run continued to a longer t_meas gives every dataset and attribute of the
// run of that window from the start, bit for bit (h5_compare.py; only wall_s, code_version and
// the extension's own record differ), also when extended twice, from --t-meas, and after an
// interrupted extension resumed; a full disk during an extension leaves the shorter run as it
// was; a mismatched RUN.json or RUN.h5 is refused with exit 2, a message naming the file and the
// key, and the RUN.h5 left as it was. start_from: a run starts from the final state of another
// (same particles, the source recorded in its attributes, a lower restitution dissipating more);
// mismatched or unfinished sources are refused alike.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "build.h"
#include "files.h"
#include "io/run_h5.h"
#include "stage_runner.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A short d = 1 Leidenfrost column: the window done is t_meas 6 after t_eq 4, so t_end = 10.
json leidenfrost(double dt_snap) {
  auto j = json::parse(R"({
    "scene": "leidenfrost",
    "system": {"d": 1, "N": 300, "r": 0.9, "r_wall": 0.9, "t_c": 1e-5, "g": 1, "l": 5,
               "floor": {"A": 0.1, "omega": 30, "phase": 0}},
    "run": {"seed": 5, "T0": 1, "t_eq": 4, "t_meas": 6, "dt_ts": 0.01, "dt_prof": 0.1,
            "dt_snap": 5, "dz": 0.05, "dt_block": 1, "z_top": 60},
    "provenance": {"note": "tests/simulate: continue and branch"}})");
  j["run"]["dt_snap"] = dt_snap;
  return j;
}

// A cooling gas in the periodic box (no profiles, per-tick pressure sums).
json box() {
  return json::parse(R"({
    "scene": "box",
    "system": {"d": 1, "N": 256, "r": 0.9, "r_wall": 1, "t_c": 0, "g": 0, "L": 8},
    "run": {"seed": 3, "T0": 1, "t_eq": 2, "t_meas": 3, "dt_ts": 0.01, "dt_prof": 0.1,
            "dt_snap": 1, "dz": 0.05, "dt_block": 1}})");
}

json with_t_meas(json j, double t_meas) {
  j["run"]["t_meas"] = t_meas;
  return j;
}

class Continue : public ::testing::Test {
 protected:
  void SetUp() override {
    python_ = test_support::python_with("h5py");
    ASSERT_FALSE(python_.empty()) << "no python3 with h5py (Debian python3-h5py)";
  }
  test_support::ScratchDir dir{"simulate_continue"};
  std::string python_;

  fs::path write(const std::string& name, const json& j) {
    const auto p = dir / name;
    fs::create_directories(p.parent_path());
    test_support::write_file(p, j.dump(2) + "\n");
    return p;
  }
  test_support::Outcome simulate(const fs::path& params, const fs::path& out,
                                 const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {test_support::kBinDir + "/simulate",
                                     "--quiet",
                                     "--params",
                                     params.string(),
                                     "--out",
                                     out.string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return test_support::run(argv);
  }
  // Runs `j` as `name`.json into `name`.h5; asserts success.
  fs::path run(const std::string& name, const json& j, const std::vector<std::string>& extra = {}) {
    const auto out = dir / (name + ".h5");
    const auto o = simulate(write(name + ".json", j), out, extra);
    EXPECT_EQ(o.code, 0) << o.err;
    return out;
  }
  // h5_compare.py: 0 identical, 1 different.
  int compare(const fs::path& a, const fs::path& b) {
    const auto r =
        test_support::run({python_, test_support::kSourceDir + "/tests/simulate/h5_compare.py",
                           a.string(), b.string()});
    if (r.code != 0) std::printf("%s%s", r.out.c_str(), r.err.c_str());
    return r.code;
  }
};

// ---- --extend ----------------------------------------------------------------------------------

class ExtendScene : public Continue, public ::testing::WithParamInterface<int> {
 protected:
  // 0: the end t = 10 is one of the snapshots (dt_snap 5); 1: it is not (dt_snap 4); 2: the box.
  json base() const { return GetParam() == 2 ? box() : leidenfrost(GetParam() == 0 ? 5 : 4); }
};

TEST_P(ExtendScene, EqualsTheLongerWindowFromTheStart) {
  const json j = base();
  const double t_done = j["run"]["t_meas"], t_long = 2 * t_done;
  const auto reference = dir / "reference.h5";
  const auto from_start = simulate(write("reference.json", with_t_meas(j, t_long)), reference);
  ASSERT_EQ(from_start.code, 0) << from_start.err;
  const auto out = run("run", j);
  EXPECT_TRUE(fs::exists(out.string() + ".final"));  // the final state is kept
  EXPECT_FALSE(fs::exists(out.string() + ".ckpt"));
  fs::copy_file(out, dir / "short.h5");
  EXPECT_EQ(compare(reference, out), 1);  // not yet the same

  const auto o = simulate(write("run.json", with_t_meas(j, t_long)), out, {"--extend"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("\"extended_from_t_meas\""), std::string::npos) << o.out;
  EXPECT_EQ(compare(reference, out), 0);
  const auto a = json::parse(test_support::last_line(from_start.out));
  const auto b = json::parse(test_support::last_line(o.out));
  for (const char* key : {"events", "t_end", "energy_balance_rel_err", "Z", "collision_rate"})
    EXPECT_EQ(a.value(key, json()), b.value(key, json())) << key;  // the box's per-tick sums too
  const auto rec = io::read_run_h5_attributes(out.string());
  EXPECT_EQ(rec.t_meas, t_long);
  EXPECT_EQ(rec.origin.extended_from_t_meas, t_done);
  EXPECT_FALSE(rec.origin.extended_from_code_version.empty());
  EXPECT_FALSE(fs::exists(out.string() + ".ckpt"));
}

std::string scene_name(const ::testing::TestParamInfo<int>& i) {
  const char* names[] = {"EndIsASnapshot", "EndIsNoSnapshot", "Box"};
  return names[i.param];
}
INSTANTIATE_TEST_SUITE_P(Scenes, ExtendScene, ::testing::Values(0, 1, 2), scene_name);

TEST_F(Continue, ExtendTwiceFromTheCommandLineEqualsTheLongerWindow) {
  const auto params = write("run.json", leidenfrost(4));
  const auto reference = dir / "reference.h5", out = dir / "run.h5";
  ASSERT_EQ(simulate(params, reference, {"--t-meas", "12"}).code, 0);
  ASSERT_EQ(simulate(params, out).code, 0);
  auto o = simulate(params, out, {"--extend", "--t-meas", "9"});
  ASSERT_EQ(o.code, 0) << o.err;
  o = simulate(params, out, {"--extend", "--t-meas", "12"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(compare(reference, out), 0);
  EXPECT_EQ(io::read_run_h5_attributes(out.string()).origin.extended_from_t_meas, 9);
}

TEST_F(Continue, InterruptedExtensionLeavesTheRunAndResumes) {
  const auto j = leidenfrost(20);
  const auto reference = run("reference", with_t_meas(j, 90));
  const auto out = run("run", with_t_meas(j, 10));
  const auto before = test_support::slurp(out);
  const auto params = write("run.json", with_t_meas(j, 90));
  const fs::path ckpt = out.string() + ".ckpt";
  test_support::Launch l{
      {test_support::kBinDir + "/simulate", "--quiet", "--params", params.string(), "--out",
       out.string(), "--extend", "--checkpoint-every", "0.05"},
      dir.path(),
      -1,
      [&](pid_t pid, double) {
        if (!fs::exists(ckpt)) return false;
        kill(pid, SIGTERM);
        return true;
      }};
  const auto stopped = test_support::launch(l);
  ASSERT_EQ(stopped.code, 1) << "SIGTERM must end the run with exit 1: " << stopped.err;
  EXPECT_EQ(test_support::slurp(out), before);  // the finished run is untouched
  ASSERT_TRUE(fs::exists(ckpt));
  const auto resumed = simulate(params, out, {"--extend", "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(compare(reference, out), 0);
}

// A full disk while the longer RUN.h5 is written: exit 1, the shorter run and its final state
// as they were, no temporary; the same command then completes.
TEST_F(Continue, FullDiskDuringAnExtensionKeepsTheRun) {
  const auto j = leidenfrost(20);
  const auto reference = run("reference", with_t_meas(j, 90));
  const auto out = run("run", with_t_meas(j, 10));
  const auto final_state = out.string() + ".final";
  const auto before = test_support::slurp(out), before_final = test_support::slurp(final_state);
  const auto params = write("run.json", with_t_meas(j, 90));
  const auto limit = static_cast<long>(fs::file_size(reference) / 2);
  ASSERT_LT(static_cast<long>(before.size()), limit);
  const auto o = test_support::launch({{test_support::kBinDir + "/simulate", "--quiet", "--params",
                                        params.string(), "--out", out.string(), "--extend"},
                                       dir.path(),
                                       limit,
                                       nullptr});
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("disk full"), std::string::npos) << o.err;
  EXPECT_EQ(test_support::slurp(out), before);
  EXPECT_EQ(test_support::slurp(final_state), before_final);
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  const auto again = simulate(params, out, {"--extend"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(compare(reference, out), 0);
}

// Every refusal: exit 2, the message names the file and the key, and RUN.h5 stays as it was.
TEST_F(Continue, ExtendRefusesMismatchedInputs) {
  const auto j = leidenfrost(5);
  const auto out = run("run", j);
  const auto before = test_support::slurp(out);
  const auto params = dir / "long.json";
  auto refused = [&](const json& changed, const std::string& file, const std::string& what) {
    write("long.json", changed);
    const auto o = simulate(params, out, {"--extend"});
    EXPECT_EQ(o.code, 2) << what << ": " << o.err;
    EXPECT_NE(o.err.find(file), std::string::npos) << what << ": " << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << o.err;
    EXPECT_EQ(test_support::slurp(out), before) << what;
  };
  auto longer = with_t_meas(j, 12);
  auto other = longer;
  other["system"]["N"] = 301;
  refused(other, params.string(), "key system.N: 301 differs from 300 in " + out.string());
  other = longer;
  other["system"]["d"] = 0.9;
  refused(other, params.string(), "key system.d: 0.9 differs from 1.0");
  other = longer;
  other["system"]["l"] = 6;
  refused(other, params.string(), "key system.l: 6.0 differs from 5.0");
  other = longer;
  other["system"]["r"] = 0.8;  // any other key: a branch is start_from's work
  refused(other, params.string(), "key system.r: 0.8 differs from 0.9");
  refused(with_t_meas(j, 4), params.string(), "key run.t_meas: 4 must exceed the window");
  refused(j, params.string(), "key run.t_meas: 6 must exceed the window");

  const auto final_state = out.string() + ".final";
  fs::rename(final_state, dir / "kept.final");
  refused(longer, final_state, ": no such file: " + out.string() + " kept no final state");
  const auto other_run = run("other", with_t_meas(j, 7));  // another run's final state
  fs::copy_file(other_run.string() + ".final", final_state);
  refused(longer, final_state, "final state of a different RUN.json: not the final state of");
  fs::remove(final_state);
  fs::rename(dir / "kept.final", final_state);
  EXPECT_EQ(simulate(params, out, {"--extend"}).code, 0);  // the right one is accepted

  // A run whose last profile block is partial cannot be continued bit for bit.
  auto partial = j;
  partial["run"]["dt_block"] = 4;  // t_meas 6 = one block of 4 and a partial one of 2
  const auto p_out = run("partial", partial);
  write("long.json", with_t_meas(partial, 12));
  auto o = simulate(params, p_out, {"--extend"});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(p_out.string() + ": its run.t_meas = 6"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("is not a multiple of run.dt_block = 4"), std::string::npos) << o.err;

  // A run that is not finished: only its checkpoint exists.
  const auto unfinished = dir / "unfinished.h5";
  test_support::write_file(unfinished.string() + ".ckpt", "a checkpoint");
  o = simulate(params, unfinished, {"--extend"});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(unfinished.string() + ": no such file: --extend continues a finished run "
                                             "(this one is not finished"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(unfinished));
}

// ---- start_from --------------------------------------------------------------------------------

// The run of `source` to t_end = 10, and a RUN.json for branches of it in branch/.
class Branch : public Continue {
 protected:
  void SetUp() override {
    Continue::SetUp();
    source_ = run("source/RUN", leidenfrost(5));
    branch_ = leidenfrost(0);
    branch_["run"]["t_eq"] = 0;
    branch_["run"]["t_meas"] = 1;
    // The drive continued: the floor's phase at the source's end, omega t_end mod 2 pi.
    branch_["system"]["floor"]["phase"] = std::fmod(30.0 * 10, 2 * M_PI);
    branch_["start_from"] = "../source/RUN.h5";
  }
  fs::path source_;
  json branch_;
};

TEST_F(Branch, StartsFromTheFinalStateAndRecordsIt) {
  const auto out = run("branch/RUN", branch_);
  const auto src = io::read_run_h5(source_.string());
  const auto rec = io::read_run_h5(out.string());
  ASSERT_EQ(rec.N, src.N);
  ASSERT_EQ(rec.snapshots.back().position.size(), src.snapshots.back().position.size());
  // Its first sample (t = 0) is the source's final state: mean height and kinetic energy.
  const auto& fin = src.snapshots.back();
  double z = 0, k = 0;
  for (std::size_t i = 0; i < fin.position.size(); i += 3) {
    z += fin.position[i + 2];
    k += fin.velocity[i] * fin.velocity[i] + fin.velocity[i + 1] * fin.velocity[i + 1] +
         fin.velocity[i + 2] * fin.velocity[i + 2];
  }
  EXPECT_NEAR(rec.series.z_cm.front(), z / static_cast<double>(src.N), 1e-12);
  EXPECT_NEAR(rec.series.kinetic_energy.front(), 0.5 * src.mass * k, 1e-12 * k);
  EXPECT_NE(rec.series.z_cm.front(), src.series.z_cm.front());  // not the lattice start
  // The source is named in the attributes, with its RUN.json, end and code version.
  EXPECT_NE(rec.origin.start_from.find("source/RUN.h5"), std::string::npos);
  EXPECT_EQ(rec.origin.start_from_run_json, src.run_json);
  EXPECT_EQ(rec.origin.start_from_t_end, 10);
  EXPECT_EQ(rec.origin.start_from_code_version, src.code_version);
  EXPECT_NE(rec.run_json.find("\"start_from\""), std::string::npos);

  // The branch extends like any run, its provenance kept.
  const auto o = simulate(write("branch/RUN.json", with_t_meas(branch_, 2)), out, {"--extend"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(io::read_run_h5_attributes(out.string()).origin.start_from, rec.origin.start_from);
}

TEST_F(Branch, LowerRestitutionDissipatesMoreFromTheSameState) {
  const auto same = io::read_run_h5_series(run("branch/same", branch_).string());
  auto inelastic = branch_;
  inelastic["system"]["r"] = 0.7;
  const auto low = io::read_run_h5_series(run("branch/low", inelastic).string());
  EXPECT_EQ(low.N, same.N);
  EXPECT_EQ(low.series.z_cm.front(), same.series.z_cm.front());  // the same start
  EXPECT_EQ(low.series.kinetic_energy.front(), same.series.kinetic_energy.front());
  // Right after the branch the same collisions happen with another restitution: the energy lost
  // in the first sampling interval (0.01) scales with 1 - r^2 (0.51 / 0.19 = 2.68; measured
  // 2.60: the column starts to cool). After a time unit the colder column holds less energy.
  const double ratio = low.series.dissipated_energy[1] / same.series.dissipated_energy[1];
  const double expected = (1 - 0.7 * 0.7) / (1 - 0.9 * 0.9);
  EXPECT_GT(ratio, 0.85 * expected);
  EXPECT_LT(ratio, 1.02 * expected);
  EXPECT_LT(low.series.kinetic_energy.back(), 0.8 * same.series.kinetic_energy.back());
}

TEST_F(Branch, RefusesMismatchedOrUnfinishedSources) {
  const auto params = dir / "branch" / "RUN.json", out = dir / "branch" / "RUN.h5";
  auto refused = [&](const json& changed, const std::string& what) {
    write("branch/RUN.json", changed);
    const auto o = simulate(params, out);
    EXPECT_EQ(o.code, 2) << what << ": " << o.err;
    EXPECT_NE(o.err.find(params.string()), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out)) << what;
  };
  const std::string src = (dir / "source" / "RUN.h5").string();
  auto other = branch_;
  other["system"]["N"] = 299;
  refused(other, "key system.N: 299 differs from 300 of " + src);
  other = branch_;
  other["system"]["d"] = 0.9;
  refused(other, "key system.d: 0.9 differs from 1 of " + src);
  other = branch_;
  other["system"]["l"] = 6;
  refused(other, "key system.l: 6 differs from 5 of " + src);
  other = branch_;
  other["run"]["z_top"] = 50;
  refused(other, "key run.z_top: 50 differs from 60 of " + src);
  other = box();
  other["system"]["N"] = 300;
  other["start_from"] = "../source/RUN.h5";
  refused(other, "key scene: box differs from leidenfrost of " + src);

  other = branch_;
  other["start_from"] = "../nowhere/RUN.h5";
  refused(other, "key start_from: " + (dir / "nowhere" / "RUN.h5").string() + ": no such file");
  test_support::write_file(dir / "nowhere" / "RUN.h5.ckpt", "a checkpoint");
  refused(other, "the run is not finished (only its checkpoint");
  other = branch_;
  other["start"] = {{"profile", "../source/FIELDS.h5"}};
  refused(other, "key start_from: a run starts from a profile (start) or from another run");
}

}  // namespace
