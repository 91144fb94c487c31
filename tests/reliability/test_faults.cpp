// Faults: simulate killed with SIGKILL at many moments, stopped by SIGTERM and
// SIGINT, and a full disk (a file-size limit, RLIMIT_FSIZE, set in the child before exec, with
// SIGXFSZ ignored so that a write past it fails with EFBIG) during the writes of simulate,
// scale, coarsegrain, lfo, fit and render. After every fault: the target is absent (or,
// when the fault came after its atomic rename, complete), no temporary file is left that could
// be taken for it, and a rerun completes; a resumed simulate run is bit-identical (every dataset
// and attribute, compared with the HDF5 library, except the wall_s and code_version attributes)
// to an uninterrupted one.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "io/h5_file.h"
#include "reliability_util.h"
#include "synthetic_study.h"

namespace {

namespace fs = std::filesystem;
using reliability::Outcome;
using reliability::slurp;
using test_support::kSanitized;

const std::vector<std::string> kVolatile = {"wall_s", "code_version"};

// Files in `dir` (recursively) whose name holds ".tmp" or ".render-": leftovers of a write.
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> v;
  if (!fs::exists(dir)) return v;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto n = e.path().filename().string();
    if (n.find(".tmp") != std::string::npos || n.find(".render-") != std::string::npos)
      v.push_back(e.path().string());
  }
  return v;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "  " + x + "\n";
  return s;
}

// The inode of a file, 0 if absent (a checkpoint is renamed into place: a new inode each time).
ino_t inode(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// The size of the largest file in `dir`, plus a little: a limit that lets every one through.
long largest(const fs::path& dir) {
  std::uintmax_t m = 0;
  for (const auto& e : fs::directory_iterator(dir)) m = std::max(m, fs::file_size(e.path()));
  return static_cast<long>(m) + 64;
}

class Faults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test_support::fresh_dir("reliability_faults");
    // tests/simulate/determinism.json, shorter: ~2 s in Release, many checkpoint intervals.
    auto j =
        nlohmann::json::parse(slurp(test_support::kSourceDir + "/tests/simulate/determinism.json"));
    j["run"]["t_meas"] = 150;  // ten kills need many checkpoint intervals on a fast machine
    j["run"]["dt_snap"] = 10;
    if (kSanitized) {
      j["system"]["N"] = 150;
      j["run"]["t_meas"] = 20;
      j["run"]["dt_snap"] = 5;
    }
    j["provenance"]["note"] = "tests/reliability: faults and resume";
    params_ = root_ / "RUN.json";
    reliability::write_file(params_, j.dump(2) + "\n");
    reference_ = root_ / "reference" / "RUN.h5";
    const auto o = simulate({"--out", reference_.string()}, root_ / "reference");
    reference_error_ = o.code == 0 ? "" : "reference run failed: " + o.err;
    reference_wall_ = o.wall;
    std::printf("reference run: %.2f s wall, %ju bytes\n", o.wall,
                static_cast<std::uintmax_t>(o.code == 0 ? fs::file_size(reference_) : 0));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override {
    ASSERT_EQ(reference_error_, "");
    dir_ = root_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    out_ = dir_ / "RUN.h5";
    ckpt_ = out_.string() + ".ckpt";
  }

  static Outcome simulate(std::vector<std::string> extra, const fs::path& scratch,
                          std::function<bool(pid_t, double)> poll = nullptr, long fsize = -1) {
    std::vector<std::string> argv = {test_support::kBinDir + "/simulate", "--params",
                                     params_.string(), "--quiet"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return reliability::launch({argv, scratch, fsize, std::move(poll)});
  }
  std::vector<std::string> args(bool resume, const std::string& every = "0.05") const {
    std::vector<std::string> a = {"--out", out_.string(), "--checkpoint-every", every};
    if (resume) a.push_back("--resume");
    return a;
  }
  // The target is either absent or complete and identical to the reference.
  void expect_absent_or_complete(const std::string& when) const {
    if (fs::exists(out_)) {
      EXPECT_EQ(reliability::h5_compare(reference_, out_, kVolatile), "")
          << when << ": a RUN.h5 exists but is not the complete run";
    }
  }
  void expect_identical_to_reference() const {
    ASSERT_TRUE(fs::exists(out_));
    EXPECT_EQ(reliability::h5_compare(reference_, out_, kVolatile), "");
    EXPECT_GT(reliability::h5_item_count(out_), 50u);
  }

  static inline fs::path root_, params_, reference_;
  static inline std::string reference_error_;
  static inline double reference_wall_ = 0;
  fs::path dir_, out_, ckpt_;
};

// Whether process pid has a handler for signal sig (the SigCgt mask of /proc/<pid>/status): a
// stop signal sent before simulate installs its handler kills it instead (seen under ASan on a
// loaded machine, where start-up took more than a third of the run).
bool catches(pid_t pid, int sig) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("SigCgt:", 0) == 0)
      return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1;
  return false;
}

