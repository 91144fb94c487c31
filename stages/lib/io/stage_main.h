// The frame of every stage's main(): the command line parsed by CLI11, then the body run by
// run_stage (errors.h), so that every stage exits and reports in the same way.
#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/code_version.h"
#include "io/errors.h"

namespace io {

// Parses argv into `app` (--help and --version print and exit 0; a usage error prints CLI11's
// message and exits 2), then returns run_stage(stage, body).
inline int parse_and_run(const char* stage, CLI::App& app, int argc, char** argv,
                         const std::function<int()>& body) {
  app.set_version_flag("--version", std::string(stage) + " " + code_version(),
                       "print the stage and the code version (git describe) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run_stage(stage, body);
}

// InputError when the output `out` (of option --out) is one of `inputs`: it would be overwritten
// while it is read.
inline void require_not_an_input(const std::string& out, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  for (const auto& f : inputs)
    if (fs::weakly_canonical(f) == fs::weakly_canonical(fs::path(out)))
      throw InputError("--out " + out + ": is also an input");
}

}  // namespace io
