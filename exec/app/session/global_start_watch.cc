// GlobalStartWatch (session_internal.h): the global start's outcome for people and summary.json.
#include <spdlog/spdlog.h>

#include <cmath>
#include <string>

#include "algorithms/localization/global_start.h"
#include "exec/app/session/session_internal.h"
#include "tasks/localization/global_loc_task.h"

namespace toponav::app::internal {
namespace {

std::string PoseText(double x_m, double y_m, double yaw_rad) {
  return fmt::format("({:.2f} m, {:.2f} m, {:.1f} deg)", x_m, y_m, yaw_rad * 180.0 / M_PI);
}

}  // namespace

void GlobalStartWatch::OnFrameEnd(int64_t frame, exec::Duration, const std::vector<uint64_t>&) {
  const tasks::GlobalLocTask* g = stack_->global_loc();
  if (said_ || g == nullptr || !g->last().final) return;
  said_ = true;
  at_s_ = static_cast<double>(frame + 1) * frame_ms_ * 1e-3;
  const tasks::GlobalStartMsg& m = g->last();
  const auto state = static_cast<algorithms::GlobalStartState>(m.state);
  if (state == algorithms::GlobalStartState::kLocated) {
    message_ = fmt::format(
        "global start: at {} by node {} (fit {:.2f}; best distinct other {:.2f}), {} candidates, "
        "after {:.1f} s",
        PoseText(m.x_m, m.y_m, m.yaw_rad), m.best_node, m.best_score, m.runner_up_score,
        m.candidates, at_s_);
    spdlog::info("{}", message_);
    return;
  }
  rejected_ = true;
  message_ = state == algorithms::GlobalStartState::kAmbiguous
                 ? fmt::format(
                       "global start rejected after {} tries: ambiguous between {} (node {}, fit "
                       "{:.2f}) and {} (node {}, fit {:.2f}): give --map-start X,Y,YAW (or a 2D "
                       "Pose Estimate in RViz with --ros); the robot does not move",
                       m.attempts, PoseText(m.x_m, m.y_m, m.yaw_rad), m.best_node, m.best_score,
                       PoseText(m.runner_up_x_m, m.runner_up_y_m, m.runner_up_yaw_rad),
                       m.runner_up_node, m.runner_up_score)
                 : fmt::format(
                       "global start rejected after {} tries: the scan fits none of the map's "
                       "{} candidate nodes (is this the mapped place?): give --map-start "
                       "X,Y,YAW; the robot does not move",
                       m.attempts, m.candidates);
  spdlog::error("{}", message_);
}

nlohmann::json GlobalStartWatch::Json() const {
  const tasks::GlobalLocTask* g = stack_->global_loc();
  if (g == nullptr) return nullptr;
  const tasks::GlobalStartMsg& m = g->last();
  nlohmann::json j = {
      {"state", algorithms::ToString(static_cast<algorithms::GlobalStartState>(m.state))},
      {"final", m.final},
      {"attempts", m.attempts},
      {"candidates", m.candidates},
      {"accepted", m.accepted},
      {"pose", {m.x_m, m.y_m, m.yaw_rad}},
      {"best_node", m.best_node},
      {"best_fit", m.best_score},
      {"runner_up", {m.runner_up_x_m, m.runner_up_y_m, m.runner_up_yaw_rad}},
      {"runner_up_node", m.runner_up_node},
      {"runner_up_fit", m.runner_up_score},
      {"message", message_}};
  if (said_) j["at_s"] = at_s_;
  return j;
}

}  // namespace toponav::app::internal