// "resumed from ... at t = X" -> X, or -1.
double resumed_at(const std::string& err) {
  // Plain string search: std::regex trips GCC 12's -Wmaybe-uninitialized under ASan.
  const auto from = err.find("resumed from ");
  if (from == std::string::npos) return -1;
  const auto at = err.find(" at t = ", from);
  return at == std::string::npos ? -1 : std::stod(err.substr(at + 8));
}

TEST_F(Faults, ComparisonDetectsAOneUlpChange) {
  const fs::path same = dir_ / "same.h5", wall = dir_ / "wall.h5", ulp = dir_ / "ulp.h5";
  for (const auto& p : {same, wall, ulp}) fs::copy_file(reference_, p);
  {
    reliability::H5Edit e(wall);
    e.set_attr("/", "wall_s", 1e9);  // ignored by the comparison
  }
  {
    reliability::H5Edit e(ulp);
    e.nudge_element("observables/z_cm/value", 17);  // the next double up
  }
  EXPECT_EQ(reliability::h5_compare(reference_, same, kVolatile), "");
  EXPECT_EQ(reliability::h5_compare(reference_, wall, kVolatile), "");
  EXPECT_NE(reliability::h5_compare(reference_, wall, {}), "");
  const auto d = reliability::h5_compare(reference_, ulp, kVolatile);
  EXPECT_NE(d.find("observables/z_cm/value"), std::string::npos) << d;
}

// Ten SIGKILLs in one run's life, each after a different number of checkpoints and a different
// extra delay (so at different points of the event loop, some during a checkpoint write); each
// rerun with --resume continues from the last checkpoint; the final rerun completes.
TEST_F(Faults, SigkillAtTenMomentsEachResumedEndsBitIdentical) {
  const int checkpoints[10] = {1, 2, 1, 3, 1, 2, 1, 1, 2, 1};
  const double extra_ms[10] = {0, 7, 13, 3, 21, 0.5, 11, 17, 5, 29};
  // The kills need 15 checkpoint intervals of progress: checkpoint ~60 times per reference run
  // (wall-clock checkpoints; a fixed interval failed on a machine faster than the one it was
  // tuned on). A delay longer than an interval only lets one more checkpoint through.
  const std::string every = std::to_string(std::clamp(reference_wall_ / 60, 0.005, 0.05));
  std::vector<double> resumed;
  for (int k = 0; k < 10; ++k) {
    ino_t last = inode(ckpt_);
    int seen = 0;
    double t_seen = -1;
    const auto o = simulate(args(k > 0, every), dir_, [&](pid_t pid, double t) {
      if (t_seen < 0) {
        const ino_t now = inode(ckpt_);
        if (now != 0 && now != last) {
          last = now;
          if (++seen == checkpoints[k]) t_seen = t;
        }
        return false;
      }
      if (t - t_seen < extra_ms[k] / 1000) return false;
      kill(pid, SIGKILL);
      return true;
    });
    ASSERT_EQ(o.signal, SIGKILL) << "kill " << k << ": the run ended first (exit " << o.code
                                 << "); it is too short for ten kills\n"
                                 << o.err;
    EXPECT_FALSE(fs::exists(out_)) << "kill " << k;
    ASSERT_TRUE(fs::exists(ckpt_)) << "kill " << k;
    if (k > 0) {
      resumed.push_back(resumed_at(o.err));
      EXPECT_GT(resumed.back(), 0) << o.err;
    }
  }
  const auto o = simulate(args(true), dir_);
  ASSERT_EQ(o.code, 0) << o.err;
  resumed.push_back(resumed_at(o.err));
  std::printf("resumed at t =");
  for (double t : resumed) std::printf(" %.3f", t);
  std::printf(" (of %s)\n", "t_end");
  // Every kill came after at least one new checkpoint: each resume starts later than the last.
  for (std::size_t i = 1; i < resumed.size(); ++i) EXPECT_GT(resumed[i], resumed[i - 1]);
  EXPECT_FALSE(fs::exists(ckpt_)) << "the checkpoint is removed after a complete run";
  expect_identical_to_reference();
  EXPECT_EQ(join(temporaries(dir_)), "") << "temporaries left by the kills";
}

