#include "io/code_version.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace io {

// The version file is written by the build (cmake/code_version.cmake) beside bin/, as
// <build>/generated/code_version.txt, and read here at run time: compiling the version in would
// relink every stage at every commit and make rerun the whole study.
const char* code_version() {
  static const std::string version = [] {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return std::string("unknown");
    std::ifstream in(exe.parent_path().parent_path() / "generated" / "code_version.txt");
    std::string line;
    return std::getline(in, line) && !line.empty() ? line : std::string("unknown");
  }();
  return version.c_str();
}

}  // namespace io
