#include "tasks/explore/explore_task.h"

#include <algorithm>
#include <cmath>

namespace toponav::tasks {

using algorithms::ExploreEnd;
using algorithms::ExploreInput;
using algorithms::ExploreOutput;
using algorithms::Pose2d;

ExploreTask::ExploreTask(const ExploreTaskParams& params)
    : params_(params),
      map_(params.map),
      node_of_base_(params.vantage.max_bases, -1),
      dfc_(PanoramaMsg::kWidth, PanoramaMsg::kHeight),
      node_dfc_(params.with_camera ? params.map.max_nodes : 0),
      has_dfc_(node_dfc_.size(), 0),
      frame_desc_(params.with_camera ? params.max_place_frames : 0),
      frame_depths_(frame_desc_.size()),
      frame_pose_(frame_desc_.size()),
      node_frame_(params.map.max_nodes, -1),
      place_bubble_({algorithms::kBubbleBins, params.max_range_m, 0.1}) {
  if (params_.method == ExploreMethod::kVantage) {
    vantage_ = std::make_unique<algorithms::VantageExplorer>(params_.vantage);
  } else {
    frontier_ = std::make_unique<algorithms::FrontierExplorer>(params_.frontier, Pose2d{});
  }
  status_.method = static_cast<uint8_t>(params_.method);
  if (params_.method == ExploreMethod::kVantage && params_.map.pose_graph) {
    job_ = std::make_unique<algorithms::PoseGraphJob>(params_.map);
    worker_ = std::make_unique<exec::Worker>([job = job_.get()] { job->Run(); });
  }
  if (params_.method == ExploreMethod::kVantage && params_.with_camera && params_.places_online) {
    place_job_ = std::make_unique<PlaceJob>(params_.places, params_.map.max_nodes, frame_desc_,
                                            frame_depths_, frame_pose_);
    place_worker_ = std::make_unique<exec::Worker>([job = place_job_.get()] { job->Run(); });
  }
}

void ExploreTask::TakePlaces() {
  place_worker_->Take();
  const algorithms::OnlineHierarchy& h = place_job_->hierarchy();
  status_.places = static_cast<uint32_t>(h.places());
  status_.place_levels = static_cast<uint32_t>(h.levels());
  status_.places_detected = static_cast<uint32_t>(place_job_->detected());
  status_.places_recognized = static_cast<uint32_t>(place_job_->recognized());
  status_.nodes_placed = static_cast<uint32_t>(h.nodes());
  status_.places_digest = place_job_->Digest();
}

void ExploreTask::StepPlaces() {
  if (!place_worker_) return;
  if (place_worker_->in_flight() && ++place_steps_ >= kTakeAfterSteps) TakePlaces();
  if (!place_worker_->in_flight() && place_frames_ > place_frames_handed_) {
    place_job_->Prepare(place_frames_, map_, node_frame_, /*last=*/false);
    place_worker_->Submit();
    place_steps_ = 0;
    place_frames_handed_ = place_frames_;
  }
}

void ExploreTask::FinishPlaces() {
  if (!place_worker_ || places_finished_) return;
  if (place_worker_->in_flight()) TakePlaces();
  place_job_->Prepare(place_frames_, map_, node_frame_, /*last=*/true);
  place_worker_->Submit();
  TakePlaces();
  places_finished_ = true;
}

void ExploreTask::StepPoseGraph(bool submit) {
  if (!worker_ || map_.adding()) return;  // the graph waits for the node being added
  if (worker_->in_flight() && ++job_steps_ >= kTakeAfterSteps) {
    worker_->Take();
    map_.ApplyJob(*job_);
    status_.optimizations = static_cast<uint32_t>(map_.optimizations());
  }
  if (submit && !worker_->in_flight() && map_.wants_optimization()) {
    map_.PrepareJob(job_.get());
    worker_->Submit();
    job_steps_ = 0;
  }
  status_.loop_closures = static_cast<uint32_t>(map_.loop_closures());
}

void ExploreTask::FinishPoseGraph() {
  map_.FinishAdd();
  if (!worker_ || !worker_->in_flight()) return;
  worker_->Take();
  map_.ApplyJob(*job_);
  status_.optimizations = static_cast<uint32_t>(map_.optimizations());
}

exec::Status ExploreTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  scan_in_ = bus.Subscribe<ScanMsg>(kChannelScan);
  nav_in_ = bus.Subscribe<NavStatusMsg>(kChannelNav);
  if (params_.with_camera) pano_in_ = bus.Subscribe<PanoramaMsg>(kChannelPanorama);
  route_out_ = bus.Provide<RouteMsg>(kChannelRoute);
  status_out_ = bus.Provide<ExploreStatusMsg>(kChannelExplore);
  return exec::Status::Ok();
}