// Killed before its first checkpoint: nothing to resume; the rerun starts anew and completes.
TEST_F(Faults, SigkillBeforeTheFirstCheckpoint) {
  const auto o = simulate(args(false, "1000"), dir_, [](pid_t pid, double t) {
    if (t < 0.01) return false;
    kill(pid, SIGKILL);
    return true;
  });
  ASSERT_EQ(o.signal, SIGKILL);
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_FALSE(fs::exists(ckpt_));
  const auto r = simulate(args(true), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("resumed from"), std::string::npos) << r.err;
  expect_identical_to_reference();
}

// Killed while RUN.h5 is being written (its temporary exists): RUN.h5 is absent, or complete if
// the rename came first; the rerun resumes from the last checkpoint and completes.
TEST_F(Faults, SigkillDuringTheFinalWrite) {
  bool seen = false;
  const auto o = simulate(args(false, "0.2"), dir_, [&](pid_t pid, double) {
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().rfind("RUN.h5.tmp", 0) == 0) {
        kill(pid, SIGKILL);
        seen = true;
        return true;
      }
    return false;
  });
  std::printf("final write %s (exit %d, signal %d)\n", seen ? "caught" : "not caught", o.code,
              o.signal);
  expect_absent_or_complete("after SIGKILL during the final write");
  const auto leftovers = temporaries(dir_);
  std::printf("temporaries left by the kill: %zu\n%s", leftovers.size(), join(leftovers).c_str());
  const auto r = simulate(args(true), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_identical_to_reference();
  EXPECT_FALSE(fs::exists(ckpt_));
}

class StopSignal : public Faults, public ::testing::WithParamInterface<int> {};

// SIGTERM and SIGINT: a checkpoint is written, exit 1 with a message, no RUN.h5; --resume
// completes bit-identically.
TEST_P(StopSignal, WritesACheckpointExitsOneAndResumeIsBitIdentical) {
  const int sig = GetParam();
  // No timed checkpoints (--checkpoint-every 1000): the only checkpoint is the one the signal
  // asks for. The signal comes at a third of the reference run's wall time, once the handler is
  // in place.
  const double at = reference_wall_ / 3;
  const auto o = simulate(args(false, "1000"), dir_, [&](pid_t pid, double t) {
    if (t < at || !catches(pid, sig)) return false;
    kill(pid, sig);
    return true;
  });
  ASSERT_EQ(o.code, 1) << "signal " << sig << ": " << o.err;
  EXPECT_NE(o.err.find("stopped by signal " + std::to_string(sig)), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("rerun with --resume"), std::string::npos) << o.err;
  EXPECT_EQ(o.out, "") << "no summary line after a stop";
  ASSERT_TRUE(fs::exists(ckpt_)) << "the stop writes a checkpoint";
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_EQ(join(temporaries(dir_)), "");
  const auto r = simulate(args(true), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const double t = resumed_at(r.err);
  std::printf("signal %d after %.2f s: resumed at t = %.3f\n", sig, at, t);
  EXPECT_GT(t, 0) << r.err;
  expect_identical_to_reference();
}

INSTANTIATE_TEST_SUITE_P(Signals, StopSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGTERM ? "SIGTERM" : "SIGINT");
                         });

