#include "exec/app/stack/robot_stack.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "exec/time.h"
#include "tasks/localization/ekf_task.h"

namespace toponav::app {

size_t RobotStack::waypoints_reached() const {
  if (nav_ != nullptr) return nav_->arrived();
  return drive_ == nullptr ? 0 : drive_->waypoints_reached();
}

StackShape RobotStack::ResolveShape(const Config& config, size_t goals) const {
  // Localization needs the lasers and a reference map: in simulation a scenario with goals gives
  // one; on the robot there is no map source yet, so it stays off there (said once).
  const bool have_map = map_ != nullptr && !map_->empty();
  StackShape shape = ShapeFor(config, goals, have_map,
                              has_route_ || (operator_requested_ && have_map), explore_requested_);
  shape.operator_in = operator_requested_;
  shape.global_start = global_start_requested_ && shape.localization;
  if (shape.keyframes) {
    spdlog::info(
        "{}: no map: localization.keyframes, laser_loc makes its nodes from the scans, every "
        "{} m; driving on the map pose (the odom frame at the start){}",
        config.source, config.localization.keyframe_spacing_m,
        shape.camera ? "; camera localization needs a map's appearance: off" : "");
    shape.map_appearance = false;
  } else if (shape.localization && shape.camera) {
    // Camera localization needs the nodes' appearance (a map explored without the camera has
    // none): the EKF then fuses the laser alone.
    const algorithms::Dfc none{};
    shape.map_appearance = false;
    for (const algorithms::ReferenceNode& n : *map_) {
      if (n.dfc.coeff != none.coeff) shape.map_appearance = true;
    }
    if (!shape.map_appearance) {
      spdlog::warn("the map's nodes have no appearance: camera localization is off");
    }
  }
  if (explore_requested_ && !shape.explore) {
    spdlog::warn("{}: exploring needs the lasers and a navigation controller: not exploring",
                 config.source);
  }
  if (config.localization.enabled && !shape.localization && !shape.explore &&
      IsController(shape.drive)) {
    // Exploring builds the map instead; otherwise the goals are driven on odometry.
    spdlog::warn(
        "{}: localization.enabled, but {}: localization is off, driving on odometry", config.source,
        shape.lasers ? "there is no map (--map M, saved by --mission explore --save-map M; "
                       "or localization.keyframes: true)"
                     : "the lasers are disabled");
  }
  if (shape.drive == DriveKind::kHold) {
    spdlog::info(
        "no mission: holding the base still (zero commands, safety active); give goals, a route "
        "or --mission explore, or set nav.controller: scripted in {} for the scripted drive",
        config.source);
  }
  if (has_route_ && !shape.route) {
    spdlog::warn("{}: a route needs localization and a navigation controller: not routing",
                 config.source);
  }
  return shape;
}

void RobotStack::OpenDrivers(const Config& config, const StackShape& shape,
                             const DevicePorts& ports, TaskParts* parts) {
  const int frame_ms = config.executive.frame_ms;
  base_ = std::make_unique<hal::kobuki::KobukiBase>(
      ports.base, exec::FramesIn(exec::Milliseconds(100), frame_ms));
  parts->base = base_.get();
  if (shape.lasers) {
    // Polled every frame: the handshake restarts after 1 s without a reply.
    const int polls_per_s = exec::FramesIn(exec::Seconds(1.0), frame_ms);
    const RobotConfig& rc = config.robot;
    front_ =
        std::make_unique<hal::urg::UrgLaser>(ports.laser_front, polls_per_s, rc.laser_front_x_m,
                                             rc.laser_front_y_m, rc.laser_front_yaw_rad);
    rear_ = std::make_unique<hal::urg::UrgLaser>(ports.laser_rear, polls_per_s, rc.laser_rear_x_m,
                                                 rc.laser_rear_y_m, rc.laser_rear_yaw_rad);
    parts->laser_front = front_.get();
    parts->laser_rear = rear_.get();
  }
  if (shape.camera) {
    camera_ = std::make_unique<hal::camera::StreamCamera>(ports.camera);
    parts->camera = camera_.get();
  }
}

// The route planner over the map's nodes (and, with its edges, its hierarchy's route table).
void RobotStack::BuildPlanner(const Config& config) {
  std::vector<algorithms::Pose2d> nodes;
  for (const algorithms::ReferenceNode& n : *map_) nodes.push_back(n.pose);
  planner_ = route_edges_.empty() ? std::make_unique<algorithms::RoutePlanner>(nodes, 0.3)
                                  : std::make_unique<algorithms::RoutePlanner>(
                                        nodes, route_edges_, config.explore.tau_max_m);
  if (!route_edges_.empty()) {
    // A leg from a node is clear when no return of the node's scan lies within the robot's
    // radius (plus 5 cm) of the straight way.
    const algorithms::ReferenceMap* map = map_;
    const double clear_m = config.robot.radius_m + 0.05;
    planner_->SetLegCheck([map, clear_m](int32_t node, double x_m, double y_m) {
      const algorithms::ReferenceNode& n = (*map)[static_cast<size_t>(node)];
      const algorithms::Pose2d p = algorithms::Between(n.pose, {x_m, y_m, 0.0});
      const double len2 = p.x_m * p.x_m + p.y_m * p.y_m;
      for (size_t i = 0; i < n.xs.size(); ++i) {
        const double t =
            len2 > 0 ? std::clamp((n.xs[i] * p.x_m + n.ys[i] * p.y_m) / len2, 0.0, 1.0) : 0.0;
        if (std::hypot(n.xs[i] - t * p.x_m, n.ys[i] - t * p.y_m) < clear_m) return false;
      }
      return true;
    });
  }
  if (!route_edges_.empty() && route_places_.size() == nodes.size()) {
    route_table_ =
        std::make_unique<algorithms::HierarchicalRouteTable>(nodes, route_edges_, route_places_);
    if (route_table_->ok()) {
      planner_->SetRouteTable(route_table_.get());
    } else {
      spdlog::warn("routing with a flat Dijkstra: the map's hierarchy has no route table ({})",
                   route_table_->why());
    }
  }
}

exec::Status RobotStack::Build(const Config& config, const DevicePorts& ports,
                               const std::vector<algorithms::Pose2d>& waypoints,
                               exec::Executive* executive) {
  const StackShape shape = ResolveShape(config, waypoints.size());
  if (shape.camera && ports.camera == nullptr) {
    return exec::Status::Error("the camera is enabled but no camera stream was given");
  }
  if (shape.operator_in && ports.operator_in == nullptr) {
    return exec::Status::Error("operator input was asked for but no operator stream was given");
  }
  if (shape.lasers && (ports.laser_front == nullptr || ports.laser_rear == nullptr)) {
    return exec::Status::Error("lasers are enabled but no laser port was given");
  }
  const std::vector<const TaskRow*> rows = PresentRows(shape);
  std::vector<exec::TaskSpec> table = TaskTableFor(shape);
  if (shape.operator_in) {
    // A goal from RViz is routed at the planner's next release: 5 Hz instead of 1 Hz (before the
    // config's overrides, which still have the last word).
    for (exec::TaskSpec& row : table) {
      if (row.name == "planner") row.period_ms = kOperatorPlannerPeriod_ms;
    }
  }
  if (exec::Status s = ApplyTaskOverrides(config, &table); !s.ok()) return s;

  TaskParts parts;
  parts.config = &config;
  parts.shape = shape;
  parts.goals = &waypoints;
  parts.operator_port = ports.operator_in;
  OpenDrivers(config, shape, ports, &parts);
  if (shape.localization) {
    parts.map = map_;
    parts.map_start = map_start_;
  }
  if (shape.route) {
    BuildPlanner(config);
    parts.planner = planner_.get();
    parts.route_tour = route_tour_;
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    std::unique_ptr<exec::Task> task = rows[i]->make(table[i], &parts);
    executive->AddTask(table[i], task.get());
    tasks_.push_back(std::move(task));
  }
  nav_ = parts.nav;
  explore_ = parts.explore;
  planner_task_ = parts.planner_task;
  global_loc_ = parts.global_loc;
  laser_loc_ = parts.laser_loc;
  ekf_ = parts.ekf;
  drive_ = parts.scripted;
  return exec::Status::Ok();
}

bool RobotStack::localized() const { return ekf_ != nullptr && ekf_->started(); }

}  // namespace toponav::app
