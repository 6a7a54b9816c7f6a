// The binary heap every search in topomap/ uses: (distance, node) pairs, smallest first, with
// lazy deletion (stale entries are skipped when popped).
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

}  // namespace toponav::algorithms