void ExploreTask::Publish(const ExploreOutput& out, exec::Duration now) {
  if (!out.publish) return;
  ++route_.id;
  route_.count = out.has_goal ? 1 : 0;
  route_.x_m[0] = out.goal.x_m;
  route_.y_m[0] = out.goal.y_m;
  route_.yaw_rad[0] = out.goal.yaw_rad;
  status_.route_id = route_.id;
  status_.goal_x_m = out.goal.x_m;
  status_.goal_y_m = out.goal.y_m;
  route_out_.Publish(route_, now);
}

void ExploreTask::RecordPlaceFrame(const Pose2d& odom, const ScanMsg& scan, exec::Duration now,
                                   const algorithms::Dfc* dfc) {
  if (place_frames_ >= frame_desc_.size()) return;
  if (dfc == nullptr) {
    if (place_frames_ > 0 &&
        std::hypot(odom.x_m - last_frame_odom_.x_m, odom.y_m - last_frame_odom_.y_m) <
            params_.place_spacing_m) {
      return;
    }
    if (!pano_in_.has_value() || exec::ToSeconds(now - pano_in_.stamp()) >= 1.0) return;
    const PanoramaMsg& pano = pano_in_.value();
    if (!dfc_.Compute(pano.gray, PanoramaMsg::kWidth, PanoramaMsg::kHeight, &frame_dfc_)) return;
    frame_dfc_seq_ = pano_in_.seq();
    dfc = &frame_dfc_;
  }
  frame_desc_[place_frames_] = algorithms::Describe(*dfc);
  place_bubble_.Build(std::span<const float>(scan.x_m.data(), scan.count),
                      std::span<const float>(scan.y_m.data(), scan.count));
  algorithms::BubbleDepths(place_bubble_, frame_depths_[place_frames_]);
  frame_pose_[place_frames_] = odom;
  last_frame_odom_ = odom;
  ++place_frames_;
  status_.frames = static_cast<uint32_t>(place_frames_);
}

void ExploreTask::AddNode(const Pose2d& odom, const ScanMsg& scan, exec::Duration now) {
  const auto& bases = vantage_->bases();
  const size_t base = bases.size() - 1;
  // The parent node: the nearest base point up the tree that has one.
  int32_t parent = -1;
  for (int32_t b = vantage_->parents()[base]; b >= 0;
       b = vantage_->parents()[static_cast<size_t>(b)]) {
    if (node_of_base_[static_cast<size_t>(b)] >= 0) {
      parent = node_of_base_[static_cast<size_t>(b)];
      break;
    }
  }
  const std::span<const float> xs(scan.x_m.data(), scan.count), ys(scan.y_m.data(), scan.count);
  // Its laser matches follow, one per step (ExploredMap::StepAdd), within the row's budget.
  const int node = map_.BeginAdd(odom, xs, ys, parent, static_cast<uint32_t>(base));
  if (base < node_of_base_.size()) node_of_base_[base] = node;
  if (node < 0) return;
  const size_t k = static_cast<size_t>(node);
  if (k < has_dfc_.size() && pano_in_.has_value() &&
      exec::ToSeconds(now - pano_in_.stamp()) < 1.0) {
    const PanoramaMsg& pano = pano_in_.value();
    if (pano_in_.seq() == frame_dfc_seq_) {  // this step's stream frame: the same panorama
      node_dfc_[k] = frame_dfc_;
      has_dfc_[k] = 1;
    } else {
      has_dfc_[k] =
          dfc_.Compute(pano.gray, PanoramaMsg::kWidth, PanoramaMsg::kHeight, &node_dfc_[k]) ? 1 : 0;
    }
    if (has_dfc_[k] != 0) {
      RecordPlaceFrame(odom, scan, now, &node_dfc_[k]);
      node_frame_[k] = static_cast<int32_t>(place_frames_) - 1;
    }
  }
  if (!map_.adding()) NodePlaced();  // the first node: nothing to match
}

void ExploreTask::NodePlaced() {
  const algorithms::ExploredNode& n = map_.nodes().back();
  status_.nodes = static_cast<uint32_t>(map_.nodes().size());
  status_.node_x_m = n.pose.x_m;
  status_.node_y_m = n.pose.y_m;
  status_.node_yaw_rad = n.pose.yaw_rad;
}

