#include "tasks/localization/global_loc_task.h"

#include <Eigen/Core>
#include <algorithm>

namespace toponav::tasks {

using algorithms::GlobalStartState;

GlobalLocTask::GlobalLocTask(const algorithms::ReferenceMap* map, bool camera,
                             const algorithms::GlobalStartParams& params)
    : camera_(camera),
      search_(map, params),
      dfc_(PanoramaMsg::kWidth, PanoramaMsg::kHeight),
      xs_(ScanMsg::kMaxPoints),
      ys_(ScanMsg::kMaxPoints) {}

exec::Status GlobalLocTask::Wire(exec::ChannelBus& bus) {
  scan_in_ = bus.Subscribe<ScanMsg>(kChannelScan);
  if (camera_) pano_in_ = bus.Subscribe<PanoramaMsg>(kChannelPanorama);
  out_writer_ = bus.Provide<GlobalStartMsg>(kChannelGlobalStart);
  return exec::Status::Ok();
}

bool GlobalLocTask::BeginSearch() {
  if (!scan_in_.has_value() || scan_in_.seq() == last_scan_seq_) return false;
  const ScanMsg& scan = scan_in_.value();
  last_scan_seq_ = scan_in_.seq();
  // Both lasers: one alone sees half the room, which fits too many places; after
  // kWaitForBothScans scans, whatever there is.
  if ((!scan.front_fresh || !scan.rear_fresh) && ++partial_scans_ < kWaitForBothScans) return false;
  if (camera_ && !pano_in_.has_value()) return false;
  const size_t n = std::min<size_t>(scan.count, xs_.size());
  for (size_t i = 0; i < n; ++i) {
    xs_[i] = scan.x_m[i];
    ys_[i] = scan.y_m[i];
  }
  const bool camera = camera_ && dfc_.Compute(pano_in_.value().gray, PanoramaMsg::kWidth,
                                              PanoramaMsg::kHeight, &current_dfc_);
  if (camera) current_ = algorithms::Describe(current_dfc_);
  ++out_.attempts;
  searching_ = search_.Begin({xs_.data(), n}, {ys_.data(), n}, camera ? &current_dfc_ : nullptr,
                             camera ? &current_ : nullptr);
  return true;
}

void GlobalLocTask::Publish(const exec::StepContext& ctx) {
  const algorithms::GlobalStartResult& r = search_.result();
  out_.state = static_cast<uint8_t>(r.state);
  out_.x_m = r.pose.x_m;
  out_.y_m = r.pose.y_m;
  out_.yaw_rad = r.pose.yaw_rad;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out_.covariance.data()) = r.covariance;
  out_.best_node = r.best_node;
  out_.best_score = r.best_score;
  out_.runner_up_x_m = r.runner_up.x_m;
  out_.runner_up_y_m = r.runner_up.y_m;
  out_.runner_up_yaw_rad = r.runner_up.yaw_rad;
  out_.runner_up_node = r.runner_up_node;
  out_.runner_up_score = r.runner_up_score;
  out_.candidates = r.candidates;
  out_.accepted = r.accepted;
  out_.final = r.state == GlobalStartState::kLocated || out_.attempts >= kMaxAttempts;
  out_writer_.Publish(out_, ctx.now);
}

exec::StepStatus GlobalLocTask::Step(const exec::StepContext& ctx) {
  if (done_) {
    return out_.state == static_cast<uint8_t>(GlobalStartState::kLocated)
               ? exec::StepStatus::kOk
               : exec::StepStatus::kDegraded;
  }
  if (!searching_) {
    if (!BeginSearch()) return exec::StepStatus::kNoInput;
    if (!searching_) {  // nothing to search with (an empty scan)
      Publish(ctx);
      done_ = out_.final;
      return exec::StepStatus::kDegraded;
    }
    return exec::StepStatus::kOk;  // the first candidate next step: one match per step
  }
  if (search_.Next()) return exec::StepStatus::kOk;
  searching_ = false;
  Publish(ctx);
  done_ = out_.final;
  return out_.state == static_cast<uint8_t>(GlobalStartState::kLocated)
             ? exec::StepStatus::kOk
             : exec::StepStatus::kDegraded;
}

}  // namespace toponav::tasks
