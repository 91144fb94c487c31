// The tests' random numbers: the project's generator (core/rng.h: xoshiro256**, uniform in
// (0, 1), Box-Muller normals) on its test stream, so that every draw is fully specified and
// every test number can be replayed (std:: distributions differ between standard libraries).
#pragma once
#include <cstdint>

#include "core/rng.h"

namespace test_support {

class Rng : public core::Rng {
 public:
  explicit Rng(std::uint64_t seed) : core::Rng(seed, core::RngStream::test) {}
  using core::Rng::uniform;
  // uniform in (a, b)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
};

}  // namespace test_support
