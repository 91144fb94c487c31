// Running a stage binary (or any program) as a child process, without a shell: its exit code or
// signal, stdout, stderr and wall time; optionally with a file-size limit and a poller that may
// signal it while it runs.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "build.h"
#include "files.h"

namespace test_support {

// How a child process ended.
struct Outcome {
  int code = -1;    // exit code, -1 when ended by a signal
  int signal = 0;   // the signal that ended it, 0 if it exited
  std::string out;  // stdout
  std::string err;  // stderr
  double wall = 0;  // seconds
};

struct Launch {
  std::vector<std::string> argv;  // argv[0] is the program: a path, or a name found in PATH
  fs::path scratch;               // folder for the captured stdout and stderr
  long fsize_limit = -1;          // RLIMIT_FSIZE in bytes for the child (SIGXFSZ ignored), -1: none
  // After start: called every ~0.5 ms with the child's pid and the seconds since its start
  // until it returns true or the child ends (the poller may send it a signal).
  std::function<bool(pid_t, double)> poll;
};

inline Outcome launch(const Launch& l) {
  using Clock = std::chrono::steady_clock;
  fs::create_directories(l.scratch);
  const fs::path out = l.scratch / "child.stdout", err = l.scratch / "child.stderr";
  std::vector<std::string> args = l.argv;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);  // or the child would write our buffered output again
  std::fflush(stderr);
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0 || dup2(fo, 1) < 0 || dup2(fe, 2) < 0) _exit(127);
    ::close(fo);
    ::close(fe);
    if (l.fsize_limit >= 0) {
      // The disposition SIG_IGN survives exec: a write past the limit fails with EFBIG.
      ::signal(SIGXFSZ, SIG_IGN);
      rlimit lim{static_cast<rlim_t>(l.fsize_limit), static_cast<rlim_t>(l.fsize_limit)};
      if (setrlimit(RLIMIT_FSIZE, &lim) != 0) _exit(126);
    }
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  bool done = false;
  if (l.poll) {
    while (true) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        done = true;
        break;
      }
      if (l.poll(pid, std::chrono::duration<double>(Clock::now() - t0).count())) break;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  }
  if (!done) waitpid(pid, &status, 0);
  Outcome o;
  o.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (WIFEXITED(status)) o.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.out = slurp(out);
  o.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return o;
}

// Splits a command line at spaces (the tests' paths contain none).
inline std::vector<std::string> split_args(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string w; in >> w;) v.push_back(w);
  return v;
}

// The folder where run() captures a child's output: one per test process, removed at its exit.
inline const fs::path& output_dir() {
  static const struct Dir {
    fs::path path = fs::temp_directory_path() / ("test_output_" + std::to_string(::getpid()));
    Dir() {
      fs::remove_all(path);
      fs::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } dir;
  return dir.path;
}

// Runs `argv` (argv[0] the program).
inline Outcome run(std::vector<std::string> argv) {
  return launch({std::move(argv), output_dir(), -1, nullptr});
}

// Runs `program` with the space-separated `args`.
inline Outcome run(const std::string& program, const std::string& args) {
  auto argv = split_args(args);
  argv.insert(argv.begin(), program);
  return run(std::move(argv));
}

// Runs the stage binary `stage` of this build with the space-separated `args`.
inline Outcome run_stage(const std::string& stage, const std::string& args) {
  return run(kBinDir + "/" + stage, args);
}

// The same, for callers that want the exit code and, where asked, stdout and stderr.
inline int run_stage(const std::string& stage, const std::string& args, std::string* out,
                     std::string* err = nullptr) {
  auto o = run_stage(stage, args);
  if (out) *out = std::move(o.out);
  if (err) *err = std::move(o.err);
  return o.code;
}

// A python3 that can import `modules` ("MDAnalysis, h5py"), Debian's first; "" if there is none.
inline std::string python_with(const std::string& modules) {
  for (const std::string candidate : {"/usr/bin/python3", "python3"})
    if (run({candidate, "-W", "ignore", "-c", "import " + modules}).code == 0) return candidate;
  return "";
}

}  // namespace test_support
