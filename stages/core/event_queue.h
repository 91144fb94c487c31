// The event queue: an indexed binary min-heap with one entry per slot (each particle owns one
// slot, the scheduler one more). It only sorts: update(slot, time) moves a slot's key, top()
// is the earliest. Keys compare by (time, slot), a total order, so the pop sequence does not
// depend on the heap's internal layout (a rebuilt heap pops exactly like an updated one).
#pragma once
#include <cstdint>
#include <vector>

namespace core {

class EventQueue {
 public:
  explicit EventQueue(int slots = 0) { reset(slots); }

  void reset(int slots) {
    time_.assign(slots, 0.0);
    heap_.resize(slots);
    pos_.resize(slots);
    for (int i = 0; i < slots; ++i) heap_[i] = pos_[i] = i;
  }
  int size() const { return static_cast<int>(heap_.size()); }
  int top() const { return heap_[0]; }
  double top_time() const { return time_[heap_[0]]; }
  double time(int slot) const { return time_[slot]; }

  void update(int slot, double t) {
    const double old = time_[slot];
    time_[slot] = t;
    if (t < old)
      sift_up(pos_[slot]);
    else if (t > old)
      sift_down(pos_[slot]);
  }

  std::size_t bytes() const {
    return time_.capacity() * sizeof(double) + (heap_.capacity() + pos_.capacity()) * sizeof(int);
  }

  // Sets all keys at once and rebuilds the heap in O(n) (Floyd).
  void rebuild(const std::vector<double>& times) {
    time_ = times;
    for (int i = 0; i < size(); ++i) heap_[i] = pos_[i] = i;
    for (int i = size() / 2 - 1; i >= 0; --i) sift_down(i);
  }

 private:
  bool less(int a, int b) const { return time_[a] < time_[b] || (time_[a] == time_[b] && a < b); }
  void place(int i, int slot) {
    heap_[i] = slot;
    pos_[slot] = i;
  }
  void sift_up(int i) {
    const int slot = heap_[i];
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!less(slot, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, slot);
  }
  void sift_down(int i) {
    const int n = size();
    const int slot = heap_[i];
    while (true) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && less(heap_[child + 1], heap_[child])) ++child;
      if (!less(heap_[child], slot)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, slot);
  }

  std::vector<double> time_;
  std::vector<int> heap_;  // heap position -> slot
  std::vector<int> pos_;   // slot -> heap position
};

}  // namespace core
