// The lfo tests' random stream: the project's generator (core/rng.h: xoshiro256**, uniform in
// (0, 1), Box-Muller normals) on its test stream, so every draw is fully specified.
#pragma once
#include <cstdint>

#include "core/rng.h"

namespace lfo_test {

class Rng : public core::Rng {
 public:
  explicit Rng(std::uint64_t seed) : core::Rng(seed, core::RngStream::test) {}
};

}  // namespace lfo_test
