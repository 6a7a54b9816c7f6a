// The composition of the robot stack: the Kobuki driver over a base byte stream and the task
// table. The same stack runs on the robot, in simulation and in replay; only the stream and the
// environment differ (exec/app/session/ picks them).
#pragma once

#include <memory>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/topomap/route_table.h"
#include "exec/app/config/config.h"
#include "exec/app/stack/task_params.h"
#include "exec/app/stack/task_table.h"
#include "exec/byte_stream.h"
#include "exec/executive.h"
#include "hal/camera/frame_codec.h"
#include "hal/kobuki/kobuki_base.h"
#include "hal/urg/urg_laser.h"
#include "tasks/drive/scripted_drive_task.h"
#include "tasks/explore/explore_task.h"
#include "tasks/localization/global_loc_task.h"
#include "tasks/localization/laser_loc_task.h"
#include "tasks/nav/nav_task.h"
#include "tasks/nav/planner_task.h"

namespace toponav::app {

// The device streams the stack drives; lasers may be null when config.devices.lasers_enabled
// is false.
struct DevicePorts {
  exec::ByteStream* base = nullptr;
  exec::ByteStream* laser_front = nullptr;
  exec::ByteStream* laser_rear = nullptr;
  exec::ByteStream* camera = nullptr;       // null when config.devices.camera.enabled is false
  exec::ByteStream* operator_in = nullptr;  // commands from outside (the ROS bridge); may be null
};

class RobotStack {
 public:
  // The planner row's period when goals come from outside (SetOperatorInput).
  static constexpr int kOperatorPlannerPeriod_ms = 200;
  // Builds the drivers and the tasks of the present rows of the task table (task_table.h) and
  // adds them to `executive` in table order (with the config's overrides). `waypoints` (odom frame)
  // drive the scripted drive. Fails on an unknown task name in the config.
  exec::Status Build(const Config& config, const DevicePorts& ports,
                     const std::vector<algorithms::Pose2d>& waypoints, exec::Executive* executive);
  // The reference map and the start pose in the map frame for localization.enabled (set before
  // Build; the map must outlive the stack).
  void SetLocalization(const algorithms::ReferenceMap* map, const algorithms::Pose2d& start) {
    map_ = map;
    map_start_ = start;
  }
  // No start pose given: the global_loc row finds it on the map (needs localization and a map;
  // set before Build).
  void SetGlobalStart(bool on) { global_start_requested_ = on; }
  // Route to `goal` (map frame) over the reference map's nodes instead of driving the given
  // goals (needs localization; set before Build).
  void SetRoute(const algorithms::Pose2d& goal) { SetRoute(std::vector<algorithms::Pose2d>{goal}); }
  // A tour: each goal routed in turn, from where the robot is when the last route ended.
  void SetRoute(std::vector<algorithms::Pose2d> tour) {
    route_tour_ = std::move(tour);
    has_route_ = !route_tour_.empty();
  }
  // Route over these edges of the reference map (node index pairs: a map the robot explored)
  // instead of joining nearby nodes (a map without edges); set before Build.
  void SetRouteEdges(std::vector<std::pair<int32_t, int32_t>> edges) {
    route_edges_ = std::move(edges);
  }
  // The learned place of every reference node (a saved map's): the planner then routes through
  // the map's hierarchy (algorithms/topomap/route_table.h) instead of a flat Dijkstra; set
  // before Build, with SetRouteEdges.
  void SetRoutePlaces(std::vector<int32_t> place_of) { route_places_ = std::move(place_of); }
  // Explore from nothing (thesis chapter 3) instead of driving goals: the explore row hands nav
  // its goals (set before Build; needs the lasers and a controller).
  void SetExplore(bool explore) { explore_requested_ = explore; }
  // Commands from outside (DevicePorts::operator_in): goals routed over the map (a map run waits
  // for them when it has no tour) and initial poses for the EKF (set before Build).
  void SetOperatorInput(bool on) { operator_requested_ = on; }
  hal::kobuki::KobukiBase* base() { return base_.get(); }
  const hal::kobuki::KobukiBase* base() const { return base_.get(); }
  // The lasers (null without lasers).
  const hal::urg::UrgLaser* laser_front() const { return front_.get(); }
  const hal::urg::UrgLaser* laser_rear() const { return rear_.get(); }
  size_t waypoints_reached() const;
  // The navigation task when the drive row runs a controller, else null.
  const tasks::NavTask* nav() const { return nav_; }
  // The exploration task on an explore mission, else null.
  const tasks::ExploreTask* explore() const { return explore_; }
  tasks::ExploreTask* mutable_explore() { return explore_; }
  // The planner on a routed run, else null.
  const tasks::PlannerTask* planner() const { return planner_task_; }
  // The route planner the planner task uses, and the hierarchy's route table (null: flat).
  const algorithms::RoutePlanner* route_planner() const { return planner_.get(); }
  const algorithms::HierarchicalRouteTable* route_table() const { return route_table_.get(); }
  // The global start on a map run without a start pose, else null.
  const tasks::GlobalLocTask* global_loc() const { return global_loc_; }
  const tasks::LaserLocTask* laser_loc() const { return laser_loc_; }
  // Localization has a pose (the EKF started: from the start pose, the global start or an
  // operator's initial pose); false without localization.
  bool localized() const;

 private:
  std::unique_ptr<hal::kobuki::KobukiBase> base_;
  std::unique_ptr<hal::urg::UrgLaser> front_;
  std::unique_ptr<hal::urg::UrgLaser> rear_;
  std::unique_ptr<hal::camera::StreamCamera> camera_;
  std::vector<std::unique_ptr<exec::Task>> tasks_;
  const tasks::ScriptedDriveTask* drive_ = nullptr;
  const tasks::NavTask* nav_ = nullptr;
  tasks::ExploreTask* explore_ = nullptr;
  const tasks::PlannerTask* planner_task_ = nullptr;
  bool explore_requested_ = false;
  bool operator_requested_ = false;
  bool global_start_requested_ = false;
  const tasks::GlobalLocTask* global_loc_ = nullptr;
  const tasks::LaserLocTask* laser_loc_ = nullptr;
  const tasks::EkfTask* ekf_ = nullptr;
  const algorithms::ReferenceMap* map_ = nullptr;
  algorithms::Pose2d map_start_;
  bool has_route_ = false;
  std::vector<algorithms::Pose2d> route_tour_;
  std::vector<std::pair<int32_t, int32_t>> route_edges_;
  std::unique_ptr<algorithms::RoutePlanner> planner_;
  std::vector<int32_t> route_places_;
  std::unique_ptr<algorithms::HierarchicalRouteTable> route_table_;

  // app::ShapeFor for this stack's map and route, warning about what the config asked for but
  // will not get.
  StackShape ResolveShape(const Config& config, size_t goals) const;
  // The device drivers over `ports`, for the rows of `shape`.
  void OpenDrivers(const Config& config, const StackShape& shape, const DevicePorts& ports,
                   TaskParts* parts);
  void BuildPlanner(const Config& config);
};

}  // namespace toponav::app
