// libFuzzer harness: io::read_run_h5 on arbitrary bytes written to a file.
// The bytes must either be read as a valid RUN.h5 or give io::InputError; anything else is a
// finding. The corpus starts from small real RUN.h5 files (run_fuzz.sh), so the fuzzer mutates
// real HDF5 structure, not only the signature. With FUZZ_EXPECT_VALID set, an InputError
// aborts (run_fuzz.sh checks this way that the seeds are read, so the fuzzer starts from files
// the reader accepts and not only from rejected ones).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/errors.h"
#include "io/run_h5.h"

namespace {
// FUZZ_SELFTEST_LEAK: leaks a block the way a reader bug would; run_fuzz.sh expects
// LeakSanitizer to report it with the suppressions of lsan.supp in use (they must not hide
// leaks that do not come from libhdf5's metadata cache).
void leak_a_block(std::size_t size) {
  auto* volatile p = static_cast<char*>(std::malloc(size + 1));
  p[0] = 'x';
  std::fprintf(stderr, "fuzz_run_h5: self-test: leaking %zu bytes\n", size + 1);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string f = "/tmp/fuzz_run_h5_" + std::to_string(::getpid()) + ".h5";
  if (FILE* out = std::fopen(f.c_str(), "wb")) {
    std::fwrite(data, 1, size, out);
    std::fclose(out);
  }
  if (std::getenv("FUZZ_SELFTEST_LEAK") != nullptr) leak_a_block(size);
  try {
    (void)io::read_run_h5(f);
  } catch (const io::InputError& e) {
    if (std::getenv("FUZZ_EXPECT_VALID") != nullptr) {
      std::fprintf(stderr, "fuzz_run_h5: a seed is rejected: %s\n", e.what());
      std::abort();
    }
  }
  std::remove(f.c_str());
  return 0;
}
