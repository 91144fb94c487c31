// Determinism and resume through the simulate binary: the same RUN.json gives
// bit-identical datasets (every dataset of /observables, /particles, /profiles and the root
// attributes except wall_s and code_version, compared by h5_compare.py with h5py); a run
// killed with SIGKILL at a random moment and resumed with --resume gives the same bits; SIGTERM
// writes a checkpoint and exits 1, and --resume completes identically.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "build.h"
#include "files.h"
#include "stage_runner.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

using test_support::Outcome;

// Runs simulate; with kill_sig != 0, waits until `ckpt` exists, then `delay` seconds more,
// then sends kill_sig.
Outcome simulate(const std::vector<std::string>& args, const fs::path& dir, int kill_sig = 0,
                 const fs::path& ckpt = {}, double delay = 0) {
  std::vector<std::string> argv = {test_support::kBinDir + "/simulate"};
  argv.insert(argv.end(), args.begin(), args.end());
  test_support::Launch l{argv, dir, -1, nullptr};
  if (kill_sig != 0) {
    l.poll = [&, seen = -1.0](pid_t pid, double t) mutable {
      if (seen < 0 && fs::exists(ckpt)) seen = t;  // the first checkpoint (or the run's end)
      if (seen < 0 || t < seen + delay) return false;
      kill(pid, kill_sig);
      return true;
    };
  }
  return test_support::launch(l);
}

// h5_compare.py on two RUN.h5 files: 0 identical, 1 different (its report printed).
int compare(const std::string& python, const fs::path& a, const fs::path& b) {
  const auto r = test_support::run(
      {python, test_support::kSourceDir + "/tests/simulate/h5_compare.py", a.string(), b.string()});
  if (r.code != 0) std::printf("%s%s", r.out.c_str(), r.err.c_str());
  return r.code;
}

// The reference run is made once for the suite; each test works in its own folder.
class Determinism : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    python_ = test_support::python_with("h5py");
    if (python_.empty()) return;
    root_ = test_support::fresh_dir("simulate_determinism");
    // The fixture, shortened under sanitizers (each run must still take many ticks).
    auto j = nlohmann::json::parse(
        test_support::slurp(test_support::kSourceDir + "/tests/simulate/determinism.json"));
    if (test_support::kSanitized) {
      j["system"]["N"] = 150;
      j["run"]["t_meas"] = 30;
      j["run"]["dt_snap"] = 10;
    }
    params_ = root_ / "RUN.json";
    std::ofstream(params_) << j.dump(2) << "\n";
    reference_ = root_ / "reference.h5";
    const auto o =
        simulate({"--params", params_.string(), "--out", reference_.string(), "--quiet"}, root_);
    reference_ok_ = o.code == 0;
    reference_err_ = o.err;
    reference_wall_ = o.wall;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override {
    ASSERT_FALSE(python_.empty()) << "no python3 with h5py (Debian python3-h5py)";
    ASSERT_TRUE(reference_ok_) << reference_err_;
    dir_ = root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }

  std::vector<std::string> args(const fs::path& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> a = {"--params", params_.string(),     "--out", out.string(),
                                  "--quiet",  "--checkpoint-every", "0.05"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }

  static inline std::string python_;
  static inline fs::path root_, params_, reference_;
  static inline bool reference_ok_ = false;
  static inline std::string reference_err_;
  static inline double reference_wall_ = 0;
  fs::path dir_;
};

TEST_F(Determinism, SameRunJsonGivesIdenticalDatasets) {
  const auto again = dir_ / "again.h5";
  const auto o = simulate({"--params", params_.string(), "--out", again.string(), "--quiet"}, dir_);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(compare(python_, reference_, again), 0);
  // The comparison can fail: another seed differs.
  auto j = nlohmann::json::parse(test_support::slurp(params_));
  j["run"]["seed"] = 6;
  const auto other_params = dir_ / "OTHER.json", other = dir_ / "other.h5";
  std::ofstream(other_params) << j.dump(2) << "\n";
  ASSERT_EQ(
      simulate({"--params", other_params.string(), "--out", other.string(), "--quiet"}, dir_).code,
      0);
  EXPECT_EQ(compare(python_, reference_, other), 1);
}

