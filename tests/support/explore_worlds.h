// Worlds, scans and a teleporting robot for the exploration tests (tests/algorithms/exploration/).
#pragma once

#include <cmath>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/exploration/vantage_explorer.h"
#include "algorithms/geometry/occupancy_grid.h"

namespace toponav::algorithms::explore_test {

inline constexpr double kDeg = M_PI / 180.0;

// A point at range r along bearing a (robot frame).
inline void Add(LaserBubble* b, double r, double a) {
  b->AddPoint(r * std::cos(a), r * std::sin(a));
}

// The scan a 360-beam laser sees from `pose` in `world` (robot frame, returns only).
inline void Scan(const OccupancyGrid& world, const Pose2d& pose, std::vector<float>* xs,
                 std::vector<float>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = i * M_PI / 360.0;
    const double r = world.CastRay(pose.x_m, pose.y_m, pose.yaw_rad + a, 5.6);
    if (r >= 5.6) continue;
    xs->push_back(static_cast<float>(r * std::cos(a)));
    ys->push_back(static_cast<float>(r * std::sin(a)));
  }
}

// Two 6 m x 4 m rooms joined by a 1 m door in the wall at x = 6.
inline OccupancyGrid TwoRooms() {
  OccupancyGrid g(260, 100, 0.05, -0.5, -0.5);
  for (double x = -0.4; x <= 12.4; x += 0.05) {
    g.FillDisk(x, -0.2, 0.1);
    g.FillDisk(x, 4.2, 0.1);
  }
  for (double y = -0.2; y <= 4.2; y += 0.05) {
    g.FillDisk(-0.2, y, 0.1);
    g.FillDisk(12.2, y, 0.1);
    if (y < 1.5 || y > 2.5) g.FillDisk(6.0, y, 0.1);
  }
  return g;
}

// A 14 m corridor (y 0..1.6) with three 4 m x 3 m rooms above it, each behind a 1 m door.
inline OccupancyGrid CorridorWithRooms() {
  OccupancyGrid g(300, 120, 0.05, -0.5, -0.5);
  auto wall_x = [&](double x0, double x1, double y) {
    for (double x = x0; x <= x1; x += 0.05) g.FillDisk(x, y, 0.1);
  };
  auto wall_y = [&](double x, double y0, double y1) {
    for (double y = y0; y <= y1; y += 0.05) g.FillDisk(x, y, 0.1);
  };
  wall_x(-0.2, 14.2, -0.2);
  wall_x(-0.2, 14.2, 4.8);
  wall_y(-0.2, -0.2, 4.8);
  wall_y(14.2, -0.2, 4.8);
  // The corridor's wall with a door at x in [1.5 + 4.5 r, 2.5 + 4.5 r], and the rooms' walls.
  wall_x(-0.2, 1.5, 1.6);
  wall_x(2.5, 6.0, 1.6);
  wall_x(7.0, 10.5, 1.6);
  wall_x(11.5, 14.2, 1.6);
  wall_y(4.75, 1.6, 4.8);
  wall_y(9.25, 1.6, 4.8);
  return g;
}

// Drives a VantageExplorer on `world` with a robot that reaches every goal at once, until it
// ends; returns the base points. `blind_moves` counts moves whose goal is behind a wall as seen
// from where the robot decided (a move must follow a direction of the bubble it stands in).
inline std::vector<Pose2d> ExploreByTeleport(const OccupancyGrid& world, Pose2d robot,
                                             VantageExplorer* ex, int max_steps,
                                             int* blind_moves = nullptr) {
  std::vector<float> xs, ys;
  double t = 0.0;
  bool nav_ended = false;
  for (int step = 0; step < max_steps && ex->state() != ExploreState::kFinished; ++step) {
    t += 0.2;
    Scan(world, robot, &xs, &ys);
    ExploreInput in;
    in.pose = robot;
    in.xs = xs;
    in.ys = ys;
    in.scan_new = true;
    in.now_s = t;
    in.nav_ended = nav_ended;
    const ExploreOutput out = ex->Step(in);
    nav_ended = false;
    if (out.publish && out.has_goal && ex->state() == ExploreState::kMoving && blind_moves) {
      const double d = std::hypot(out.goal.x_m - robot.x_m, out.goal.y_m - robot.y_m);
      const double a = std::atan2(out.goal.y_m - robot.y_m, out.goal.x_m - robot.x_m);
      if (world.CastRay(robot.x_m, robot.y_m, a, d) < d - 0.1) ++*blind_moves;
    }
    if (out.publish && out.has_goal) {
      // A straight-line navigator: to the goal, or until the robot's disk would touch a wall.
      const double dx = out.goal.x_m - robot.x_m, dy = out.goal.y_m - robot.y_m;
      const double d = std::hypot(dx, dy), x0 = robot.x_m, y0 = robot.y_m;
      for (double s = 0.05; s <= d; s += 0.05) {
        const double x = x0 + dx * s / d, y = y0 + dy * s / d;
        if (world.DiskOverlaps(x, y, 0.2)) break;
        robot.x_m = x;
        robot.y_m = y;
      }
      nav_ended = true;
      t += 1.0;
    }
  }
  return ex->bases();
}

}  // namespace toponav::algorithms::explore_test
