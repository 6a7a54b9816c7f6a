// Helpers shared by the three session kinds (sim, replay, robot): not part of the interface.
#pragma once

#include <atomic>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include <memory>
#include <vector>

#include "algorithms/localization/reference_map.h"
#include "algorithms/topomap/topo_map.h"
#include "exec/app/config/config.h"
#include "exec/app/ros/ros_bridge.h"
#include "exec/app/session/outcome.h"
#include "exec/app/session/session.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/histogram.h"
#include "exec/log/recorder.h"
#include "hal/sim/sim_kobuki.h"

namespace toponav::app::internal {

inline constexpr size_t kMaxBaseBytesPerFrame = 1 << 16;
inline constexpr size_t kMaxCameraBytesPerFrame = 1 << 18;  // two encoded panoramas
inline constexpr size_t kMaxOperatorBytesPerFrame = 1 << 12;

hal::sim::SimKobukiParams SimParamsFrom(const Config& c);
// The log's meta record: config, seed, channels and the task table.
nlohmann::json MetaJson(const Config& config, const std::string& mode,
                        const exec::Executive& executive);
// summary.json's common part: frames, missed frames, run hash, lateness, per-task statistics.
// A mission's saved map, loaded for `sim` and `run` alike.
struct LoadedMap {
  algorithms::TopoMap topo;
  algorithms::ReferenceMap reference;
  algorithms::Pose2d map_start;          // where the robot starts, map frame
  std::vector<algorithms::Pose2d> tour;  // the goals, routed in turn (route_to: one), map frame
  std::vector<std::pair<int32_t, int32_t>> edges;
  bool global_start = false;    // no --map-start: the global_loc row finds the start
  std::vector<int32_t> places;  // each node's learned place: routes through the hierarchy
};
// Checks the mission's options against each other and the config; with a map_path, loads it
// and its goals into *loaded (and returns Ok with nothing loaded without one).
exec::Status LoadMissionMap(const MissionArgs& args, const Config& config, LoadedMap* loaded);

// summary.json's `map`: what the saved map holds, and why it could not be saved (empty: it was);
// and the line people read, `map M: N nodes, P places, L levels`.
nlohmann::json SavedMapJson(const std::string& path, const algorithms::TopoMap& map,
                            const std::string& error);
std::string SavedMapLine(const std::string& path, const algorithms::TopoMap& map);

// A routed run's meta record (replay rebuilds the same planner from it): the reference map, the
// start in its frame, the tour and the route edges (the ones the exploring robot drove).
void AddRouteMeta(const algorithms::ReferenceMap& map, const algorithms::Pose2d& map_start,
                  const std::vector<algorithms::Pose2d>& tour,
                  const std::vector<std::pair<int32_t, int32_t>>& edges, nlohmann::json* meta);
nlohmann::json SummaryJson(const exec::Executive& executive, const std::string& mode,
                           double wall_s);
// Writes `j` (indented) to `path` atomically (exec/atomic_file.h); `what` names the file's role.
exec::Status WriteJson(const std::string& path, const nlohmann::json& j, const std::string& what);
// summary.json's `recording` (what the log holds and dropped), and log_failed in *outcome when
// recording stopped. Call after the recorder was closed.
nlohmann::json RecordingJson(const exec::log::Recorder& recorder, const std::string& path,
                             RunOutcome* outcome);
// Puts the outcome into the summary and writes DIR/summary.json atomically; returns the exit
// code: the outcome's, or kExitOutputsLost (the outcome then on stderr) when it cannot be written.
// A run writes it first with `final` false (`"final": false`: the map and the log were still to
// be written; the outcome may yet change), then again, final, once they are.
int WriteSummary(const std::string& out_dir, const RunOutcome& outcome, bool final,
                 nlohmann::json* summary);
// The closing lines: "wrote DIR/summary.json, ..." naming only the outputs that are there (the
// folder was claimed empty of them), and the outcome with the exit code the process returns.
std::string ClosingLines(const std::string& out_dir, const RunOutcome& outcome, int exit_code);
// summary.json's `devices`: each driver's health at the end (frames, errors, timeouts, bytes
// dropped on a full parser buffer).
nlohmann::json DeviceHealthJson(const RobotStack& stack);

// What a recording will need of the disk: the log's rate (record.log_kb_per_s) times the run's
// duration (record.open_ended_s for a run until Ctrl-C), plus the room kept for the map and the
// summary (record.keep_free_mb).
struct RecordingPlan {
  double duration_s = -1.0;  // <= 0: until stopped
  bool if_space = false;     // too little room: run without recording instead of refusing
};
uint64_t RecordingBytesNeeded(const Config& config, const RecordingPlan& plan);
// Free bytes for an unprivileged writer on the file system holding `path` (0 when unknown).
uint64_t FreeBytes(const std::string& path);
// Opens PATH (DIR/run.bag) and routes every device stream in *ports through it (null ports stay
// null), once the disk has the room the plan needs; while the run lasts the recorder stops at
// record.keep_free_mb. Null with *status set: refused (too little room, or the file cannot be
// created). Null with *status Ok: plan.if_space and too little room, said once.
std::unique_ptr<exec::log::Recorder> OpenRecording(const std::string& path, const Config& config,
                                                   const RecordingPlan& plan, DevicePorts* ports,
                                                   exec::Status* status);
// Builds the stack on `ports` and starts the executive (wiring and schedule checked).
exec::Status BuildAndStart(const Config& config, const DevicePorts& ports,
                           const std::vector<algorithms::Pose2d>& waypoints, RobotStack* stack,
                           exec::Executive* executive);
// --ros (ros_session.cc): the bridge for a run. Goals are accepted only `on_map` (there is a map
// to route on), and so are initial poses (there is localization); `clock`: publish /clock.
// /cmd_vel is taken with the config's ros.accept_cmd_vel.
std::unique_ptr<bridge::RosBridge> StartBridge(const Config& config, bool on_map, bool clock,
                                               exec::Status* status);
// /tf_static: base_link -> laser_front, laser_rear (the config's mounts) and camera; latched on
// the bridge, and once at the start of a log (so that a replayed bag places the lasers too).
std::vector<uint8_t> StaticFramesMessage(const Config& config, int64_t stamp_ns);
void PublishStaticFrames(bridge::RosBridge* bridge, const Config& config, int64_t stamp_ns);
void WriteStaticFrames(exec::log::Recorder* recorder, const Config& config);
// nav_msgs/OccupancyGrid of the map's node scans (5 cm cells); false when they reach no cell.
bool MapGridMessage(const algorithms::TopoMap& map, const Config& config, int64_t stamp_ns,
                    std::vector<uint8_t>* out);
// /map (MapGridMessage) and /toponav/topomap (MarkerArray), latched.
void PublishMap(bridge::RosBridge* bridge, const algorithms::TopoMap& map, const Config& config,
                int64_t stamp_ns);
// summary.json's `ros`: the bridge's counters and its queue latency (p50, p99).
nlohmann::json BridgeJson(const bridge::RosBridge& bridge);
// DIR/ros_timing.csv: per message its topic, stamp and when it was queued and published.
bool WriteBridgeTimings(const bridge::RosBridge& bridge, const std::string& path);

// Paces frames at `speed` times the wall clock (speed 0: does nothing). Lateness is how late a
// frame starts against its wall-clock time; a frame later than one period is missed.
class Pacer {
 public:
  Pacer(double speed, int frame_ms) : speed_(speed), frame_ms_(frame_ms) {}
  bool on() const { return speed_ > 0; }
  // Waits until frame `frame` (0 is the first) is due.
  void WaitFor(int64_t frame);
  nlohmann::json Json() const;  // summary.json's `pacing`
  int64_t missed_frames() const { return missed_; }