// A full disk while RUN.h5 is written: exit 1 naming the file, no RUN.h5 and no temporary; the
// rerun without the limit completes.
TEST_F(Faults, FullDiskDuringTheFinalWrite) {
  const auto limit = static_cast<long>(fs::file_size(reference_) / 2);
  const auto o = simulate(args(false, "1000"), dir_, nullptr, limit);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_EQ(o.signal, 0) << "SIGXFSZ must not kill it";
  EXPECT_NE(o.err.find(out_.string()), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("disk full"), std::string::npos) << o.err;
  EXPECT_EQ(o.out, "");
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_EQ(join(temporaries(dir_)), "");
  const auto r = simulate(args(true), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_identical_to_reference();
}

// A full disk at the first checkpoint: exit 1 naming the checkpoint; nothing is left; the rerun
// completes. Then a limit that lets the first checkpoints through and stops a later one: the
// rerun resumes from the last good checkpoint.
TEST_F(Faults, FullDiskDuringACheckpoint) {
  const auto o = simulate(args(false), dir_, nullptr, 4096);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_EQ(o.signal, 0);
  EXPECT_NE(o.err.find(ckpt_.string()), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("disk full"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_FALSE(fs::exists(ckpt_));
  EXPECT_EQ(join(temporaries(dir_)), "");
  // Checkpoint sizes: one stop by SIGTERM after the first checkpoint.
  ino_t last = 0;
  const auto t = simulate(args(false), dir_, [&](pid_t pid, double) {
    if (inode(ckpt_) == 0) return false;
    last = inode(ckpt_);
    kill(pid, SIGTERM);
    return true;
  });
  ASSERT_EQ(t.code, 1) << t.err;
  const auto size = static_cast<long>(fs::file_size(ckpt_));
  fs::remove(ckpt_);
  // The checkpoint holds the record so far: a limit a little above the first one's size stops a
  // later, larger checkpoint (or the final write).
  const auto o2 = simulate(args(false), dir_, nullptr, size + size / 4);
  std::printf("checkpoint size %ld; limit %ld: exit %d\n", size, size + size / 4, o2.code);
  EXPECT_EQ(o2.code, 1) << o2.err;
  EXPECT_NE(o2.err.find("disk full"), std::string::npos) << o2.err;
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_EQ(join(temporaries(dir_)), "");
  const bool had_ckpt = fs::exists(ckpt_);
  const auto r = simulate(args(true), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  if (had_ckpt) {
    EXPECT_GT(resumed_at(r.err), 0) << r.err;
  }
  expect_identical_to_reference();
}

// A full disk in the analysis stages and scale: exit 1, the make target absent, no temporary,
// and the rerun without the limit gives the same file as the one made without any fault.
TEST_F(Faults, FullDiskInScaleCoarsegrainLfoFitAndRender) {
  render_test::FamilySpec f;
  f.name = "dissipative";
  f.diameters = {2, 1};
  const fs::path study = dir_ / "study";
  fs::create_directories(study);
  ASSERT_EQ(render_test::build_family(study, f), "");
  const std::string d1 = (study / "dissipative" / "d1").string();
  const std::string runs = d1 + "/seed1/RUN.h5 " + d1 + "/seed2/RUN.h5";
  const std::string root = PROJECT_SOURCE_DIR;
  struct StageCase {
    std::string name, stage, args;
    fs::path target, made_without_fault;  // the second: for the comparison after the rerun
    long limit;
  };
  const fs::path o = dir_ / "out";
  const std::vector<StageCase> cases = {
      {"scale",
       "scale",
       "--reference " + root + "/params/reference/dissipative.json --study " + root +
           "/params/study/ci.json --out " + (o / "scale").string(),
       o / "scale" / "dissipative" / "runs.mk",
       {},
       300},
      {"coarsegrain", "coarsegrain", "--out " + (o / "cg" / "FIELDS.h5").string() + " " + runs,
       o / "cg" / "FIELDS.h5", study / "dissipative" / "d1" / "FIELDS.h5",
       static_cast<long>(fs::file_size(study / "dissipative" / "d1" / "FIELDS.h5") / 2)},
      // a limit above every CSV: the CSVs are written, FIELDS.h5 (written last) fails
      {"coarsegrain at FIELDS.h5", "coarsegrain",
       "--out " + (o / "cg2" / "FIELDS.h5").string() + " " + runs, o / "cg2" / "FIELDS.h5",
       study / "dissipative" / "d1" / "FIELDS.h5",
       largest(study / "dissipative" / "d1" / "fields")},
      // No "lfo at LFO.h5" twin: LFO.h5 (38 kB since strings are fixed-length) is smaller than
      // its spectrum.csv, so no file-size limit fails it alone; its final write goes through
      // the same H5Writer::commit as FIELDS.h5 above.
      {"lfo", "lfo", "--out " + (o / "lfo" / "LFO.h5").string() + " " + runs, o / "lfo" / "LFO.h5",
       study / "dissipative" / "d1" / "LFO.h5",
       static_cast<long>(fs::file_size(study / "dissipative" / "d1" / "LFO.h5") / 2)},
      {"fit", "fit",
       "--out " + (o / "fit" / "FIT.h5").string() + " " +
           (study / "dissipative" / "d2" / "LFO.h5").string() + " " + d1 + "/LFO.h5",
       o / "fit" / "FIT.h5", study / "dissipative" / "FIT.h5",
       static_cast<long>(fs::file_size(study / "dissipative" / "FIT.h5") / 2)},
      {"render",
       "render",
       "--gnuplot-dir " + root + "/stages/render/gnuplot --study " + study.string() + " --out " +
           (o / "report").string(),
       o / "report" / "REPORT.md",
       {},
       20000},
  };
  for (const auto& c : cases) {
    auto argv = reliability::split_args(c.args);
    argv.insert(argv.begin(), BIN_DIR "/" + c.stage);
    const auto bad = reliability::launch({argv, dir_, c.limit, nullptr});
    std::printf("%s, limit %ld bytes: exit %d: %s", c.name.c_str(), c.limit, bad.code,
                bad.err.substr(bad.err.rfind('\n', bad.err.size() - 2) + 1).c_str());
    if (!c.made_without_fault.empty()) {
      ASSERT_LT(c.limit, static_cast<long>(fs::file_size(c.made_without_fault))) << c.name;
    }
    EXPECT_EQ(bad.code, 1) << c.name << ": " << bad.err;
    EXPECT_EQ(bad.signal, 0) << c.name;
    EXPECT_NE(bad.err.find("disk full"), std::string::npos) << c.name << ": " << bad.err;
    EXPECT_EQ(bad.out, "") << c.name;
    EXPECT_FALSE(fs::exists(c.target)) << c.name << ": the target exists after a failed write";
    EXPECT_EQ(join(temporaries(o)), "") << c.name;
    const auto good = reliability::launch({argv, dir_, -1, nullptr});
    EXPECT_EQ(good.code, 0) << c.name << ": the rerun: " << good.err;
    EXPECT_TRUE(fs::exists(c.target)) << c.name;
    if (!c.made_without_fault.empty()) {
      EXPECT_EQ(reliability::h5_compare(c.made_without_fault, c.target, {"inputs"}), "") << c.name;
    }
  }
}

}  // namespace
