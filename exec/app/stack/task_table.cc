#include "exec/app/stack/task_table.h"

#include <algorithm>
#include <array>
#include <set>
#include <string>

#include "exec/app/stack/data_flow.h"
#include "exec/app/stack/task_params.h"
#include "tasks/base/base_rx_task.h"
#include "tasks/base/base_tx_task.h"
#include "tasks/camera/camera_task.h"
#include "tasks/drive/hold_task.h"
#include "tasks/drive/scripted_drive_task.h"
#include "tasks/explore/explore_task.h"
#include "tasks/laser/laser_task.h"
#include "tasks/localization/camera_loc_task.h"
#include "tasks/localization/ekf_task.h"
#include "tasks/localization/global_loc_task.h"
#include "tasks/localization/laser_loc_task.h"
#include "tasks/monitor/monitor_task.h"
#include "tasks/nav/guide_task.h"
#include "tasks/nav/nav_task.h"
#include "tasks/nav/planner_task.h"
#include "tasks/operator/operator_task.h"
#include "tasks/safety/safety_task.h"

namespace toponav::app {
namespace {

using exec::Criticality;
using exec::OverloadPolicy;
using TaskPtr = std::unique_ptr<exec::Task>;

constexpr Criticality kCritical = Criticality::kCritical;
constexpr Criticality kNormal = Criticality::kNormal;
constexpr Criticality kBackground = Criticality::kBackground;
constexpr OverloadPolicy kRunLate = OverloadPolicy::kRunLate;
constexpr OverloadPolicy kSkipNext = OverloadPolicy::kSkipNext;

bool WithCameraLocalization(const StackShape& s);

double FrameSeconds(const TaskParts& p) { return p.config->executive.frame_ms * 1e-3; }

TaskPtr MakeBaseRx(const exec::TaskSpec&, TaskParts* p) {
  return std::make_unique<tasks::BaseRxTask>(p->base, OdometryParamsFrom(*p->config));
}
TaskPtr MakeLaser(const exec::TaskSpec&, TaskParts* p) {
  tasks::LaserTaskParams laser;
  laser.stale_after_s = p->config->governor.laser_timeout_s;
  return std::make_unique<tasks::LaserTask>(p->laser_front, p->laser_rear, laser);
}
TaskPtr MakeCamera(const exec::TaskSpec&, TaskParts* p) {
  return std::make_unique<tasks::CameraTask>(p->camera);
}
TaskPtr MakeLaserLoc(const exec::TaskSpec&, TaskParts* p) {
  const LocalizationConfig& l = p->config->localization;
  tasks::LaserKeyframeParams keyframes;
  keyframes.enabled = p->shape.keyframes;
  keyframes.spacing_m = l.keyframe_spacing_m;
  keyframes.capacity = l.keyframes_max;
  auto t = std::make_unique<tasks::LaserLocTask>(p->map, l.laser_every, l.match_degenerate_info,
                                                 l.match_spacing_m, keyframes);
  p->laser_loc = t.get();
  return t;
}
TaskPtr MakeCameraLoc(const exec::TaskSpec&, TaskParts* p) {
  return std::make_unique<tasks::CameraLocTask>(p->map,
                                                p->config->localization.camera_every_frames);
}
TaskPtr MakeGlobalLoc(const exec::TaskSpec&, TaskParts* p) {
  auto t = std::make_unique<tasks::GlobalLocTask>(
      p->map, p->shape.camera && p->shape.map_appearance, algorithms::GlobalStartParams{});
  p->global_loc = t.get();
  return t;
}
TaskPtr MakeOperator(const exec::TaskSpec&, TaskParts* p) {
  return std::make_unique<tasks::OperatorTask>(p->operator_port);
}
TaskPtr MakeEkf(const exec::TaskSpec&, TaskParts* p) {
  auto t = std::make_unique<tasks::EkfTask>(
      p->map_start, FrameSeconds(*p), WithCameraLocalization(p->shape), EkfParamsFrom(*p->config));
  if (p->shape.operator_in) t->TakeOperatorPoses();
  if (p->shape.global_start) t->AwaitGlobalStart();
  p->ekf = t.get();
  return t;
}
TaskPtr MakePlanner(const exec::TaskSpec&, TaskParts* p) {
  auto t = std::make_unique<tasks::PlannerTask>(p->planner, p->route_tour);
  if (p->shape.operator_in) t->TakeOperatorGoals();
  p->planner_task = t.get();
  return t;
}
TaskPtr MakeExplore(const exec::TaskSpec&, TaskParts* p) {
  tasks::ExploreTaskParams params = ExploreParamsFrom(*p->config);
  params.with_camera = p->shape.camera;
  auto e = std::make_unique<tasks::ExploreTask>(params);
  p->explore = e.get();
  return e;
}
TaskPtr MakeScriptedDrive(const exec::TaskSpec&, TaskParts* p) {
  auto d =
      std::make_unique<tasks::ScriptedDriveTask>(ScriptedDriveParamsFrom(*p->config, *p->goals));
  p->scripted = d.get();
  return d;
}
TaskPtr MakeHold(const exec::TaskSpec&, TaskParts* p) {
  auto t = std::make_unique<tasks::HoldTask>();
  if (p->shape.operator_in && p->config->ros.accept_cmd_vel) {
    t->TakeOperatorVelocity(p->config->ros.cmd_vel_timeout_s);
  }
  return t;
}
TaskPtr MakeNav(const exec::TaskSpec& spec, TaskParts* p) {
  tasks::NavTaskParams np = NavParamsFrom(*p->config, *p->goals, p->shape.drive, spec);
  np.route_input = p->shape.route || p->shape.explore;
  if (p->shape.localization) {
    // Drive on the localized map pose: the goals go from the odom frame (which starts at the
    // start pose) to the map frame.
    np.use_map_pose = true;
    np.origin = p->map_start;
    for (algorithms::Pose2d& g : np.goals) g = algorithms::Compose(p->map_start, g);
  }
  auto n = std::make_unique<tasks::NavTask>(np);
  p->nav = n.get();
  return n;
}
TaskPtr MakeGuide(const exec::TaskSpec&, TaskParts* p) {
  tasks::GuideTaskParams gp = GuideParamsFrom(*p->config);
  // The frame and origin of nav's goals (see MakeNav).
  gp.use_map_pose = p->shape.localization;
  if (gp.use_map_pose) gp.origin = p->map_start;
  return std::make_unique<tasks::GuideTask>(gp);
}
TaskPtr MakeSafety(const exec::TaskSpec&, TaskParts* p) {
  return std::make_unique<tasks::SafetyTask>(GovernorLimitsFrom(*p->config), FrameSeconds(*p),
                                             p->config->robot.radius_m);
}
TaskPtr MakeMonitor(const exec::TaskSpec&, TaskParts*) {
  return std::make_unique<tasks::MonitorTask>();
}
TaskPtr MakeBaseTx(const exec::TaskSpec&, TaskParts* p) {
  return std::make_unique<tasks::BaseTxTask>(p->base);
}

bool Always(const StackShape&) { return true; }
bool WithLasers(const StackShape& s) { return s.lasers; }
bool WithCamera(const StackShape& s) { return s.camera; }
bool WithOperator(const StackShape& s) { return s.operator_in; }
bool WithLocalization(const StackShape& s) { return s.localization; }
bool WithCameraLocalization(const StackShape& s) {
  return s.localization && s.camera && s.map_appearance && !s.keyframes;
}
bool WithRoute(const StackShape& s) { return s.route; }
bool WithGlobalStart(const StackShape& s) { return s.localization && s.global_start; }
bool Exploring(const StackShape& s) { return s.explore; }
bool Holding(const StackShape& s) { return s.drive == DriveKind::kHold; }
bool Scripted(const StackShape& s) { return s.drive == DriveKind::kScripted; }
bool Reactive(const StackShape& s) { return s.drive == DriveKind::kReactive; }
bool AstarDwa(const StackShape& s) { return s.drive == DriveKind::kAstarDwa && !s.astar_on_worker; }
bool AstarDwaOnWorker(const StackShape& s) {
  return s.drive == DriveKind::kAstarDwa && s.astar_on_worker;
}
bool Guided(const StackShape& s) { return s.guide && IsController(s.drive); }

// One row per task, two lines each: {name, period_ms, offset_ms, budget_us, criticality,
// overload}, then the devices it touches, when it is present (for people; the condition is the
// function after it) and the factory. The channels each task reads and writes are not written
// here: they are what its Wire() asks the bus for (data_flow.h, `check-config --describe`).
// The localization rows come after the sensors and before the drive row; they work only in
// frames with new data. The controllers run at 25 Hz; A* + DWA replans on the whole grid, hence
// its budget. guide runs at 5 Hz in frames the controllers do not use (80 mod 40 = 0); explore
// too, in others (120 mod 40 = 0, 120 mod 200 != 80), before the drive row so that nav takes a
// new goal in the frame it is given.
// clang-format off
const std::array<TaskRow, 19> kRows = {{
    {{"base_rx",       20,    0,    400, kCritical,   kRunLate},
     "in: Kobuki feedback", "always", Always, MakeBaseRx},
    {{"operator",     100,    0,    100, kNormal,     kSkipNext},
     "in: the ROS bridge's commands", "with --ros", WithOperator, MakeOperator},
    {{"laser",         20,    0,   1500, kCritical,   kRunLate},
     "in: two URG-04LX", "with devices.lasers_enabled", WithLasers, MakeLaser},
    {{"camera",       100,   60,    500, kNormal,     kSkipNext},
     "in: omnidirectional camera", "with devices.camera.enabled", WithCamera, MakeCamera},
    {{"laser_loc",     20,    0,   3000, kNormal,     kSkipNext},
     "", "with localization (every 2nd scan)", WithLocalization, MakeLaserLoc},
    {{"camera_loc",    20,    0,   2500, kNormal,     kSkipNext},
     "", "with localization and the camera on a map (at most 2 Hz)", WithCameraLocalization,
     MakeCameraLoc},
    {{"global_loc",   100,   40,   7000, kBackground, kSkipNext},
     "", "with --map and no --map-start (one node per step)", WithGlobalStart, MakeGlobalLoc},
    {{"ekf",           20,    0,    100, kNormal,     kRunLate},
     "", "with localization", WithLocalization, MakeEkf},
    {{"planner",     1000,   60,   2000, kNormal,     kSkipNext},
     "", "with --map and a route", WithRoute, MakePlanner},
    {{"guide",        200,   80,   2500, kNormal,     kSkipNext},
     "", "with a controller and nav.guide", Guided, MakeGuide},
    {{"explore",      200,  120,   8000, kNormal,     kSkipNext},
     "", "with --mission explore", Exploring, MakeExplore},
    {{"drive",        100,   20,    100, kNormal,     kSkipNext},
     "", "hold: no goals, no mission", Holding, MakeHold},
    {{"drive",        100,   20,    300, kNormal,     kSkipNext},
     "", "scripted (nav.controller: scripted)", Scripted, MakeScriptedDrive},
    {{"drive",         40,   20,   1000, kNormal,     kSkipNext},
     "", "reactive navigator", Reactive, MakeNav},
    {{"drive",         40,   20,  12000, kNormal,     kSkipNext},
     "", "A* + DWA", AstarDwa, MakeNav},
    {{"drive",         40,   20,   7000, kNormal,     kSkipNext},
     "", "A* + DWA, A* on a worker", AstarDwaOnWorker, MakeNav},
    {{"safety",        20,    0,    200, kCritical,   kRunLate},
     "", "always", Always, MakeSafety},
    {{"monitor",     1000,   40,    300, kBackground, kSkipNext},
     "", "always", Always, MakeMonitor},
    {{"base_tx",       20,    0,    300, kCritical,   kRunLate},
     "out: Kobuki command", "always", Always, MakeBaseTx},
}};
// clang-format on

}  // namespace

DriveKind DriveKindFor(const Config& config, size_t goals) {
  // Only an explicit `nav.controller: scripted` drives without being asked.
  if (config.nav.controller == NavControllerKind::kScripted) return DriveKind::kScripted;
  if (goals == 0) return DriveKind::kHold;
  // Goals without lasers: the controllers need scans, the scripted drive follows the waypoints.
  if (!config.devices.lasers_enabled) return DriveKind::kScripted;

  return config.nav.controller == NavControllerKind::kAstarDwa ? DriveKind::kAstarDwa
                                                               : DriveKind::kReactive;
}

std::span<const TaskRow> TaskRows() { return kRows; }

std::vector<const TaskRow*> PresentRows(const StackShape& shape) {
  std::vector<const TaskRow*> rows;
  for (const TaskRow& row : kRows) {
    if (row.present(shape)) rows.push_back(&row);
  }
  return rows;
}

std::vector<exec::TaskSpec> TaskTableFor(const StackShape& shape) {
  std::vector<exec::TaskSpec> table;
  for (const TaskRow* row : PresentRows(shape)) table.push_back(row->spec);
  return table;
}

StackShape ShapeFor(const Config& config, size_t goals, bool have_map, bool route_requested,
                    bool explore) {
  StackShape shape;
  shape.lasers = config.devices.lasers_enabled;
  shape.camera = config.devices.camera_enabled;
  shape.explore = explore && shape.lasers;
  // Exploring and routing ask the robot to move, though no goal is given up front.
  const bool asked = shape.explore || (route_requested && have_map);
  shape.drive = DriveKindFor(config, asked ? std::max<size_t>(goals, 1) : goals);
  if (!IsController(shape.drive)) shape.explore = false;
  // Without a map the robot localizes on its own scans when it drives to goals (keyframes), not
  // when it holds still or runs the scripted drive.
  const bool keyframes = config.localization.keyframes && IsController(shape.drive);
  shape.localization =
      config.localization.enabled && shape.lasers && (have_map || keyframes) && !shape.explore;
  shape.keyframes = shape.localization && !have_map;
  shape.route = shape.localization && route_requested && IsController(shape.drive);
  shape.guide = config.nav.guide;
  shape.astar_on_worker = config.nav.task.astar_dwa.defer_plan;
  return shape;
}

std::string UnschedulableHint(const Config& config, const std::string& message) {
  if (config.nav.controller != NavControllerKind::kAstarDwa ||
      config.nav.task.astar_dwa.defer_plan || message.find("unschedulable") == std::string::npos) {
    return "";
  }
  return " (A* + DWA plans inside its 12 ms drive row; nav.astar_on_worker: true plans on a worker "
         "thread and declares 7 ms)";
}

exec::Status CheckWiring(const Config& config, const StackShape& shape,
                         const std::vector<exec::TaskSpec>& table) {
  std::vector<RowFlow> flow;
  return DescribeFlow(config, shape, table, &flow);
}

exec::Status ApplyTaskOverrides(const Config& config, std::vector<exec::TaskSpec>* table) {
  std::set<std::string> known;
  for (const TaskRow& row : kRows) known.insert(row.spec.name);
  for (const auto& [name, o] : config.task_overrides) {
    if (known.count(name) == 0) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      const auto where = config.task_override_where.find(name);
      return exec::Status::Error((where != config.task_override_where.end()
                                      ? where->second
                                      : config.source + ": key 'tasks." + name + "'") +
                                 ": no such task (tasks: " + names + ")");
    }
    for (exec::TaskSpec& row : *table) {
      if (row.name != name) continue;
      if (o.period_ms >= 0) row.period_ms = o.period_ms;
      if (o.offset_ms >= 0) row.offset_ms = o.offset_ms;
      if (o.budget_us >= 0) row.budget_us = o.budget_us;
      const auto& text = config.task_override_text.at(name);
      if (!text.first.empty()) row.criticality = o.criticality;
      if (!text.second.empty()) row.overload = o.overload;
    }
  }
  return exec::Status::Ok();
}

}  // namespace toponav::app
