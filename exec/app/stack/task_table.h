// The robot stack's task table, declared once (in the manner of ArduPilot's scheduler_tasks[]):
// one row per task with its name, period, offset, budget, criticality, overload policy, the
// condition under which the row is present, and the factory that makes the task. Rows run in
// table order within a frame: sense, localize, decide, guard, act. The table in
// docs/architecture.md, `toponav check-config` and RobotStack::Build all read this list; a task's
// rate is stated here and nowhere else, its channels in its Wire() (data_flow.h).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/reference_map.h"
#include "algorithms/topomap/route_planner.h"
#include "exec/app/config/config.h"
#include "exec/byte_stream.h"
#include "exec/task.h"
#include "exec/task_table.h"
#include "hal/base.h"
#include "hal/camera.h"
#include "hal/laser.h"

namespace toponav::tasks {
class ExploreTask;
class EkfTask;
class GlobalLocTask;
class LaserLocTask;
class NavTask;
class PlannerTask;
class ScriptedDriveTask;
}  // namespace toponav::tasks

namespace toponav::app {

// Which task runs in the `drive` row: with no goals (and no mission), the hold (zero commands: the
// robot never moves unless asked); with goals, the navigation controller (reactive or A* + DWA),
// or the scripted drive along them without lasers; with nav.controller: scripted, the scripted
// drive (a rounded square without goals).
enum class DriveKind { kHold, kScripted, kReactive, kAstarDwa };
DriveKind DriveKindFor(const Config& config, size_t goals);
inline bool IsController(DriveKind d) {
  return d == DriveKind::kReactive || d == DriveKind::kAstarDwa;
}

// What decides which rows are present: resolved once from the config and the session.
struct StackShape {
  bool lasers = true;
  bool camera = false;
  bool localization = false;     // needs the lasers and a reference map, or keyframes
  bool keyframes = false;        // no map: laser_loc makes its nodes (localization.keyframes)
  bool map_appearance = true;    // the reference map's nodes have appearance (camera_loc needs it)
  bool route = false;            // the planner row: needs localization and a controller
  bool guide = false;            // the guide row (nav.guide): with a controller
  bool astar_on_worker = false;  // A* + DWA's A* on the drive task's worker (nav.astar_on_worker)
  bool explore = false;          // the explore row: a mission to explore (nav takes its goals)
  bool operator_in = false;      // the operator row: commands from outside (the ROS bridge)
  bool global_start = false;     // the global_loc row: no start pose given (needs localization)
  DriveKind drive = DriveKind::kHold;
};

// Everything a row's factory may use. The devices and the map outlive the tasks.
struct TaskParts {
  const Config* config = nullptr;
  StackShape shape;
  hal::Base* base = nullptr;
  hal::Laser* laser_front = nullptr;
  hal::Laser* laser_rear = nullptr;
  hal::Camera* camera = nullptr;
  const algorithms::ReferenceMap* map = nullptr;
  algorithms::Pose2d map_start;  // the start pose in the map frame
  algorithms::RoutePlanner* planner = nullptr;
  std::vector<algorithms::Pose2d> route_tour;              // map frame
  const std::vector<algorithms::Pose2d>* goals = nullptr;  // odom frame
  exec::ByteStream* operator_port = nullptr;               // the operator row's commands
  // Set by the drive rows' factories, for the session's meters.
  const tasks::NavTask* nav = nullptr;
  const tasks::ScriptedDriveTask* scripted = nullptr;
  tasks::ExploreTask* explore = nullptr;
  const tasks::PlannerTask* planner_task = nullptr;
  const tasks::GlobalLocTask* global_loc = nullptr;
  const tasks::EkfTask* ekf = nullptr;
  const tasks::LaserLocTask* laser_loc = nullptr;
};

struct TaskRow {
  exec::TaskSpec spec;
  const char* devices;  // the device it reads ("in: ...") or commands ("out: ..."), or ""
  const char* when;     // when the row is present, for people (`present` decides)
  bool (*present)(const StackShape& shape);
  // Makes the task for `spec` (the row after the config's overrides). Null on a wiring error.
  std::unique_ptr<exec::Task> (*make)(const exec::TaskSpec& spec, TaskParts* parts);
};

// Every row, in execution order; a name may appear in more than one row when exactly one of
// them is present for any shape (the three `drive` rows).
std::span<const TaskRow> TaskRows();

// The present rows' specs, in order (before the config's overrides).
std::vector<exec::TaskSpec> TaskTableFor(const StackShape& shape);
// The present rows themselves.
std::vector<const TaskRow*> PresentRows(const StackShape& shape);
// The shape a session gives the stack: `goals` to drive to, whether there is a reference map
// (a map saved by an exploration, --map), whether a route was asked for (--goals or --route-to
// with it). RobotStack::Build and `check-config` both use it, so that
// check-config checks the very table the session will run.
// `explore`: the mission is exploration (a controller drives, localization is off: the map is
// being made).
StackShape ShapeFor(const Config& config, size_t goals, bool have_map, bool route_requested,
                    bool explore = false);
// What to say after the executive's refusal `message` of a table: with A* + DWA planning inline
// beside another heavy row, that nav.astar_on_worker makes room; "" otherwise.
std::string UnschedulableHint(const Config& config, const std::string& message);

// Makes every present row's task (placeholder devices, an empty map) and wires them on a bus of
// their own: the wiring error the executive would refuse at start, before any device is opened.
// `table` is TaskTableFor(shape) with the config's overrides applied.
exec::Status CheckWiring(const Config& config, const StackShape& shape,
                         const std::vector<exec::TaskSpec>& table);
// The config's `tasks:` overrides applied to `table`; a name that is in no row is refused, one
// whose row is absent for this shape is ignored.
exec::Status ApplyTaskOverrides(const Config& config, std::vector<exec::TaskSpec>* table);

}  // namespace toponav::app