TEST_F(Determinism, ResumeAfterSigkillIsBitIdentical) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(Clock::now().time_since_epoch().count()));
  const double fraction = std::uniform_real_distribution<double>(0.05, 0.6)(rng);
  const auto out = dir_ / "killed.h5";
  const fs::path ckpt = out.string() + ".ckpt";
  const auto killed = simulate(args(out), dir_, SIGKILL, ckpt, fraction * reference_wall_);
  std::printf("SIGKILL %.2f s after the first checkpoint (run takes %.2f s)\n",
              fraction * reference_wall_, reference_wall_);
  ASSERT_EQ(killed.signal, SIGKILL) << "the run ended before the kill: " << killed.err;
  ASSERT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(ckpt));
  const auto resumed = simulate(args(out, {"--resume"}), dir_);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed from"), std::string::npos) << resumed.err;
  EXPECT_FALSE(fs::exists(ckpt));  // removed after a successful run
  EXPECT_EQ(compare(python_, reference_, out), 0);
}

TEST_F(Determinism, SigtermWritesACheckpointAndResumeCompletes) {
  const auto out = dir_ / "terminated.h5";
  const fs::path ckpt = out.string() + ".ckpt";
  const auto stopped = simulate(args(out), dir_, SIGTERM, ckpt, 0.2 * reference_wall_);
  ASSERT_EQ(stopped.code, 1) << "SIGTERM must end the run with exit 1: " << stopped.err;
  EXPECT_NE(stopped.err.find("stopped by signal"), std::string::npos) << stopped.err;
  ASSERT_TRUE(fs::exists(ckpt));
  ASSERT_FALSE(fs::exists(out));
  const auto resumed = simulate(args(out, {"--resume"}), dir_);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed from"), std::string::npos) << resumed.err;
  EXPECT_EQ(compare(python_, reference_, out), 0);
}

// The same with the thermal floor (its re-emissions keyed by seed, particle id and collision
// counter, no generator state in the checkpoint): SIGTERM after the first checkpoint, --resume,
// and the datasets are those of the uninterrupted run.
TEST(DeterminismThermal, ResumeAfterSigtermIsBitIdentical) {
  const auto python = test_support::python_with("h5py");
  ASSERT_FALSE(python.empty()) << "no python3 with h5py (Debian python3-h5py)";
  const auto dir = test_support::fresh_dir("simulate_determinism_thermal");
  auto j = nlohmann::json::parse(
      test_support::slurp(test_support::kSourceDir + "/tests/simulate/determinism.json"));
  j["system"]["floor"] = {{"kind", "thermal"}, {"T", 10}};
  if (test_support::kSanitized) {
    j["system"]["N"] = 150;
    j["run"]["t_meas"] = 30;
    j["run"]["dt_snap"] = 10;
  }
  const auto params = dir / "RUN.json";
  std::ofstream(params) << j.dump(2) << "\n";
  const auto reference = dir / "reference.h5", out = dir / "resumed.h5";
  const auto whole =
      simulate({"--params", params.string(), "--out", reference.string(), "--quiet"}, dir);
  ASSERT_EQ(whole.code, 0) << whole.err;
  const std::vector<std::string> args = {"--params", params.string(),      "--out", out.string(),
                                         "--quiet",  "--checkpoint-every", "0.05"};
  const fs::path ckpt = out.string() + ".ckpt";
  const auto stopped = simulate(args, dir, SIGTERM, ckpt, 0.2 * whole.wall);
  ASSERT_EQ(stopped.code, 1) << "SIGTERM must end the run with exit 1: " << stopped.err;
  ASSERT_TRUE(fs::exists(ckpt));
  auto again = args;
  again.push_back("--resume");
  const auto resumed = simulate(again, dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed from"), std::string::npos) << resumed.err;
  EXPECT_EQ(compare(python, reference, out), 0);
  fs::remove_all(dir);
}

}  // namespace
