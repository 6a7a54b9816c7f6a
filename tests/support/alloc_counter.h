// Counts heap allocations made by this thread while a ScopedAllocationCount is alive (the
// test binary that links alloc_counter.cc replaces global operator new).
#pragma once

#include <cstdint>

namespace toponav::testing {

int64_t AllocationCount();
void SetAllocationCounting(bool on);

class ScopedAllocationCount {
 public:
  ScopedAllocationCount() : start_(AllocationCount()) { SetAllocationCounting(true); }
  ~ScopedAllocationCount() { SetAllocationCounting(false); }
  int64_t count() const { return AllocationCount() - start_; }

 private:
  int64_t start_;
};

}  // namespace toponav::testing
