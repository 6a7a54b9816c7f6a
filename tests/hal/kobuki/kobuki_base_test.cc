// The Kobuki backend over a byte stream: bytes dropped on a full parser buffer reach the device
// health (and summary.json's `devices`), and a normal stream drops none.
#include "hal/kobuki/kobuki_base.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace toponav::hal::kobuki {
namespace {

// A port that always has `chunk` bytes of `value` to read.
class FloodStream final : public exec::ByteStream {
 public:
  explicit FloodStream(size_t chunk) : chunk_(chunk) {}
  size_t Read(std::span<uint8_t> out) override {
    const size_t n = std::min(chunk_, out.size());
    std::fill_n(out.begin(), n, uint8_t{0xAA});  // a header byte: the parser keeps waiting
    return n;
  }
  bool Write(std::span<const uint8_t>) override { return true; }

 private:
  size_t chunk_;
};

TEST(KobukiBase, BytesDroppedOnAFullParserBufferReachTheHealth) {
  FloodStream flood(512);
  KobukiBase base(&flood);
  BaseFeedback f;
  EXPECT_FALSE(base.Poll(&f));
  EXPECT_GT(base.health().dropped_bytes, 0U);
  const uint64_t after_one = base.health().dropped_bytes;
  EXPECT_FALSE(base.Poll(&f));
  EXPECT_GT(base.health().dropped_bytes, after_one);  // counted, not reset
}

TEST(KobukiBase, AQuietPortDropsNothingAndTimesOutAfterItsPolls) {
  FloodStream quiet(0);
  KobukiBase base(&quiet, 3);
  BaseFeedback f;
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(base.Poll(&f));
  EXPECT_EQ(base.health().timeouts, 0U);
  EXPECT_FALSE(base.Poll(&f));
  EXPECT_EQ(base.health().timeouts, 1U);
  EXPECT_FALSE(base.health().connected);
  EXPECT_EQ(base.health().dropped_bytes, 0U);
}

}  // namespace
}  // namespace toponav::hal::kobuki
