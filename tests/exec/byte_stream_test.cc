#include "exec/byte_stream.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace toponav::exec {
namespace {

TEST(BytePipeTest, WrapsAroundAndDropsWhatDoesNotFit) {
  BytePipe pipe(10);
  std::vector<uint8_t> in(7);
  std::iota(in.begin(), in.end(), 1);
  EXPECT_EQ(pipe.Push(in), 7U);
  std::vector<uint8_t> out(5);
  EXPECT_EQ(pipe.Pop(out), 5U);
  EXPECT_EQ(out, (std::vector<uint8_t>{1, 2, 3, 4, 5}));
  std::vector<uint8_t> more = {10, 11, 12, 13, 14, 15, 16, 17, 18};
  EXPECT_EQ(pipe.Push(more), 8U);  // 2 + 8 = 10: the last byte is dropped
  EXPECT_EQ(pipe.dropped(), 1U);
  std::vector<uint8_t> all(20);
  ASSERT_EQ(pipe.Pop(all), 10U);
  all.resize(10);
  EXPECT_EQ(all, (std::vector<uint8_t>{6, 7, 10, 11, 12, 13, 14, 15, 16, 17}));
  EXPECT_EQ(pipe.size(), 0U);
}

}  // namespace
}  // namespace toponav::exec
