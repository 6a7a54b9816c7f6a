// A fixed-size log-linear histogram of durations in nanoseconds (16 sub-buckets per power of
// two, so percentiles are within 1/16 = 6 % of the true value; the maximum is exact). Recording
// is O(1) and never allocates, so the executive can record every release of every task.
#pragma once

#include <array>
#include <cstdint>

namespace toponav::exec {

class Histogram {
 public:
  static constexpr int kSubBits = 4;
  static constexpr int kSub = 1 << kSubBits;
  static constexpr int kBuckets = 64 * kSub;

  void Record(int64_t value_ns);
  int64_t count() const { return count_; }
  int64_t max() const { return max_; }
  // Value at quantile q in [0, 1]: the midpoint of the bucket holding it, capped at max().
  int64_t Percentile(double q) const;

  static int BucketOf(int64_t value_ns);
  static int64_t BucketLow(int bucket);
  static int64_t BucketHigh(int bucket);

 private:
  std::array<uint32_t, kBuckets> counts_{};
  int64_t count_ = 0;
  int64_t max_ = 0;
};

}  // namespace toponav::exec
