// What the stack says about its mission at the end of a run, for sim and robot alike (no ground
// truth): whether the goals arrived, whether an exploration ended on its own, whether a map run
// localized, and what stopped the run. Each session adds what only it knows (a device lost, the
// map or the log that could not be written) to the same RunOutcome (outcome.h).
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "exec/app/session/outcome.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/channel.h"
#include "exec/executive.h"
#include "tasks/messages.h"

namespace toponav::app {

// A map run that localizes on nothing would drive blind: once the EKF has run `give_up_s`
// (localization.give_up_s; 0: never) without fusing a single fix, the run is ended, the base
// stopped, and its outcome is not_localized. Counted from the EKF's start, so a global start's
// search (the robot stands still meanwhile) is not held against it.
class LocalizationWatch final : public exec::FrameObserver {
 public:
  LocalizationWatch(const exec::ChannelBus& bus, double give_up_s, int frame_ms);
  void OnFrameEnd(int64_t frame, exec::Duration now, const std::vector<uint64_t>&) override;
  bool gave_up() const { return gave_up_; }
  double gave_up_after_s() const { return give_up_s_; }

 private:
  exec::Reader<tasks::MapPoseMsg> pose_;
  double give_up_s_;
  int frame_ms_;
  int64_t first_frame_ = -1;
  bool gave_up_ = false;
};

struct MissionEnd {
  const RobotStack* stack = nullptr;
  const exec::ChannelBus* bus = nullptr;
  size_t scripted_waypoints = 0;     // goals driven without a navigator (nav.controller: scripted)
  bool on_map = false;               // localized on a saved map: it must have localized
  bool goals_from_operator = false;  // --ros: goals may come, the time limit is the normal end
  const LocalizationWatch* localization = nullptr;  // a map run's; null otherwise
  bool global_start_rejected = false;
  std::string global_start_message;         // why it was rejected
  double duration_s = 0.0;                  // how long the run lasted
  const std::atomic<bool>* stop = nullptr;  // set by a signal
  const std::atomic<int>* stop_signal = nullptr;
};

// Each goal's outcome in order, as the stack knows it: "arrived", "pending", or the reason it
// failed ("no progress", "blocked", "failed", "no route"; "preempted" by an operator's goal).
std::vector<std::string> GoalOutcomes(const RobotStack& stack, size_t scripted_waypoints);

// True once the mission has nothing left to do: the exploration ended, or every goal of the tour
// (of the waypoints, `scripted_waypoints` without a navigator) ended, arrived or not. Never with
// goals from an operator (more may come) or with no mission (a hold lasts until stopped).
bool MissionEnded(const RobotStack& stack, size_t scripted_waypoints, bool goals_from_operator);

// Adds the mission's problems (or what it did) to *outcome.
void AssessMission(const MissionEnd& end, RunOutcome* outcome);

}  // namespace toponav::app
