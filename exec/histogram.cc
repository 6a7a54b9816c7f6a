#include "exec/histogram.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace toponav::exec {

int Histogram::BucketOf(int64_t value_ns) {
  const auto v = static_cast<uint64_t>(std::max<int64_t>(value_ns, 0));
  if (v < kSub) return static_cast<int>(v);
  const int exponent = 63 - std::countl_zero(v);  // v in [2^e, 2^(e+1))
  const int sub = static_cast<int>((v >> (exponent - kSubBits)) & (kSub - 1));
  return (exponent - kSubBits + 1) * kSub + sub;
}

int64_t Histogram::BucketLow(int bucket) {
  if (bucket < kSub) return bucket;
  const int exponent = bucket / kSub + kSubBits - 1;
  const int sub = bucket % kSub;
  return static_cast<int64_t>((static_cast<uint64_t>(kSub + sub)) << (exponent - kSubBits));
}

int64_t Histogram::BucketHigh(int bucket) {
  return bucket + 1 < kBuckets ? BucketLow(bucket + 1) - 1 : INT64_MAX;
}

void Histogram::Record(int64_t value_ns) {
  ++counts_[static_cast<size_t>(BucketOf(value_ns))];
  ++count_;
  max_ = std::max(max_, value_ns);
}

int64_t Histogram::Percentile(double q) const {
  if (count_ == 0) return 0;
  const auto rank =
      static_cast<int64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[static_cast<size_t>(b)];
    if (seen >= std::max<int64_t>(rank, 1)) {
      const int64_t mid = BucketLow(b) + (BucketHigh(b) - BucketLow(b)) / 2;
      return std::min(mid, max_);
    }
  }
  return max_;
}

}  // namespace toponav::exec
