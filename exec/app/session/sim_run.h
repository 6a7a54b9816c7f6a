// One simulated run (`toponav sim`) on the session skeleton (session_core.h): the simulated
// world, what the run holds beyond the core, and its kind; the reporting steps (sim_report.cc,
// sim_pictures.cc) that turn it into summary.json's truth sections, run.png and the stdout lines.
// Internal to session/.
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
#include "exec/app/session/session_core.h"
#include "exec/app/session/session_internal.h"
#include "exec/app/session/sim_meters.h"
#include "exec/app/session/telemetry.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/log/recorder.h"
#include "hal/sim/sim_environment.h"

namespace toponav::app::internal {

// The simulated world and robot: built first, they outlive the stack that reads them.
struct SimWorld {
  hal::sim::Scenario scenario;
  hal::sim::World world;
  exec::VirtualClock clock;
  std::unique_ptr<hal::sim::SimEnvironment> sim;
};

// Everything one simulated run holds beyond the core (session_core.h): the meters against the
// truth, and where the map's frame sits in the world.
struct SimRun : SimWorld, SessionCore {
  SimRun() : SessionCore("sim") {}
  std::unique_ptr<LocMeter> loc_meter;
  std::unique_ptr<NavMeter> nav_meter;
  std::unique_ptr<ExploreMeter> explore_meter;
  std::unique_ptr<TourMeter> tour_meter;
  algorithms::TopoMap saved_map;               // the last map saved (--save-map)
  std::string map_error;                       // why the last save failed (empty: it did not)
  std::unique_ptr<algorithms::RoomMap> rooms;  // --labels: the rooms the camera paints
  algorithms::Pose2d map_in_world;             // the map frame in the world (meters only)
  algorithms::Pose2d route_to_map;             // route_to in the map frame
  std::vector<algorithms::Pose2d> tour_world;  // the routed tour in the world (meters only)
  int64_t frame_limit = 0;                     // the time limit in frames
};

// `toponav sim` as a kind of session: the simulated world's Open and Run (sim_session.cc), the
// truth's sections, pictures and table at its end (sim_finish.cc).
class SimSession final : public SessionKind {
 public:
  explicit SimSession(const SimArgs& args) : args_(args) {}
  SessionCore& core() override { return run_; }
  // The output folder, the world and scenario (with the scenario's mission), the map, the
  // simulated robot, the bridge, the pacing and the recording.
  exec::Status Open() override;
  exec::Status Build() override;
  // The common observers and the meters against the truth.
  exec::Status Attach() override;
  // To the time limit, or 1 s past the mission's end, or until stopped; the map saved as it grows.
  void Run() override;

 protected:
  void AddSections(SessionResult* result, nlohmann::json* summary) override;
  void SaveMap(const SessionResult&, nlohmann::json* summary, RunOutcome* outcome) override;
  void EndLog(const SessionResult& result, nlohmann::json* closing) override;
  void Draw(const SessionResult& result, const RunOutcome&) override;
  void Print(const SessionResult& result) override;

 private:
  exec::Status PrepareOnMap();
  exec::Status OpenPorts();
  void SaveMapIfGrown(size_t* saved_nodes);
  SimArgs args_;
  SimRun run_;
  DevicePorts ports_;
};

// An explore mission's map (explored_map.json): nodes as localization's reference nodes (odom
// frame, which starts at the start pose) and edges.
nlohmann::json ExploredMapJson(const SimRun& run);
// summary.json's sections that only a simulated run has (the truth's), and the result's figures
// (sim_report.cc).
void AddSimSections(const SimRun& run, SessionResult* result, nlohmann::json* summary);
// run.png (map, track, laser points, goals, disks or the A* path) and panorama.png.
void Draw(const SimArgs& args, const SimRun& run, const SessionResult& result);
// A BARN world given alone (--world *.world): the challenge's start, goal and 100 s
// (sim_world.cc).
bool IsBarnRun(const SimArgs& args, const hal::sim::Scenario& scenario);
// --labels: the floor's rooms, checked against each other and against the world (labels of
// another floor are refused), painted apart for the simulated camera (sim_world.cc).
exec::Status PaintRooms(const SimArgs& args, SimRun* run);
// The start, goals, exploration and run hash on stdout.
void PrintResult(const SimArgs& args, const SimRun& run, const SessionResult& result);

}  // namespace toponav::app::internal
