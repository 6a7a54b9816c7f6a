// The heaps of the searches in topomap/: MinHeap holds (distance, node) pairs, smallest first,
// with lazy deletion (stale entries are skipped when popped); IndexedMinHeap holds each node at
// most once and lowers its key in place, which pays on small dense graphs where most arcs
// improve a label (the searches inside one place).
#pragma once

#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace toponav::algorithms {

inline constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();
using HeapEntry = std::pair<double, int32_t>;
using MinHeap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<>>;

class IndexedMinHeap {
 public:
  // Nodes 0..n-1, keyed by key[node] (owned by the caller, read at every comparison).
  void Reset(size_t n, const double* key) {
    key_ = key;
    pos_.assign(n, -1);
    heap_.clear();
  }
  // Between searches over the same nodes: forgets only the nodes the last search touched.
  void Forget(const std::vector<int32_t>& touched) {
    for (int32_t v : touched) pos_[static_cast<size_t>(v)] = -1;
    heap_.clear();
  }
  // Room for `n` queued nodes, so that Update never allocates (a fixed-rate task's search).
  void Reserve(size_t n) { heap_.reserve(n); }
  bool empty() const { return heap_.empty(); }
  // Inserted since the last Reset/Forget (queued or popped), and popped.
  bool Seen(int32_t node) const { return pos_[static_cast<size_t>(node)] != -1; }
  bool Settled(int32_t node) const { return pos_[static_cast<size_t>(node)] == -2; }
  // Inserts `node`, or restores the order after its key was lowered.
  void Update(int32_t node) {
    int32_t i = pos_[static_cast<size_t>(node)];
    if (i < 0) {
      i = static_cast<int32_t>(heap_.size());
      heap_.push_back(node);
    }
    SiftUp(i, node);
  }
  int32_t Top() const { return heap_.front(); }
  int32_t Pop() {
    const int32_t top = heap_.front();
    pos_[static_cast<size_t>(top)] = -2;  // settled: never inserted again
    const int32_t last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) SiftDown(0, last);
    return top;
  }

 private:
  double Key(int32_t node) const { return key_[node]; }
  void Place(int32_t i, int32_t node) {
    heap_[static_cast<size_t>(i)] = node;
    pos_[static_cast<size_t>(node)] = i;
  }
  void SiftUp(int32_t i, int32_t node) {
    while (i > 0) {
      const int32_t parent = (i - 1) / 2;
      if (Key(heap_[static_cast<size_t>(parent)]) <= Key(node)) break;
      Place(i, heap_[static_cast<size_t>(parent)]);
      i = parent;
    }
    Place(i, node);
  }
  void SiftDown(int32_t i, int32_t node) {
    const auto n = static_cast<int32_t>(heap_.size());
    while (true) {
      int32_t child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n &&
          Key(heap_[static_cast<size_t>(child + 1)]) < Key(heap_[static_cast<size_t>(child)]))
        ++child;
      if (Key(heap_[static_cast<size_t>(child)]) >= Key(node)) break;
      Place(i, heap_[static_cast<size_t>(child)]);
      i = child;
    }
    Place(i, node);
  }

  const double* key_ = nullptr;
  std::vector<int32_t> heap_;
  std::vector<int32_t> pos_;  // index in heap_, -1 never inserted, -2 popped
};

}  // namespace toponav::algorithms
