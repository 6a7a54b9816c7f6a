#include "tasks/nav/planner_task.h"

namespace toponav::tasks {

PlannerTask::PlannerTask(algorithms::RoutePlanner* planner, const algorithms::Pose2d& goal,
                         double goal_spacing_m)
    : planner_(planner), goal_(goal), spacing_m_(goal_spacing_m) {}

exec::Status PlannerTask::Wire(exec::ChannelBus& bus) {
  pose_in_ = bus.Subscribe<MapPoseMsg>(kChannelMapPose);
  route_out_ = bus.Provide<RouteMsg>(kChannelRoute);
  return exec::Status::Ok();
}

exec::StepStatus PlannerTask::Step(const exec::StepContext& ctx) {
  if (route_.count == 0) {
    if (!pose_in_.has_value()) return exec::StepStatus::kNoInput;
    const MapPoseMsg& p = pose_in_.value();
    const size_t n = planner_->Plan({p.x_m, p.y_m, p.yaw_rad}, goal_, spacing_m_, goals_);
    if (n > 0) {
      ++route_.id;
      route_.count = static_cast<uint32_t>(n);
      for (size_t i = 0; i < n; ++i) {
        route_.x_m[i] = goals_[i].x_m;
        route_.y_m[i] = goals_[i].y_m;
        route_.yaw_rad[i] = goals_[i].yaw_rad;
      }
    }
  }
  route_out_.Publish(route_, ctx.now);
  return route_.count > 0 ? exec::StepStatus::kOk : exec::StepStatus::kDegraded;
}

}  // namespace toponav::tasks
