// base_tx alone: sends this frame's safe_cmd, zero when it is missing or older than the frame.
#include "tasks/base/base_tx_task.h"

#include <gtest/gtest.h>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

TEST(BaseTxTask, SendsZeroWithoutACommand) {
  testing::FakeBase base;
  BaseTxTask task(&base);
  testing::TaskHarness h(&task, "base_tx");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  ASSERT_EQ(base.sent.size(), 1U);
  EXPECT_EQ(base.sent[0], std::make_pair(0.0, 0.0));
}

TEST(BaseTxTask, SendsThisFramesCommandAndZeroOnceItIsOld) {
  testing::FakeBase base;
  BaseTxTask task(&base);
  testing::TaskHarness h(&task, "base_tx");
  auto cmd = h.Input<VelocityMsg>(kChannelSafeCmd);
  cmd.Publish({0.2, -0.3, 0}, testing::TaskHarness::At(5));
  EXPECT_EQ(h.Step(5), exec::StepStatus::kOk);
  EXPECT_EQ(h.Step(6), exec::StepStatus::kNoInput);  // the command is a frame old
  ASSERT_EQ(base.sent.size(), 2U);
  EXPECT_EQ(base.sent[0], std::make_pair(0.2, -0.3));
  EXPECT_EQ(base.sent[1], std::make_pair(0.0, 0.0));
}

}  // namespace
}  // namespace toponav::tasks
