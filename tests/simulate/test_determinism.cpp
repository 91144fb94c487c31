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

#include "run_params_util.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Outcome {
  int exit_code = -1;  // -1 if killed
  int signal = 0;
  double wall = 0;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Runs simulate; with kill_sig != 0, waits until `ckpt` exists, then `delay` seconds more,
// then sends kill_sig.
Outcome simulate(const std::vector<std::string>& args, const fs::path& dir, int kill_sig = 0,
                 const fs::path& ckpt = {}, double delay = 0) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const auto t0 = Clock::now();
  std::fflush(stdout);  // or the child would write our buffered output again
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<std::string> full = {BIN_DIR "/simulate"};
    full.insert(full.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : full) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!freopen(out.c_str(), "w", stdout) || !freopen(err.c_str(), "w", stderr)) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Outcome o;
  int status = 0;
  if (kill_sig != 0) {
    // Wait for the first checkpoint (or the end of the run).
    while (!fs::exists(ckpt)) {
      if (waitpid(pid, &status, WNOHANG) == pid) goto done;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, kill_sig);
  }
  waitpid(pid, &status, 0);
done:
  o.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.err = slurp(err);
  return o;
}

int compare(const fs::path& a, const fs::path& b) {
  const std::string cmd = "/usr/bin/python3 " PROJECT_SOURCE_DIR "/tests/simulate/h5_compare.py '" +
                          a.string() + "' '" + b.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The reference run is made once for the suite; each test works in its own folder.
class Determinism : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") != 0) return;
    root_ = fs::temp_directory_path() / ("engine_determinism_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    // The fixture, shortened under sanitizers (each run must still take many ticks).
    auto j = nlohmann::json::parse(slurp(PROJECT_SOURCE_DIR "/tests/simulate/determinism.json"));
    if (enginetest::kSanitized) {
      j["system"]["N"] = 150;
      j["run"]["t_meas"] = 30;
      j["run"]["dt_snap"] = 10;
    }
    params_ = root_ / "RUN.json";
    std::ofstream(params_) << j.dump(2) << "\n";
    reference_ = root_ / "reference.h5";
    const auto o =
        simulate({"--params", params_.string(), "--out", reference_.string(), "--quiet"}, root_);
    reference_ok_ = o.exit_code == 0;
    reference_err_ = o.err;
    reference_wall_ = o.wall;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override {
    ASSERT_EQ(std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1"), 0)
        << "/usr/bin/python3 needs h5py (Debian python3-h5py)";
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

  static inline fs::path root_, params_, reference_;
  static inline bool reference_ok_ = false;
  static inline std::string reference_err_;
  static inline double reference_wall_ = 0;
  fs::path dir_;
};

TEST_F(Determinism, SameRunJsonGivesIdenticalDatasets) {
  const auto again = dir_ / "again.h5";
  const auto o = simulate({"--params", params_.string(), "--out", again.string(), "--quiet"}, dir_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(compare(reference_, again), 0);
  // The comparison can fail: another seed differs.
  auto j = nlohmann::json::parse(slurp(params_));
  j["run"]["seed"] = 6;
  const auto other_params = dir_ / "OTHER.json", other = dir_ / "other.h5";
  std::ofstream(other_params) << j.dump(2) << "\n";
  ASSERT_EQ(simulate({"--params", other_params.string(), "--out", other.string(), "--quiet"}, dir_)
                .exit_code,
            0);
  EXPECT_EQ(compare(reference_, other), 1);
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
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed from"), std::string::npos) << resumed.err;
  EXPECT_FALSE(fs::exists(ckpt));  // removed after a successful run
  EXPECT_EQ(compare(reference_, out), 0);
}

TEST_F(Determinism, SigtermWritesACheckpointAndResumeCompletes) {
  const auto out = dir_ / "terminated.h5";
  const fs::path ckpt = out.string() + ".ckpt";
  const auto stopped = simulate(args(out), dir_, SIGTERM, ckpt, 0.2 * reference_wall_);
  ASSERT_EQ(stopped.exit_code, 1) << "SIGTERM must end the run with exit 1: " << stopped.err;
  EXPECT_NE(stopped.err.find("stopped by signal"), std::string::npos) << stopped.err;
  ASSERT_TRUE(fs::exists(ckpt));
  ASSERT_FALSE(fs::exists(out));
  const auto resumed = simulate(args(out, {"--resume"}), dir_);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed from"), std::string::npos) << resumed.err;
  EXPECT_EQ(compare(reference_, out), 0);
}

}  // namespace
