// nav: goes through the goal sequence with the configured controller, the thesis's reactive
// navigator (chapter 2) or the A* + DWA baseline (section 2.5), and publishes the velocity
// command and the navigation status.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    odom (OdometryMsg), scan (ScanMsg); map_pose (MapPoseMsg) with use_map_pose;
//             guide (GuideMsg) with guide: a route to the current goal, whose points the
//             controller takes as waypoints (a route that does not end at the goal is ignored)
//   frame     the goals' and the controller's: odom, or with use_map_pose the map frame of the
//             localization EKF (the robot's pose then comes from map_pose, its speeds from odom)
//   outputs   cmd_vel (VelocityMsg), nav (NavStatusMsg)
//   goals     odom frame, in order; each ends arrived or failed. A goal whose heading is NaN
//             (exploration's) is approached straight and arrives on its position alone. A goal
//             fails when the distance to it, or with a guide the length left along its route, has
//             not shrunk by progress_m for progress_timeout_s (alignment counts as progress; the
//             route's counts for 4 progress timeouts after the distance last shrank), or when the
//             controller reports no way forward for blocked_timeout_s; the reason is kept and the
//             next goal is taken. After the last goal: zero velocity.
//   missing   no odometry or no scan yet: zero velocity, state idle.
// The controller is one of tasks/nav/goal_controller.h, built at construction; Step does not
// allocate.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/reactive_navigator.h"
#include "algorithms/navigation/route_points.h"
#include "algorithms/param_table.h"
#include "exec/task.h"
#include "tasks/messages.h"
#include "tasks/nav/goal_controller.h"
#include "tasks/nav/nav_messages.h"

namespace toponav::tasks {

struct NavTaskParams {
  NavController controller = NavController::kReactive;
  algorithms::ReactiveParams reactive;
  algorithms::AstarDwaParams astar_dwa;
  std::vector<algorithms::Pose2d> goals;  // odom frame, or map frame with use_map_pose
  bool use_map_pose = false;
  // Take the goals from the planner's route channel instead (section 5.7); each new route id
  // replaces the sequence. Needs use_map_pose (routes are in the map frame).
  bool route_input = false;
  algorithms::Pose2d origin;  // where the robot starts in the goals' frame (A* grid centre)
  bool guide = false;         // read the guide channel
  double progress_m = 0.1;
  double progress_timeout_s = 20.0;
  double blocked_timeout_s = 10.0;
};

// The config keys of NavTaskParams (algorithms/param_table.h).
inline algorithms::ParamRows<NavTaskParams> NavTaskParamRows() {
  static const algorithms::ParamRow<NavTaskParams> kRows[] = {
      {"nav.progress_timeout_s", &NavTaskParams::progress_timeout_s, 1.0, 3600.0, "s",
       "a goal fails when no progress was made for this long"},
      {"nav.blocked_timeout_s", &NavTaskParams::blocked_timeout_s, 0.1, 3600.0, "s",
       "a goal fails when the controller saw no way forward for this long"},
  };
  return kRows;
}

enum class GoalOutcome : uint8_t { kPending, kArrived, kNoProgress, kBlocked };
const char* GoalOutcomeName(GoalOutcome o);

struct GoalResult {
  GoalOutcome outcome = GoalOutcome::kPending;
  double end_s = 0.0;  // run time when it ended
};

class NavTask final : public exec::Task {
 public:
  explicit NavTask(const NavTaskParams& params);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

  const std::vector<GoalResult>& results() const { return results_; }
  size_t arrived() const { return status_.arrived; }
  size_t failed() const { return status_.failed; }
  size_t goals_total() const { return status_.goals_total; }
  bool routed() const { return params_.route_input; }
  bool use_map_pose() const { return params_.use_map_pose; }
  const algorithms::ReactiveNavigator* reactive() const { return controller_->reactive(); }
  const algorithms::AstarDwaNavigator* astar_dwa() const { return controller_->astar_dwa(); }

 private:
  void StartGoal(size_t index, exec::Duration now);
  void EndGoal(GoalOutcome outcome, exec::Duration now);
  // The robot's pose in the goals' frame: odometry, or the localized map pose.
  algorithms::Pose2d RobotPose() const;
  // Hands a new merged scan to the controller.
  void FeedScan(const algorithms::Pose2d& robot, int64_t now_ns);
  // Takes a new route's goals; false while there is none.
  bool TakeRoute();
  // One controller step towards the current goal, and the goal's end when it comes.
  VelocityMsg DriveGoal(const algorithms::Pose2d& robot, const OdometryMsg& odom,
                        exec::Duration now);
  void UpdateStatusFromController();
  // Hands a new guide route for the current goal to the controller.
  void TakeGuide(const algorithms::Pose2d& robot);

  NavTaskParams params_;
  std::unique_ptr<GoalController> controller_;
  std::vector<GoalResult> results_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Reader<MapPoseMsg> map_pose_in_;
  exec::Reader<RouteMsg> route_in_;
  uint32_t route_id_ = 0;
  exec::Reader<ScanMsg> scan_in_;
  exec::Reader<GuideMsg> guide_in_;
  uint32_t guide_route_id_ = 0;
  algorithms::RoutePoints guide_;  // the route for the current goal, sized at construction
  double best_route_m_ = 0.0;
  exec::Duration straight_progress_at_{0};  // the distance to the goal last shrank
  // Progress along a guide route counts for this many progress timeouts after the distance to
  // the goal last shrank: a detour, not a robot circling between two routes.
  static constexpr double kGuidedProgressFactor = 4.0;
  exec::Writer<VelocityMsg> cmd_out_;
  exec::Writer<NavStatusMsg> status_out_;
  NavStatusMsg status_;
  uint64_t last_scan_seq_ = 0;
  bool started_ = false;
  double best_dist_m_ = 0.0;
  exec::Duration progress_at_{0};
  exec::Duration blocked_since_{-1};
};

}  // namespace toponav::tasks
