#include "tasks/nav/planner_task.h"

#include <utility>

namespace toponav::tasks {

const char* TourOutcomeName(TourOutcome o) {
  switch (o) {
    case TourOutcome::kArrived:
      return "arrived";
    case TourOutcome::kFailed:
      return "failed";
    case TourOutcome::kNoRoute:
      return "no route";
    case TourOutcome::kPreempted:
      return "preempted";
    case TourOutcome::kPending:
      return "pending";
  }
  return "?";
}

PlannerTask::PlannerTask(algorithms::RoutePlanner* planner, std::vector<algorithms::Pose2d> tour,
                         double goal_spacing_m)
    : planner_(planner),
      tour_(std::move(tour)),
      outcomes_(tour_.size(), TourOutcome::kPending),
      spacing_m_(goal_spacing_m) {
  capacity_ = tour_.size() + kMaxOperatorGoals;
  tour_.reserve(capacity_);
  outcomes_.reserve(capacity_);
}

exec::Status PlannerTask::Wire(exec::ChannelBus& bus) {
  pose_in_ = bus.Subscribe<MapPoseMsg>(kChannelMapPose);
  nav_in_ = bus.Subscribe<NavStatusMsg>(kChannelNav);
  if (operator_goals_) operator_in_ = bus.Subscribe<OperatorMsg>(kChannelOperator);
  route_out_ = bus.Provide<RouteMsg>(kChannelRoute);
  return exec::Status::Ok();
}

bool PlannerTask::PlanCurrent(const MapPoseMsg& p) {
  const size_t n = planner_->Plan({p.x_m, p.y_m, p.yaw_rad}, tour_[index_], spacing_m_, goals_);
  if (n == 0) return false;
  ++route_.id;
  route_.count = static_cast<uint32_t>(n);
  for (size_t i = 0; i < n; ++i) {
    route_.x_m[i] = goals_[i].x_m;
    route_.y_m[i] = goals_[i].y_m;
    route_.yaw_rad[i] = goals_[i].yaw_rad;
  }
  published_at_ = exec::Duration{-1};
  return true;
}

void PlannerTask::Advance(TourOutcome outcome) {
  outcomes_[index_] = outcome;
  ++index_;
  attempts_ = 0;
  last_attempt_ = exec::Duration{-1};
}

void PlannerTask::TakeOperatorGoal(const OperatorMsg& op) {
  operator_seen_ = op.goals;
  if (tour_.size() >= capacity_) {
    ++operator_refused_;
    return;
  }
  if (index_ < tour_.size()) {
    outcomes_[index_] = TourOutcome::kPreempted;
    ++index_;
  }
  tour_.resize(index_);  // shrinking: no allocation
  outcomes_.resize(index_);
  tour_.push_back({op.goal_x_m, op.goal_y_m, op.goal_yaw_rad});
  outcomes_.push_back(TourOutcome::kPending);
  route_.count = 0;  // routed below
  attempts_ = 0;
  last_attempt_ = exec::Duration{-1};
}

exec::StepStatus PlannerTask::Step(const exec::StepContext& ctx) {
  if (operator_goals_ && operator_in_.has_value() && operator_in_.value().goals != operator_seen_) {
    TakeOperatorGoal(operator_in_.value());
  }
  // The current route ended: nav's status, newer than the route, says done.
  if (route_.count > 0 && index_ < tour_.size() && nav_in_.has_value() &&
      published_at_.count() >= 0 && nav_in_.stamp() > published_at_) {
    const NavStatusMsg& s = nav_in_.value();
    if (s.done && s.goals_total == route_.count) {
      // A waypoint on the way given up (no progress) does not fail the goal; its end does.
      Advance(s.last_arrived ? TourOutcome::kArrived : TourOutcome::kFailed);
      if (index_ < tour_.size()) route_.count = 0;  // route the next goal below
    }
  }
  exec::StepStatus status = exec::StepStatus::kOk;
  if (route_.count == 0 && index_ < tour_.size()) {
    if (!pose_in_.has_value()) return exec::StepStatus::kNoInput;
    if (last_attempt_.count() >= 0 && ctx.now - last_attempt_ < kRetryPeriod) {
      status = exec::StepStatus::kDegraded;  // no route yet: the next attempt in its second
    } else if (!PlanCurrent(pose_in_.value())) {
      last_attempt_ = ctx.now;
      status = exec::StepStatus::kDegraded;
      if (++attempts_ >= kMaxPlanAttempts) Advance(TourOutcome::kNoRoute);
    }
  }
  route_out_.Publish(route_, ctx.now);
  if (route_.count > 0 && published_at_.count() < 0) published_at_ = ctx.now;
  return status;
}

}  // namespace toponav::tasks