algorithms::ExploreOutput ExploreTask::StepVantage(const algorithms::ExploreInput& in,
                                                   const ScanMsg& scan, exec::Duration now) {
  ExploreOutput out = vantage_->Step(in);
  if (out.new_base) {
    AddNode(in.pose, scan, now);
    steps_since_track_ = 0;
  } else if (map_.adding()) {
    if (!map_.StepAdd()) NodePlaced();
  } else if (in.scan_new && ++steps_since_track_ >= kTrackEverySteps && !map_.nodes().empty() &&
             std::abs(in.v_mps) < kStillMps && std::abs(in.omega_radps) < kStillRadps) {
    // Laser pose correction against the nearest node when the robot is still (a scan taken
    // while driving is stamped apart from the odometry read here).
    map_.Track(in.pose, in.xs, in.ys);
    steps_since_track_ = 0;
  }
  if (out.returned_to >= 0 && static_cast<size_t>(out.returned_to) < node_of_base_.size() &&
      node_of_base_[static_cast<size_t>(out.returned_to)] >= 0) {
    map_.Reanchor(node_of_base_[static_cast<size_t>(out.returned_to)], in.pose, in.xs, in.ys);
  }
  status_.state = static_cast<uint8_t>(vantage_->state());
  status_.end = static_cast<uint8_t>(vantage_->end());
  status_.bases = static_cast<uint32_t>(vantage_->bases().size());
  status_.unexplored = static_cast<uint32_t>(vantage_->unexplored().size());
  status_.finished = vantage_->state() == algorithms::ExploreState::kFinished;
  StepPoseGraph(/*submit=*/true);
  StepPlaces();
  return out;
}

algorithms::ExploreOutput ExploreTask::StepFrontier(const algorithms::ExploreInput& in) {
  ExploreOutput out = frontier_->Step(in);
  status_.state = static_cast<uint8_t>(frontier_->state());
  status_.end = static_cast<uint8_t>(frontier_->end());
  status_.bases = static_cast<uint32_t>(frontier_->goals().size());
  status_.unexplored = static_cast<uint32_t>(frontier_->frontiers().size());
  status_.finished = frontier_->state() == algorithms::ExploreState::kFinished;
  return out;
}

exec::StepStatus ExploreTask::Step(const exec::StepContext& ctx) {
  if (!odom_in_.has_value() || !scan_in_.has_value()) {
    status_out_.Publish(status_, ctx.now);
    return exec::StepStatus::kNoInput;
  }
  const double now_s = exec::ToSeconds(ctx.now);
  const ScanMsg& scan = scan_in_.value();
  const OdometryMsg& odom = odom_in_.value();
  if (status_.finished) {
    if (map_.adding() && !map_.StepAdd()) NodePlaced();  // the last node's matches
    StepPoseGraph(/*submit=*/true);  // the last loop closures still reach the map
    StepPlaces();
    status_out_.Publish(status_, ctx.now);
    return exec::StepStatus::kOk;
  }
  // A stale scan (a laser dropped): hold, the safety task stops the robot; end after the timeout.
  if (!scan.front_fresh || !scan.rear_fresh ||
      !scan_in_.IsFresh(ctx.now, exec::Seconds(params_.scan_timeout_s))) {
    if (stale_since_s_ < 0.0) stale_since_s_ = now_s;
    ++status_.fault_steps;
    if (now_s - stale_since_s_ > params_.fault_timeout_s) {
      status_.finished = true;
      status_.end = static_cast<uint8_t>(ExploreEnd::kFault);
      ExploreOutput stop;
      stop.publish = true;
      Publish(stop, ctx.now);
    }
    status_out_.Publish(status_, ctx.now);
    return exec::StepStatus::kDegraded;
  }
  stale_since_s_ = -1.0;
  ExploreInput in;
  in.pose = {odom.x_m, odom.y_m, odom.yaw_rad};
  in.v_mps = odom.v_mps;
  in.omega_radps = odom.omega_radps;
  in.xs = std::span<const float>(scan.x_m.data(), scan.count);
  in.ys = std::span<const float>(scan.y_m.data(), scan.count);
  in.scan_new = scan_in_.seq() != last_scan_seq_;
  last_scan_seq_ = scan_in_.seq();
  in.now_s = now_s;
  in.nav_ended = nav_in_.has_value() && nav_in_.value().done;
  if (have_last_pose_) {
    path_m_ += std::hypot(in.pose.x_m - last_pose_.x_m, in.pose.y_m - last_pose_.y_m);
  }
  last_pose_ = in.pose;
  have_last_pose_ = true;
  map_.SetPathLength(path_m_);
  if (params_.with_camera) RecordPlaceFrame(in.pose, scan, ctx.now, nullptr);
  const ExploreOutput out = vantage_ ? StepVantage(in, scan, ctx.now) : StepFrontier(in);
  Publish(out, ctx.now);
  status_out_.Publish(status_, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
