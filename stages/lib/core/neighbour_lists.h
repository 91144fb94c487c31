// The engine's neighbour lists: for each slot, the slots whose shells are near enough to its
// own that the two spheres can touch while both stay in their shells, each with the code of
// the partner's image shift (CellGrid::image_shift). Lists are symmetric: j is in k's list
// with code c exactly when k is in j's with the opposite code.
//
// Storage: each list is a run of 64-byte lines of its own, its counts first (entries, and
// entries with an image shift, so that a search of a list without shifts can skip them) and
// then its entries (slot << 5 | code), so that the usual list (up to 15 partners) is one cache
// line, read or changed with one miss. A list that would overflow widens every list by doubling the
// lines per list; that changes where entries are kept, never their order, so the trajectory
// does not depend on it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace core {

class NeighbourLists {
 public:
  static constexpr int kCodeBits = 5;                 // image shift codes 0..26
  static constexpr std::uint8_t kUnshifted = 13;      // CellGrid::kNoShift

  void reset(int slots, int lines_per_list) {
    lines_ = lines_per_list;
    slots_ = slots;
    line_.assign(static_cast<std::size_t>(slots) * lines_, Line{});
  }
  int size(int k) const { return static_cast<int>(base(k)[0] & 0xffffu); }
  bool shifted(int k) const { return (base(k)[0] >> 16) != 0; }
  int capacity() const { return kWords * lines_ - 1; }
  // Entry m of k's list (m < size(k)): slot and code.
  static int slot_of(std::uint32_t e) { return static_cast<int>(e >> kCodeBits); }
  static std::uint8_t code_of(std::uint32_t e) { return static_cast<std::uint8_t>(e & 31u); }
  const std::uint32_t* entries(int k) const { return base(k) + 1; }

  void clear(int k) { base(k)[0] = 0; }
  void add(int k, int j, std::uint8_t code) {
    if (size(k) == capacity()) grow();
    std::uint32_t* b = base(k);
    b[1 + size(k)] = static_cast<std::uint32_t>(j) << kCodeBits | code;
    b[0] += count_word(code);
  }
  // Removes j from k's list; the last entry takes its place.
  void remove(int k, int j) {
    std::uint32_t* b = base(k);
    const auto n = static_cast<std::uint32_t>(size(k));
    for (std::uint32_t m = 1; m <= n; ++m)
      if (slot_of(b[m]) == j) {
        b[0] -= count_word(code_of(b[m]));
        b[m] = b[n];
        return;
      }
    throw std::logic_error("neighbour lists: a partner is missing from its partner's list");
  }
  void prefetch(int k) const { __builtin_prefetch(base(k)); }
  std::size_t bytes() const { return line_.capacity() * sizeof(Line); }

 private:
  static constexpr int kWords = 16;
  // What an entry adds to the count word: one entry, and one shifted entry in the high half.
  static std::uint32_t count_word(std::uint8_t code) {
    return 1u + (code != kUnshifted ? 1u << 16 : 0u);
  }
  struct alignas(64) Line {
    std::uint32_t w[kWords] = {};
  };
  std::uint32_t* base(int k) { return line_[static_cast<std::size_t>(k) * lines_].w; }
  const std::uint32_t* base(int k) const {
    return line_[static_cast<std::size_t>(k) * lines_].w;
  }
  void grow() {
    if (lines_ >= 64) throw std::logic_error("neighbour lists: a list exceeds 1023 partners");
    NeighbourLists wider;
    wider.reset(slots_, 2 * lines_);
    for (int k = 0; k < slots_; ++k) {
      const std::uint32_t* from = base(k);
      std::uint32_t* to = wider.base(k);
      for (int m = 0; m <= size(k); ++m) to[m] = from[m];
    }
    *this = std::move(wider);
  }

  int lines_ = 1, slots_ = 0;
  std::vector<Line> line_;
};

}  // namespace core