 private:
  double speed_;
  int frame_ms_;
  exec::MonotonicClock clock_;  // restarted at the first frame
  bool started_ = false;
  int64_t missed_ = 0;
  int64_t worst_frame_ = -1, worst_ns_ = -1;
  exec::Histogram lateness_ns_;
};

// A progress line on stderr when it is a terminal.
void Progress(const char* what, double fraction);

// summary.json's `route_hierarchy`: how the planner routed (through the map's hierarchy or flat)
// and the gap of its routes to the flat Dijkstra's; null without a route planner.
nlohmann::json RouteHierarchyJson(const RobotStack& stack);
// summary.json's `localization.keyframes` (localization.keyframes, no map): the nodes laser_loc
// made, those started without a match, those refused when full, and its fixes; null otherwise.
nlohmann::json KeyframesJson(const RobotStack& stack);

// The global start's outcome, said once when it is known: "located at ..." or why it was
// rejected (ambiguous: both poses; not found), with what to do about it.
class GlobalStartWatch final : public exec::FrameObserver {
 public:
  GlobalStartWatch(const RobotStack* stack, int frame_ms) : stack_(stack), frame_ms_(frame_ms) {}
  void OnFrameEnd(int64_t frame, exec::Duration now, const std::vector<uint64_t>&) override;
  bool rejected() const { return rejected_; }
  const std::string& message() const { return message_; }
  nlohmann::json Json() const;

 private:
  const RobotStack* stack_;
  int frame_ms_;
  bool said_ = false, rejected_ = false;
  double at_s_ = 0.0;
  std::string message_;
};

}  // namespace toponav::app::internal
