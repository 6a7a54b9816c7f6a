// The bridge's queue: order, a full queue and an oversized record drop and count, and records
// cross threads intact (one producer, one consumer).
#include "exec/spsc_queue.h"

#include <gtest/gtest.h>

#include <array>
#include <thread>

namespace toponav::exec {
namespace {

TEST(SpscByteQueue, KeepsOrderAndDropsWhenFullOrTooLarge) {
  SpscByteQueue q(4, 8);  // 3 records of up to 8 bytes
  EXPECT_EQ(q.capacity(), 3U);
  const uint8_t a[] = {1, 2, 3};
  const uint8_t big[9] = {};
  EXPECT_FALSE(q.Push(9, 0, 0, big));
  EXPECT_EQ(q.dropped_oversize(), 1U);
  for (uint32_t i = 0; i < 3; ++i) EXPECT_TRUE(q.Push(i, 100 + i, 0, a));
  EXPECT_FALSE(q.Push(3, 0, 0, a));
  EXPECT_EQ(q.dropped_full(), 1U);
  std::array<uint8_t, 8> out{};
  SpscByteQueue::Header h;
  for (uint32_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(q.Pop(&h, out));
    EXPECT_EQ(h.tag, i);
    EXPECT_EQ(h.stamp_ns, 100 + static_cast<int64_t>(i));
    EXPECT_EQ(h.size, 3U);
    EXPECT_EQ(out[2], 3);
  }
  EXPECT_FALSE(q.Pop(&h, out));
  EXPECT_EQ(q.pushed(), 3U);
}

TEST(SpscByteQueue, RecordsCrossThreadsIntactAndEveryOneIsCounted) {
  SpscByteQueue q(64, 16);
  constexpr uint32_t kRecords = 200000;
  std::thread producer([&] {
    for (uint32_t i = 0; i < kRecords; ++i) {
      std::array<uint8_t, 16> rec{};
      for (size_t k = 0; k < rec.size(); ++k) rec[k] = static_cast<uint8_t>(i + k);
      (void)q.Push(i, static_cast<int64_t>(i), 0, rec);  // drops when full: counted
    }
  });
  uint64_t received = 0;
  uint32_t last = 0;
  bool ordered = true, intact = true;
  std::array<uint8_t, 16> out{};
  SpscByteQueue::Header h;
  for (;;) {
    if (q.Pop(&h, out)) {
      if (received > 0 && h.tag <= last) ordered = false;
      for (size_t k = 0; k < out.size(); ++k) {
        if (out[k] != static_cast<uint8_t>(h.tag + k)) intact = false;
      }
      last = h.tag;
      ++received;
      if (h.tag == kRecords - 1) break;
    } else if (q.pushed() + q.dropped_full() == kRecords && q.pushed() == received) {
      break;  // the last record was dropped
    }
  }
  producer.join();
  while (q.Pop(&h, out)) ++received;
  EXPECT_TRUE(ordered);
  EXPECT_TRUE(intact);
  EXPECT_EQ(received, q.pushed());
  EXPECT_EQ(q.pushed() + q.dropped_full(), kRecords);
}

}  // namespace
}  // namespace toponav::exec
