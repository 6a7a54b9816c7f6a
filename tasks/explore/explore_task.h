// explore: explores the place from nothing (thesis chapter 3) and records the topological map
// it builds (algorithms/exploration/): with method vantage, the thesis's vantage points
// (vantage_explorer.h) and a map node at each (explored_map.h); with method frontier, the peer,
// explore_lite's frontier explorer (frontier_explorer.h). Either hands nav one goal pose at a
// time on the route channel; the reactive navigator (or A* + DWA) drives there.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    odom (OdometryMsg), scan (ScanMsg), nav (NavStatusMsg: the goal's end), and with
//             the camera panorama (PanoramaMsg): each node keeps the DFC of the newest panorama
//             (appearance.h, eq. 4.7) when it is under 1 s old, its appearance for localization
//             (chapter 4) and place detection (appendix D)
//   frame     odom (the place's frame: the robot's own odometry, never ground truth)
//   outputs   route (RouteMsg: one goal, or none to stop), explore (ExploreStatusMsg)
//   map       a node at each new vantage point, its laser matches (parent, loop candidates)
//             one per step after it (ExploredMap::StepAdd: all at once took 8-19 ms of CPU on
//             the COLD floors, against the row's 8 ms); every kTrackEverySteps steps that the
//             robot is still, the scan is matched against the nearest node, so that a node's pose
//             never rests on a long stretch of odometry (explored_map.h).
//   faults    while the merged scan is stale (a laser dropped, or none for scan_timeout_s) the
//   explorer is held and the
//             safety task stops the robot; it resumes with the scan, and ends (end kFault) after
//             fault_timeout_s. Nothing moves before odometry and a scan.
// Everything is sized at construction; Step does not allocate.
#pragma once

#include <memory>

#include "algorithms/exploration/explored_map.h"
#include "algorithms/exploration/frontier_explorer.h"
#include "algorithms/exploration/vantage_explorer.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/param_table.h"
#include "algorithms/topomap/topo_map_build.h"
#include "exec/task.h"
#include "exec/worker.h"
#include "tasks/explore/explore_messages.h"
#include "tasks/explore/place_job.h"
#include "tasks/messages.h"
#include "tasks/nav/nav_messages.h"

namespace toponav::tasks {

enum class ExploreMethod : uint8_t { kVantage = 0, kFrontier = 1 };

struct ExploreTaskParams {
  ExploreMethod method = ExploreMethod::kVantage;
  algorithms::VantageParams vantage;
  algorithms::FrontierParams frontier;
  algorithms::ExploredMapParams map;
  double fault_timeout_s = 10.0;
  double scan_timeout_s = 0.3;  // a merged scan older than this is stale (safety's rule)
  bool with_camera = false;     // record each node's appearance from the panorama
  // With the camera: the appearance stream for place detection, a frame (descriptor and scan
  // depths) every place_spacing_m of travel and at each node, at most max_place_frames.
  double place_spacing_m = 0.4;
  size_t max_place_frames = 4000;
  double max_range_m = 5.6;  // the scan depths' clamp
  // With the camera and vantage points: learn the places from that stream as the robot goes,
  // and grow the hierarchy over them (place_job.h), on a second worker.
  bool places_online = true;
  algorithms::PlaceLearnerParams places;
};

// The config keys of ExploreTaskParams (algorithms/param_table.h).
inline algorithms::ParamRows<ExploreTaskParams> ExploreTaskParamRows() {
  static const algorithms::ParamRow<ExploreTaskParams> kRows[] = {
      {"explore.fault_timeout_s", &ExploreTaskParams::fault_timeout_s, 0.1, 3600.0, "s",
       "a fault (no scan, no odometry) this long ends the exploration"},
      {"places.frame_spacing_m", &ExploreTaskParams::place_spacing_m, 0.05, 10.0, "m",
       "an explore mission records a place frame every this much travel"},
      {"places.max_frames", &ExploreTaskParams::max_place_frames, 1, 100000, "",
       "and at most this many"},
      {"places.online", &ExploreTaskParams::places_online, 0, 0, "",
       "learn the places and grow the hierarchy while exploring (off: after the mission)"},
  };
  return kRows;
}

class ExploreTask final : public exec::Task {
 public:
  explicit ExploreTask(const ExploreTaskParams& params);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

