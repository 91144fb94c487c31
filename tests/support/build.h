// What the tests know of their build: the source tree, the stage binaries, and whether it is
// the sanitizer build (TESTS_SANITIZE, set by tests/CMakeLists.txt when SANITIZE is on), where
// the long runs are scaled down.
#pragma once
#include <string>

namespace test_support {

inline const std::string kSourceDir = PROJECT_SOURCE_DIR;
inline const std::string kBinDir = BIN_DIR;

#ifdef TESTS_SANITIZE
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace test_support
