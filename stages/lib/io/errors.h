// Error kinds and the exit codes of every stage (docs/PHYSICS.md section 8):
// 0 success, 2 bad usage or bad input, 1 a failure while running.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>

namespace io {

// Bad input: the message names the file, the key or dataset, the value and what is allowed.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure while running (a write that failed, a broken invariant).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs a stage's body and maps exceptions to exit codes with one message on stderr.
int run_stage(const char* stage, const std::function<int()>& body);

}  // namespace io
