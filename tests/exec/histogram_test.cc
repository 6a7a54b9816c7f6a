#include "exec/histogram.h"

#include <gtest/gtest.h>

namespace toponav::exec {
namespace {

TEST(HistogramTest, BucketsCoverValuesWithoutGaps) {
  for (int b = 0; b + 1 < Histogram::kBuckets / 2; ++b) {
    EXPECT_EQ(Histogram::BucketHigh(b) + 1, Histogram::BucketLow(b + 1)) << b;
    EXPECT_EQ(Histogram::BucketOf(Histogram::BucketLow(b)), b);
    EXPECT_EQ(Histogram::BucketOf(Histogram::BucketHigh(b)), b);
  }
}

TEST(HistogramTest, PercentilesWithinSixPercent) {
  Histogram h;
  for (int i = 1; i <= 1000; ++i) h.Record(i * 1000);  // 1 us .. 1 ms
  EXPECT_EQ(h.count(), 1000);
  EXPECT_EQ(h.max(), 1'000'000);
  EXPECT_NEAR(static_cast<double>(h.Percentile(0.5)), 500'000.0, 0.0625 * 500'000);
  EXPECT_NEAR(static_cast<double>(h.Percentile(0.99)), 990'000.0, 0.0625 * 990'000);
  EXPECT_LE(h.Percentile(1.0), h.max());
}

TEST(HistogramTest, EmptyAndNegative) {
  Histogram h;
  EXPECT_EQ(h.Percentile(0.5), 0);
  h.Record(-5);
  EXPECT_EQ(h.Percentile(0.5), 0);
}

}  // namespace
}  // namespace toponav::exec
