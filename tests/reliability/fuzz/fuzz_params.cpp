// libFuzzer harness: the strict RUN.json reader and validator, and the study
// and reference readers, on arbitrary bytes. Any input must either parse or throw io::InputError
// or core::ParameterError; anything else (another exception, a crash, a sanitizer report) is a
// finding. Built and run by tests/reliability/fuzz/run_fuzz.sh.
#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "core/scaling.h"
#include "io/errors.h"
#include "io/params.h"

namespace {
std::string scratch_file() {
  return "/tmp/fuzz_params_" + std::to_string(::getpid()) + ".json";
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // 1. the RUN.json reader on the parsed text (what simulate and lfo do)
  nlohmann::json j;
  bool parsed = true;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    parsed = false;
  }
  if (parsed) {
    try {
      (void)io::parse_run_json(j, "fuzz.json");
    } catch (const io::InputError&) {
    } catch (const core::ParameterError&) {
    }
  }
  // 2. the file readers (parse_json_file included: malformed text must be an InputError)
  const std::string f = scratch_file();
  if (FILE* out = std::fopen(f.c_str(), "wb")) {
    std::fwrite(data, 1, size, out);
    std::fclose(out);
  }
  for (int k = 0; k < 3; ++k) {
    try {
      if (k == 0) (void)io::read_run_file(f);
      if (k == 1) (void)io::read_study(f);
      if (k == 2) (void)io::read_reference(f);
    } catch (const io::InputError&) {
    } catch (const core::ParameterError&) {
    }
  }
  std::remove(f.c_str());
  return 0;
}
