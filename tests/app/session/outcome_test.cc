// The gravest problem is the outcome; exit codes follow it (outcome.h).
#include "exec/app/session/outcome.h"

#include <gtest/gtest.h>

#include <csignal>

namespace toponav::app {
namespace {

TEST(OutcomeTest, NothingWrongIsCompletedWithWhatTheRunDid) {
  RunOutcome o;
  o.Done("every goal arrived (8/8)");
  EXPECT_TRUE(o.ok());
  EXPECT_EQ(o.exit_code(), 0);
  EXPECT_EQ(o.Line(), "outcome: completed (exit 0): every goal arrived (8/8)");
}

TEST(OutcomeTest, TheGravestProblemWinsAndEveryProblemIsListed) {
  RunOutcome o;
  o.Done("every goal arrived");
  o.Add(Outcome::kTimeLimit, "the time limit (60 s) came with 1 of 1 goals not reached");
  o.Add(Outcome::kLogFailed, "run.bag: recording stopped");
  o.Add(Outcome::kNotLocalized, "never fused");
  EXPECT_EQ(o.outcome(), Outcome::kNotLocalized);
  EXPECT_EQ(o.end_reason(), "never fused");
  EXPECT_EQ(o.exit_code(), 1);
  nlohmann::json j;
  o.AddTo(&j);
  EXPECT_EQ(j["outcome"], "not_localized");
  EXPECT_EQ(j["exit_code"], 1);
  ASSERT_EQ(j["problems"].size(), 3u);
  EXPECT_EQ(j["problems"][0]["outcome"], "time_limit");
}

TEST(OutcomeTest, SignalsGiveTheirShellExitCodes) {
  for (const auto& [signal, name, code] :
       {std::tuple{SIGINT, "interrupted", 130}, std::tuple{SIGTERM, "terminated", 143},
        std::tuple{SIGHUP, "terminated", 129}}) {
    RunOutcome o;
    o.Add(Outcome::kGoalFailed, "goal 1 of 2: blocked");
    o.Signal(signal);
    EXPECT_STREQ(OutcomeName(o.outcome()), name);
    EXPECT_EQ(o.exit_code(), code) << name;
  }
}

}  // namespace
}  // namespace toponav::app
