// What `sim` measures from outside the stack, against the simulator's ground truth: the path
// driven and each goal's end pose (NavMeter), and the localization error (LocMeter). Frame
// observers: they read channels after each frame and never feed anything back.
#pragma once

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "exec/app/session/session.h"
#include "exec/executive.h"
#include "hal/sim/sim_environment.h"
#include "tasks/messages.h"
#include "tasks/nav/nav_task.h"
#include "tasks/nav/planner_task.h"

namespace toponav::app {

// Watches the navigation from outside the stack, against ground truth: the path driven and each
// goal's end pose.
class NavMeter final : public exec::FrameObserver {
 public:
  NavMeter(const exec::ChannelBus& bus, const hal::sim::SimEnvironment* sim,
           const std::vector<algorithms::Pose2d>& goals_world,
           const std::vector<algorithms::Pose2d>& goals_odom)
      : nav_(bus.Peek<tasks::NavStatusMsg>(tasks::kChannelNav)),
        odom_(bus.Peek<tasks::OdometryMsg>(tasks::kChannelOdom)),
        sim_(sim),
        goals_(goals_world),
        goals_odom_(goals_odom) {
    results_.resize(goals_.size());
    last_x_ = sim->pose().x_m;
    last_y_ = sim->pose().y_m;
  }
  void OnFrameEnd(int64_t, exec::Duration now, const std::vector<uint64_t>&) override {
    const hal::sim::SimPose& p = sim_->pose();
    path_m_ += std::hypot(p.x_m - last_x_, p.y_m - last_y_);
    last_x_ = p.x_m;
    last_y_ = p.y_m;
    if (!nav_.has_value()) return;
    const tasks::NavStatusMsg& st = nav_.value();
    while (ended_ < st.goal_index && ended_ < goals_.size()) {
      const algorithms::Pose2d& g = goals_[ended_];
      results_[ended_].end_s = exec::ToSeconds(now);
      results_[ended_].heading_error_rad = std::abs(algorithms::WrapAngle(p.yaw_rad - g.yaw_rad));
      results_[ended_].position_error_m = std::hypot(p.x_m - g.x_m, p.y_m - g.y_m);
      if (odom_.has_value()) {
        results_[ended_].heading_error_odom_rad =
            std::abs(algorithms::WrapAngle(odom_.value().yaw_rad - goals_odom_[ended_].yaw_rad));
      }
      last_end_s_ = exec::ToSeconds(now);
      ++ended_;
    }
  }
  const std::vector<SessionResult::Goal>& results() const { return results_; }
  double path_m() const { return path_m_; }  // of the ground truth
  size_t goals_ended() const { return ended_; }
  double last_end_s() const { return last_end_s_; }  // when the last goal that ended did

 private:
  std::vector<SessionResult::Goal> results_;
  double path_m_ = 0.0;
  double last_end_s_ = 0.0;
  size_t ended_ = 0;
  exec::Reader<tasks::NavStatusMsg> nav_;
  exec::Reader<tasks::OdometryMsg> odom_;
  const hal::sim::SimEnvironment* sim_;
  std::vector<algorithms::Pose2d> goals_;
  std::vector<algorithms::Pose2d> goals_odom_;
  double last_x_ = 0.0, last_y_ = 0.0;
};

// The map-frame estimate against ground truth, every frame once the EKF publishes.
// A routed tour's goals: when the planner moves past a goal, the ground-truth pose then against
// the goal (world frame), and when.
class TourMeter final : public exec::FrameObserver {
 public:
  // The planner's tour (map frame, operator goals included) is measured in the world through
  // `map_in_world`.
  TourMeter(const tasks::PlannerTask* planner, const hal::sim::SimEnvironment* sim,
            const algorithms::Pose2d& map_in_world)
      : planner_(planner), sim_(sim), map_in_world_(map_in_world) {}
  void OnFrameEnd(int64_t, exec::Duration now, const std::vector<uint64_t>&) override {
    while (seen_ < planner_->tour_index() && seen_ < planner_->tour().size()) {
      const hal::sim::SimPose& p = sim_->pose();
      const algorithms::Pose2d g = algorithms::Compose(map_in_world_, planner_->tour()[seen_]);
      nlohmann::json e = {
          {"goal", {g.x_m, g.y_m, g.yaw_rad}},  // world frame
          {"goal_map",
           {planner_->tour()[seen_].x_m, planner_->tour()[seen_].y_m,
            planner_->tour()[seen_].yaw_rad}},  // as given
          {"outcome", tasks::TourOutcomeName(planner_->outcomes()[seen_])},
          {"end_s", exec::ToSeconds(now)},
          {"position_error_m", std::hypot(p.x_m - g.x_m, p.y_m - g.y_m)},
          {"heading_error_rad", std::abs(algorithms::WrapAngle(p.yaw_rad - g.yaw_rad))}};
      goals_.push_back(std::move(e));
      ++seen_;
    }
  }
  nlohmann::json Json() const {
    int arrived = 0;
    for (const nlohmann::json& g : goals_) arrived += g["outcome"] == "arrived" ? 1 : 0;
    return {
        {"goals_total", planner_->tour().size()}, {"goals_arrived", arrived}, {"goals", goals_}};
  }

 private:
  const tasks::PlannerTask* planner_;
  const hal::sim::SimEnvironment* sim_;
  algorithms::Pose2d map_in_world_;
  size_t seen_ = 0;
  nlohmann::json goals_ = nlohmann::json::array();
};

class LocMeter final : public exec::FrameObserver {
 public:
  // `map_in_world`: the map frame in the simulated world (a saved map's world origin).
  LocMeter(const exec::ChannelBus& bus, const hal::sim::SimEnvironment* sim,
           const algorithms::Pose2d& map_in_world = {})
      : pose_(bus.Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose)),
        sim_(sim),
        map_in_world_(map_in_world) {}
  void OnFrameEnd(int64_t, exec::Duration, const std::vector<uint64_t>&) override {
    if (!pose_.has_value()) return;
    const tasks::MapPoseMsg& m = pose_.value();
    const hal::sim::SimPose& w = sim_->pose();
    const algorithms::Pose2d p = algorithms::Between(map_in_world_, {w.x_m, w.y_m, w.yaw_rad});
    error_m_.Add(std::hypot(m.x_m - p.x_m, m.y_m - p.y_m));
    error_rad_.Add(std::abs(algorithms::WrapAngle(m.yaw_rad - p.yaw_rad)));
    last_ = m;
  }
  struct Series {
    double sum = 0.0, max = 0.0;
    int64_t n = 0;
    void Add(double v) {
      sum += v;
      max = std::max(max, v);
      ++n;
    }
    double Mean() const { return n > 0 ? sum / static_cast<double>(n) : 0.0; }
  };
  nlohmann::json Json() const {
    return {{"error_m_mean", error_m_.Mean()},
            {"error_m_max", error_m_.max},
            {"error_rad_mean", error_rad_.Mean()},
            {"error_rad_max", error_rad_.max},
            {"fused", last_.fused},
            {"gated", last_.gated},
            {"invalid", last_.invalid},
            {"degraded_at_end", last_.degraded}};
  }
  double error_m_mean() const { return error_m_.Mean(); }
  double error_rad_mean() const { return error_rad_.Mean(); }

 private:
  Series error_m_, error_rad_;
  exec::Reader<tasks::MapPoseMsg> pose_;
  const hal::sim::SimEnvironment* sim_;
  algorithms::Pose2d map_in_world_;
  tasks::MapPoseMsg last_;
};

}  // namespace toponav::app
