// One simulated run (`toponav sim`) as the steps of RunSim see it: what is built, in order, and
// the reporting steps (sim_report.cc) that turn it into summary.json, run.png and the stdout
// table. Internal to session/.
#pragma once

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/geometry/room_map.h"
#include "algorithms/localization/reference_map.h"
#include "algorithms/topomap/topo_map.h"
#include "exec/app/config/config.h"
#include "exec/app/session/explore_meter.h"
#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/session.h"
#include "exec/app/session/session_internal.h"
#include "exec/app/session/sim_meters.h"
#include "exec/app/session/telemetry.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/log/recorder.h"
#include "hal/sim/sim_environment.h"

namespace toponav::app::internal {

// Everything one simulated run holds, in the order it is built.
struct SimRun {
  Config config;
  hal::sim::Scenario scenario;
  hal::sim::World world;
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  std::unique_ptr<exec::Executive> executive;
  std::unique_ptr<hal::sim::SimEnvironment> sim;
  std::unique_ptr<exec::log::Recorder> recorder;
  std::string bag_path;
  std::vector<algorithms::Pose2d> waypoints;  // odom frame
  RobotStack stack;
  algorithms::ReferenceMap map;  // localization's reference nodes (empty: no localization)
  std::unique_ptr<Telemetry> telemetry;
  std::unique_ptr<LocMeter> loc_meter;
  std::unique_ptr<internal::GlobalStartWatch> global_watch;  // a map run without --map-start
  std::unique_ptr<NavMeter> nav_meter;
  std::unique_ptr<ExploreMeter> explore_meter;
  std::unique_ptr<TourMeter> tour_meter;
  std::unique_ptr<LocalizationWatch> loc_watch;  // a map run: ends it when it would drive blind
  algorithms::TopoMap saved_map;                 // the last map saved (--save-map)
  // --map: the map file, and what follows from it.
  std::unique_ptr<algorithms::RoomMap> rooms;  // --labels: the rooms the camera paints
  bool on_map = false;
  bool global_start = false;  // no --map-start: the stack finds the start on the map
  algorithms::TopoMap topo;
  algorithms::Pose2d map_start;                    // the start pose in the map frame
  algorithms::Pose2d map_in_world;                 // the map frame in the world (meters only)
  algorithms::Pose2d route_to_map;                 // route_to in the map frame
  std::vector<algorithms::Pose2d> route_tour_map;  // the routed tour, map frame
  std::vector<algorithms::Pose2d> tour_world;      // the same in the world (meters only)
  std::vector<std::pair<int32_t, int32_t>> route_edges;
  std::vector<int32_t> route_places;  // each node's learned place (the map's hierarchy)
  std::string map_error;              // why the last save failed (empty: it did not)
  int frame_ms = 20;
  int64_t frames = 0;                         // the time limit in frames
  std::unique_ptr<Pacer> pacer;               // --speed, --ros: frames paced to the wall clock
  std::unique_ptr<bridge::RosBridge> bridge;  // --ros (destroyed first: nothing runs then)

  double Seconds(int64_t n) const { return static_cast<double>(n) * frame_ms * 1e-3; }
};

// The world, the simulated robot, the recording and the stack; the executive started.

// The result and summary.json's content (without the log's name).
nlohmann::json Summarize(const SimRun& run, SessionResult* result);
// An explore mission's map (explored_map.json): nodes as localization's reference nodes (odom
// frame, which starts at the start pose) and edges.
nlohmann::json ExploredMapJson(const SimRun& run);
// run.png (map, track, laser points, goals, disks or the A* path) and panorama.png.
void Draw(const SimArgs& args, const SimRun& run, const SessionResult& result);
// The explore mission's map file (--save-map) and, with --ros, /map: when nodes were added since
// the save that counted *saved_nodes (static_cast<size_t>(-1): whatever was added), atomically; a
// failed save keeps the previous file and sets run->map_error (sim_session.cc).
void SaveMap(const SimArgs& args, SimRun* run, size_t* saved_nodes);
// A BARN world given alone (--world *.world): the challenge's start, goal and 100 s
// (sim_world.cc).
bool IsBarnRun(const SimArgs& args, const hal::sim::Scenario& scenario);
// --labels: the floor's rooms, checked against each other and against the world (labels of
// another floor are refused), painted apart for the simulated camera (sim_world.cc).
exec::Status PaintRooms(const SimArgs& args, SimRun* run);
// The end of the run (sim_finish.cc): summary.json with the outcome, the log closed, pictures;
// result->exit_code is the outcome's.
void FinishSim(const SimArgs& args, SimRun* run, SessionResult* result);
// The statistics table, goals, run hash and outputs on stdout.
void PrintResult(const SimArgs& args, const SimRun& run, const SessionResult& result);

}  // namespace toponav::app::internal
