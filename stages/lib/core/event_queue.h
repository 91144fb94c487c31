// The event queue: an indexed 4-ary min-heap with one entry per slot (each particle owns one
// slot, the scheduler one more). It only sorts: update(slot, time) moves a slot's key, top()
// is the earliest. Keys compare by (time, slot), a total order, so the pop sequence does not
// depend on the heap's internal layout (a rebuilt heap pops exactly like an updated one).
//
// Each heap node holds its key (time and slot), so a sift compares within the heap array
// without a second lookup, and the four children of a node share one 64-byte cache line:
// half the levels of a binary heap, one line per level. That keeps the cost per event flat
// up to a million particles, where the heap no longer fits in the caches.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace core {

class EventQueue {
 public:
  explicit EventQueue(int slots = 0) { reset(slots); }

  void reset(int slots) {
    heap_.assign(static_cast<std::size_t>(slots) + kPad, Node{});
    pos_.resize(slots);
    n_ = slots;
    for (int i = 0; i < slots; ++i) {
      node(i) = {0.0, i};
      pos_[i] = i;
    }
  }
  int size() const { return n_; }
  int top() const { return static_cast<int>(node(0).slot); }
  double top_time() const { return node(0).t; }
  double time(int slot) const { return node(pos_[slot]).t; }

  void update(int slot, double t) {
    const int i = pos_[slot];
    const double old = node(i).t;
    node(i).t = t;
    if (t < old)
      sift_up(i);
    else if (t > old)
      sift_down(i);
  }

  // Sets all keys at once and rebuilds the heap in O(n) (Floyd).
  void rebuild(const std::vector<double>& times) {
    for (int i = 0; i < n_; ++i) {
      node(i) = {times[i], i};
      pos_[i] = i;
    }
    for (int i = (n_ - 2) / 4; i >= 0; --i) sift_down(i);
  }

  std::size_t bytes() const {
    return heap_.capacity() * sizeof(Node) + pos_.capacity() * sizeof(int);
  }

 private:
  struct Node {
    double t = 0;
    std::int64_t slot = 0;  // 64-bit so that a node is 16 bytes and four fill a cache line
  };
  // Node i lives at heap_[i + kPad]: with the vector's storage 64-byte aligned by the
  // allocator in practice and 3 nodes of padding, the children 4i+1..4i+4 of node i sit at
  // 4i+4..4i+7, one aligned line. (Alignment only changes speed, never the result.)
  static constexpr int kPad = 3;
  Node& node(int i) { return heap_[static_cast<std::size_t>(i) + kPad]; }
  const Node& node(int i) const { return heap_[static_cast<std::size_t>(i) + kPad]; }

  // Without short-circuit: the outcome of a comparison of event times is a coin toss to the
  // branch predictor, so the sifts select with conditional moves instead of jumps.
  static bool less(const Node& a, const Node& b) {
    return (a.t < b.t) | ((a.t == b.t) & (a.slot < b.slot));
  }
  // The least of the children first..first+3 (all four present), without a branch.
  int least_of_four(int first) const {
    const int a = less(node(first + 1), node(first)) ? first + 1 : first;
    const int b = less(node(first + 3), node(first + 2)) ? first + 3 : first + 2;
    return less(node(b), node(a)) ? b : a;
  }
  void place(int i, const Node& e) {
    node(i) = e;
    pos_[static_cast<std::size_t>(e.slot)] = i;
  }
  void sift_up(int i) {
    const Node e = node(i);
    while (i > 0) {
      const int parent = (i - 1) / 4;
      if (!less(e, node(parent))) break;
      place(i, node(parent));
      i = parent;
    }
    place(i, e);
  }
  void sift_down(int i) {
    const Node e = node(i);
    while (true) {
      const int first = 4 * i + 1;
      if (first >= n_) break;
      int best = first;
      if (first + 4 <= n_) [[likely]] {
        best = least_of_four(first);
      } else {
        for (int c = first + 1; c < n_; ++c)
          if (less(node(c), node(best))) best = c;
      }
      if (!less(node(best), e)) break;
      place(i, node(best));
      i = best;
    }
    place(i, e);
  }

  std::vector<Node> heap_;
  std::vector<int> pos_;  // slot -> heap position
  int n_ = 0;
};

}  // namespace core
