#include "exec/task_table.h"

#include <gtest/gtest.h>

namespace toponav::exec {
namespace {

TaskSpec T(const char* name, int period, int offset, int budget) {
  return {name, period, offset, budget, Criticality::kNormal, OverloadPolicy::kRunLate};
}

TEST(TaskTableTest, ReleasesAtOffsetPlusKPeriods) {
  const TaskSpec t = T("t", 100, 40, 10);
  for (int64_t f = 0; f < 30; ++f) {
    EXPECT_EQ(IsReleased(t, 20, f), f >= 2 && (f - 2) % 5 == 0) << f;
  }
}

TEST(TaskTableTest, FitsWithMargin) {
  // 16 ms of 20 ms with margin 0.2: exactly full is allowed.
  EXPECT_TRUE(CheckSchedulable({T("a", 20, 0, 8000), T("b", 20, 0, 8000)}, 20, 0.2).ok());
  EXPECT_FALSE(CheckSchedulable({T("a", 20, 0, 8000), T("b", 20, 0, 8001)}, 20, 0.2).ok());
}

TEST(TaskTableTest, OffsetsSpreadSlowTasks) {
  // Two 15 ms tasks at 40 ms fit only when their offsets put them in different frames.
  EXPECT_FALSE(CheckSchedulable({T("a", 40, 0, 15000), T("b", 40, 0, 15000)}, 20, 0.2).ok());
  EXPECT_TRUE(CheckSchedulable({T("a", 40, 0, 15000), T("b", 40, 20, 15000)}, 20, 0.2).ok());
}

TEST(TaskTableTest, MessageNamesFrameAndTasks) {
  const Status s = CheckSchedulable(
      {T("fast", 20, 0, 1000), T("slow", 100, 60, 15500), T("other", 100, 0, 100)}, 20, 0.2);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("frame 3"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("fast 1000 us"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("slow 15500 us"), std::string::npos) << s.message();
  EXPECT_EQ(s.message().find("other"), std::string::npos) << s.message();
}

TEST(TaskTableTest, RejectsBadPeriodsOffsetsAndDuplicates) {
  EXPECT_FALSE(CheckSchedulable({T("a", 50, 0, 10)}, 20, 0.2).ok());
  EXPECT_FALSE(CheckSchedulable({T("a", 40, 10, 10)}, 20, 0.2).ok());
  EXPECT_FALSE(CheckSchedulable({T("a", 40, 40, 10)}, 20, 0.2).ok());
  EXPECT_FALSE(CheckSchedulable({T("a", 20, 0, 10), T("a", 20, 0, 10)}, 20, 0.2).ok());
  EXPECT_FALSE(CheckSchedulable({T("a", 20, 0, 0)}, 20, 0.2).ok());
}

TEST(TaskTableTest, ParsesPolicyNames) {
  EXPECT_EQ(ParseCriticality("background"), Criticality::kBackground);
  EXPECT_EQ(ParseOverloadPolicy("degrade"), OverloadPolicy::kDegrade);
  EXPECT_FALSE(ParseOverloadPolicy("later").has_value());
}

}  // namespace
}  // namespace toponav::exec
