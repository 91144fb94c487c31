// Fully specified random numbers (std:: distributions differ between standard libraries):
// xoshiro256** (Blackman & Vigna) seeded through splitmix64 from (seed, stream), uniform doubles
// from the top 53 bits, normals by the Box-Muller transform. Beside it KeyedRng, a counter-based
// generator: its numbers are a function of a key alone (no state to checkpoint).
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>

namespace core {

inline std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Independent named streams of one seed: the placement and the velocities draw from their own,
// the parametric bootstrap of the LFO's resonance test (analysis/joint_oscillator.h) from its.
// The thermal floor's re-emissions draw from theirs (KeyedRng).
enum class RngStream : std::uint64_t {
  placement = 1,
  velocities = 2,
  bootstrap = 3,
  floor = 4,
  test = 99
};

// Uniform in (0, 1) from the top 53 bits of x: never 0, so log() is safe.
inline double uniform_of(std::uint64_t x) {
  return (static_cast<double>(x >> 11) + 0.5) * 0x1.0p-53;
}

class Rng {
 public:
  Rng(std::uint64_t seed, RngStream stream) {
    std::uint64_t s = seed ^ (static_cast<std::uint64_t>(stream) * 0xD1B54A32D192ED03ULL);
    for (auto& w : s_) w = splitmix64(s);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in (0, 1): never 0, so log() is safe.
  double uniform() { return uniform_of(next()); }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2 * std::log(uniform()));
    const double phi = 2 * std::numbers::pi * uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

// A few random numbers as a function of (seed, stream, a, b) alone, with no state carried from
// one call to the next: the key is mixed by splitmix64's finaliser, one round per part, into
// the start of a splitmix64 sequence. Two keys that differ in any part start at unrelated points
// of the 2^64 cycle, so their short sequences do not overlap (but by a chance of ~n/2^64). Used
// where a stream of draws would be state a checkpoint had to carry: a draw keyed by what the
// state already holds (a particle's id and collision counter) is the same in a resumed run.
class KeyedRng {
 public:
  KeyedRng(std::uint64_t seed, RngStream stream, std::uint64_t a, std::uint64_t b) {
    s_ = mix(mix(mix(seed ^ (static_cast<std::uint64_t>(stream) * 0xD1B54A32D192ED03ULL)) ^ a) ^ b);
  }
  std::uint64_t next() { return splitmix64(s_); }
  double uniform() { return uniform_of(next()); }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    std::uint64_t s = z;
    return splitmix64(s);
  }
  std::uint64_t s_;
};

}  // namespace core
