// The world and scenario of a simulated run (`sim`): the scenario's, --world's, BARN's start
// and goal, or an empty room; the start where the robot fits.
#include <cmath>

#include "exec/app/datasets/floor_labels.h"
#include "exec/app/session/session.h"
#include "exec/app/session/sim_run.h"
#include "hal/sim/scenario_loader.h"
#include "hal/sim/world_loader.h"

namespace toponav::app {

namespace internal {

bool IsBarnRun(const SimArgs& args, const hal::sim::Scenario& scenario) {
  return args.scenario_path.empty() && scenario.world_path.ends_with(".world");
}

// --labels: the floor's rooms, checked against each other and the world, painted apart for the
// simulated camera.
exec::Status PaintRooms(const SimArgs& args, SimRun* run) {
  if (args.labels_path.empty()) return exec::Status::Ok();
  std::vector<algorithms::RoomPolygon> polygons;
  if (exec::Status s = datasets::LoadFloorLabels(args.labels_path, &polygons); !s.ok()) return s;
  run->rooms = std::make_unique<algorithms::RoomMap>(polygons);
  if (exec::Status s = datasets::CheckRoomOverlaps(args.labels_path, *run->rooms); !s.ok()) {
    return s;
  }
  if (exec::Status s = datasets::CheckLabelsCoverWorld(args.labels_path, *run->rooms,
                                                       run->world.grid, run->world.source);
      !s.ok()) {
    return s;
  }
  run->sim->SetRoomPaint(run->rooms.get(), kRoomPaintSeed);
  return exec::Status::Ok();
}

}  // namespace internal

namespace {

// Spirals out from the grid's centre to the nearest cell with `clearance_m` free around it.
bool FindFreeSpot(const algorithms::OccupancyGrid& g, double clearance_m, algorithms::Pose2d* out) {
  const int cx = g.width() / 2, cy = g.height() / 2;
  const int max_r = std::max(g.width(), g.height());
  const int step = std::max(1, static_cast<int>(0.1 / g.resolution_m()));
  for (int r = 0; r < max_r; r += step) {
    for (int dy = -r; dy <= r; dy += step) {
      for (int dx = -r; dx <= r; dx += step) {
        if (std::max(std::abs(dx), std::abs(dy)) != r && r != 0) continue;
        const double x = g.origin_x_m() + (cx + dx + 0.5) * g.resolution_m();
        const double y = g.origin_y_m() + (cy + dy + 0.5) * g.resolution_m();
        if (!g.DiskOverlaps(x, y, clearance_m)) {
          *out = {x, y, 0.0};
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace

exec::Status PrepareSimWorld(const SimArgs& args, hal::sim::Scenario* scenario,
                             hal::sim::World* world) {
  if (!args.scenario_path.empty()) {
    if (exec::Status s = hal::sim::LoadScenario(args.scenario_path, scenario); !s.ok()) return s;
  }
  if (!args.world_path.empty()) scenario->world_path = args.world_path;
  if (scenario->world_path.empty()) {
    // No world given: an empty 12 m x 12 m room with walls, the robot in the middle.
    *world = hal::sim::EmptyRoom();
    scenario->source = "(no scenario)";
    if (!args.has_start) return exec::Status::Ok();
    scenario->start = args.start;
    scenario->source = "--start";
    return hal::sim::CheckScenarioAgainstWorld(*scenario, *world, args.config.robot.radius_m);
  }
  if (exec::Status s = hal::sim::LoadWorld(scenario->world_path, scenario->resolution_m, world);
      !s.ok()) {
    // Name the scenario that referred to the world, unless --world gave it.
    if (!args.world_path.empty()) return s;
    return exec::Status::Error(scenario->source + ": key 'world': " + s.message());
  }
  if (internal::IsBarnRun(args, *scenario)) {
    scenario->start = {-2.25, 3.0, M_PI / 2};  // the BARN challenge's start, goal and limit
    scenario->goals = {{-2.25, 13.0, M_PI / 2}};
    scenario->time_limit_s = 100.0;
  } else if (args.scenario_path.empty()) {
    // A world without a scenario: start at the free spot nearest the world's centre.
    if (!FindFreeSpot(world->grid, args.config.robot.radius_m + 0.1, &scenario->start)) {
      return exec::Status::Error(scenario->world_path + ": no free spot for the robot");
    }
  }
  if (args.has_start) {
    scenario->start = args.start;
    if (args.scenario_path.empty()) scenario->source = "--start";
  }
  return hal::sim::CheckScenarioAgainstWorld(*scenario, *world, args.config.robot.radius_m);
}

}  // namespace toponav::app
