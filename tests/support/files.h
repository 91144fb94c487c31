// Files for the tests: a whole file as a string, writing one, the last line of a program's
// output, and scratch folders (fresh, empty, named after the running test and the process, so
// that the test processes ctest runs in parallel never share one).
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

namespace test_support {

namespace fs = std::filesystem;

// The whole file, byte for byte ("" when it cannot be opened).
inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes `text` to `p` (creating its folder), throwing when that fails.
inline void write_file(const fs::path& p, const std::string& text) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// The last non-empty line of `s` (a stage's JSON summary line), "" when there is none.
inline std::string last_line(const std::string& s) {
  const auto end = s.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const auto nl = s.rfind('\n', end);
  const auto begin = nl == std::string::npos ? 0 : nl + 1;
  return s.substr(begin, end + 1 - begin);
}

// <temp>/<tag>_<pid>[_<suite>.<test>]: the test part when a test is running ('/' of
// parameterised names replaced by '_').
inline fs::path scratch_path(const std::string& tag) {
  std::string name = tag + "_" + std::to_string(::getpid());
  if (const auto* t = ::testing::UnitTest::GetInstance()->current_test_info()) {
    std::string test = std::string(t->test_suite_name()) + "." + t->name();
    for (auto& c : test)
      if (c == '/') c = '_';
    name += "_" + test;
  }
  return fs::temp_directory_path() / name;
}

// A fresh, empty scratch folder (whatever was there before is removed); the caller removes it.
inline fs::path fresh_dir(const std::string& tag) {
  const auto dir = scratch_path(tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A fresh, empty scratch folder, removed with everything in it when the object goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) : path_(fresh_dir(tag)) {}
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }
  operator const fs::path&() const { return path_; }
  fs::path operator/(const fs::path& p) const { return path_ / p; }
  std::string string() const { return path_.string(); }

 private:
  fs::path path_;
};

}  // namespace test_support
