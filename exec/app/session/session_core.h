// The one skeleton of a run. Every session, on the robot, in simulation or in replay of a log,
// goes through the same phases in the same order (RunSession):
//
//   Open    the devices, the simulated world or the log's streams, and the executive over them
//   Build   the stack on those ports, the executive started (wiring and schedule checked)
//   Attach  the observers: telemetry, watches, meters, the log's head
//   Run     the frames, until the mission ends, the duration, or a stop
//   Finish  summary.json (one builder, a section per function: summary_sections.cc), the map,
//           the log's end, the pictures, the closing lines; the exit code
//
// A kind (SimSession, RobotSession, ReplaySession) supplies only what differs: how it opens and
// runs, and the sections and pictures only it has. What every kind holds is SessionCore. A new
// feature adds an observer in Attach and a section, not lines in a session's procedure.
// Internal to session/.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exec/app/config/config.h"
#include "exec/app/ros/ros_bridge.h"
#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/outcome.h"
#include "exec/app/session/session.h"
#include "exec/app/session/session_internal.h"
#include "exec/app/session/telemetry.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/log/recorder.h"

namespace toponav::app::internal {

// What every run holds, in the order it is built. A kind's own members (its clock, its devices
// or simulated world) sit in the struct that derives from it.
struct SessionCore {
  explicit SessionCore(const char* mode_name) : mode(mode_name) {}
  const char* mode;  // "sim" | "robot" | "replay": summary.json's and the log's meta record's
  Config config;
  std::string out_dir;
  const std::atomic<bool>* stop = nullptr;  // set by SIGINT / SIGTERM / SIGHUP: ends the run
  const std::atomic<int>* stop_signal = nullptr;
  bool verbose = false;  // the task and CPU tables on stdout
  bool quiet = false;    // nothing on stdout but what a benchmark reads
  int frame_ms = 20;
  double wall_s = 0.0;
  // The bag's and ROS's stamps count from this epoch (a robot: the wall clock at its start).
  int64_t epoch_ns = exec::log::Recorder::kFixedEpochNs;
  bool explore = false;  // an explore mission
  bool on_map = false;   // a saved map to localize on and route over (`loaded`)
  LoadedMap loaded;
  std::vector<algorithms::Pose2d> waypoints;  // odom frame: the scripted drive's or the goals
  algorithms::TopoMap explored;  // an explore mission's map at its end (FinishExploration)
  // The executive's meter: exact thread CPU time per release in simulation and replay (tests
  // compare its percentiles with the budgets), SampledCpuMeter on the robot (a few nanoseconds a
  // release instead of microseconds; exec/sampled_cpu_meter.h says how it estimates).
  std::unique_ptr<exec::ExecutionMeter> meter = std::make_unique<exec::ThreadTimeMeter>();
  std::unique_ptr<exec::Executive> executive;
  std::unique_ptr<exec::log::Recorder> recorder;
  std::string bag_path;
  RobotStack stack;
  std::unique_ptr<Telemetry> telemetry;
  std::unique_ptr<GlobalStartWatch> global_watch;  // a map run without --map-start
  std::unique_ptr<LocalizationWatch> loc_watch;    // a map run: ends it when it would drive blind
  std::unique_ptr<Pacer> pacer;                    // --speed, --ros: frames paced to the wall clock
  std::unique_ptr<bridge::RosBridge> bridge;       // --ros (destroyed first: nothing runs then)

  double Seconds(int64_t n) const { return static_cast<double>(n) * frame_ms * 1e-3; }
  int64_t frames_run() const { return executive->frame_stats().frames; }
};

class SessionKind {
 public:
  virtual ~SessionKind() = default;
  virtual SessionCore& core() = 0;
  const SessionCore& core() const { return const_cast<SessionKind*>(this)->core(); }

  virtual exec::Status Open() = 0;
  virtual exec::Status Build() = 0;
  virtual exec::Status Attach() = 0;
  virtual void Run() = 0;
  // The start was refused (Open, Build or Attach failed): whatever was opened is made safe.
  virtual void Refused() {}
  // The run's end; the default writes summary.json, the map, the log's end and the pictures in
  // the order that keeps the most on a failing disk (session_skeleton.cc). Replay has no
  // outputs: it overrides this with its verdict.
  virtual int Finish(SessionResult* result);

 protected:
  // The kind's own sections of summary.json, after the common ones (it may refine them), and
  // the result's figures that come from them.
  virtual void AddSections(SessionResult*, nlohmann::json*) {}
  // What only the kind knows about how the run ended (a device lost), after the mission's own.
  virtual void AddOutcome(nlohmann::json*, RunOutcome*) {}
  // The explore mission's map file and last /map (a failed save: save_failed in *outcome).
  virtual void SaveMap(const SessionResult&, nlohmann::json*, RunOutcome*) {}
  // The log's last records before it is closed with `closing` (the summary).
  virtual void EndLog(const SessionResult&, nlohmann::json* /*closing*/) {}
  // run.png and the like; the kind's lines on stdout before the closing lines.
  virtual void Draw(const SessionResult&, const RunOutcome&) {}
  virtual void Print(const SessionResult&) {}
};

// Open, Build, Attach, Run, Finish; exit code 2 (the message said) when the start is refused.
SessionResult RunSession(SessionKind* kind);

// The options every kind of run takes alike (SimArgs and RunArgs both have them).
template <class Args>
void TakeCommonArgs(const Args& args, SessionCore* core) {
  core->config = args.config;
  core->out_dir = args.out_dir;
  core->stop = args.stop;
  core->stop_signal = args.stop_signal;
  core->verbose = args.verbose;
}

// After the frames of an explore mission: the pose graph's last loop closures and every node's
// place reach the map, and `core->explored` is the mission's map, built once for the summary,
// the map file and the log's last /map.
void FinishExploration(SessionCore* core);

// Localize on `core->loaded`, and route over its edges and places to its tour.
void UseLoadedMap(SessionCore* core);
// Telemetry (`sim`: with the truth; `odom_origin` the odom frame in the world) and, with --ros,
// the bridge's static frames and map; the localization and global-start watches; the log's head.
void AttachCommon(SessionCore* core, const hal::sim::SimEnvironment* sim,
                  const algorithms::Pose2d& odom_origin, size_t expected_points);
// The log's meta record (MetaJson, the map run's route, the mission, `extra`), the static frames
// and, on a map run, the map it localizes on (frame 0's records).
void WriteRecordingHead(SessionCore* core, const nlohmann::json& extra);

// summary.json: the run's statistics and every section the core can say (summary_sections.cc);
// null sections are left out.
nlohmann::json CommonSummary(const SessionCore& core);
// The mission's own outcome (mission_outcome.h) from the core.
void AssessCore(const SessionCore& core, double duration_s, RunOutcome* outcome);

}  // namespace toponav::app::internal