  const ExploreTaskParams& params() const { return params_; }
  const algorithms::ExploredMap& map() const { return map_; }
  const algorithms::VantageExplorer* vantage() const { return vantage_.get(); }
  const algorithms::FrontierExplorer* frontier() const { return frontier_.get(); }
  const ExploreStatusMsg& status() const { return status_; }
  // Waits for a pose graph job in flight and applies it (at the end of a run, before the map is
  // saved; never in a frame).
  void FinishPoseGraph();
  // The same for the place job, then its last run over the whole stream: the open place is
  // flushed and every node placed (after FinishPoseGraph; never in a frame).
  void FinishPlaces();
  // The places learned online and their hierarchy, once FinishPlaces ran (null before, or when
  // not learning online: while the run goes on the job belongs to the worker).
  const PlaceJob* finished_places() const { return places_finished_ ? place_job_.get() : nullptr; }
  // The appearance stream (with the camera): frames recorded, each frame's descriptor and scan
  // depths, and the frame recorded at each node (-1: none).
  size_t place_frames() const { return place_frames_; }
  const algorithms::AppearanceDescriptor& frame_descriptor(size_t i) const {
    return frame_desc_[i];
  }
  const std::array<float, algorithms::kBubbleBins>& frame_depths(size_t i) const {
    return frame_depths_[i];
  }
  const algorithms::Pose2d& frame_pose(size_t i) const { return frame_pose_[i]; }
  int32_t node_frame(size_t node) const {
    return node < node_frame_.size() ? node_frame_[node] : -1;
  }
  // Node `node`'s appearance (the DFC of the panorama when it was recorded), or null.
  const algorithms::Dfc* appearance(size_t node) const {
    return node < has_dfc_.size() && has_dfc_[node] != 0 ? &node_dfc_[node] : nullptr;
  }

 private:
  void Publish(const algorithms::ExploreOutput& out, exec::Duration now);
  // One step of the method: its output, the map's node work, the status.
  algorithms::ExploreOutput StepVantage(const algorithms::ExploreInput& in, const ScanMsg& scan,
                                        exec::Duration now);
  algorithms::ExploreOutput StepFrontier(const algorithms::ExploreInput& in);
  void AddNode(const algorithms::Pose2d& odom, const ScanMsg& scan, exec::Duration now);
  // The node being added got its last laser match: the status shows where it was placed.
  void NodePlaced();
  // A frame of the appearance stream when the robot moved place_spacing_m since the last (or
  // `dfc`, a node's, is given); nothing without a panorama under 1 s old.
  void RecordPlaceFrame(const algorithms::Pose2d& odom, const ScanMsg& scan, exec::Duration now,
                        const algorithms::Dfc* dfc);

  ExploreTaskParams params_;
  std::unique_ptr<algorithms::VantageExplorer> vantage_;
  std::unique_ptr<algorithms::FrontierExplorer> frontier_;
  algorithms::ExploredMap map_;
  std::vector<int32_t> node_of_base_;  // -1: no node
  exec::Reader<OdometryMsg> odom_in_;
  exec::Reader<ScanMsg> scan_in_;
  exec::Reader<NavStatusMsg> nav_in_;
  exec::Reader<PanoramaMsg> pano_in_;
  algorithms::DfcComputer dfc_;
  std::vector<algorithms::Dfc> node_dfc_;  // max_nodes
  std::vector<uint8_t> has_dfc_;
  std::vector<algorithms::AppearanceDescriptor> frame_desc_;  // max_place_frames
  std::vector<std::array<float, algorithms::kBubbleBins>> frame_depths_;
  std::vector<algorithms::Pose2d> frame_pose_;  // the odometry pose each frame was seen from
  std::vector<int32_t> node_frame_;             // max_nodes
  size_t place_frames_ = 0;
  algorithms::Pose2d last_frame_odom_;
  algorithms::Dfc frame_dfc_;             // scratch: the last stream frame's DFC
  uint64_t frame_dfc_seq_ = 0;            // the panorama it is of (0: none)
  algorithms::LaserBubble place_bubble_;  // the frames' depth profile (kBubbleBins bins)
  exec::Writer<RouteMsg> route_out_;
  exec::Writer<ExploreStatusMsg> status_out_;
  RouteMsg route_;
  ExploreStatusMsg status_;
  uint64_t last_scan_seq_ = 0;
  int steps_since_track_ = 0;
  static constexpr int kTrackEverySteps = 5;  // 1 s at 5 Hz
  static constexpr double kStillMps = 0.03, kStillRadps = 0.05;
  double stale_since_s_ = -1.0;
  // The pose graph (explored_map.h): solved on the worker, taken kTakeAfterSteps releases after
  // it was handed over, whatever the worker's speed, so replay sees the same map.
  void StepPoseGraph(bool submit);
  std::unique_ptr<algorithms::PoseGraphJob> job_;
  std::unique_ptr<exec::Worker> worker_;
  int job_steps_ = 0;
  double path_m_ = 0.0;  // odometry's path length, for the edges' odometry sigmas
  algorithms::Pose2d last_pose_;
  bool have_last_pose_ = false;
  static constexpr int kTakeAfterSteps = 5;  // 1 s at 5 Hz
  // The place job (place_job.h): handed the stream's new frames when the last result was
  // taken, taken kTakeAfterSteps releases later, like the pose graph's.
  void StepPlaces();
  void TakePlaces();
  std::unique_ptr<PlaceJob> place_job_;
  std::unique_ptr<exec::Worker> place_worker_;
  int place_steps_ = 0;
  size_t place_frames_handed_ = 0;
  bool places_finished_ = false;
};

}  // namespace toponav::tasks
