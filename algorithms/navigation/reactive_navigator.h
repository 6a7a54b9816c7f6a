// Reactive navigation to a goal pose (thesis chapter 2): covering disks, obstacle memory, the
// potential-field controller and waypoints by imagination.
//
// Each scan: the scan is covered with disks (section 2.4) and merged into the obstacle memory
// (eq. 2.13). Each control cycle:
//  1. Waypoint (section 2.3). If the goal g is visible (eq. 2.7) and accessible (eq. 2.8) it is
//     the waypoint. Otherwise the robot imagines its motion: the controller below, driven by
//     -grad phi_{g, alpha_g, O}, is simulated over the known disks for up to k_max steps of
//     imagine_dt_s; the waypoint is the last imagined pose that is still visible and accessible
//     from c (the pose just before the first one that is not), with its imagined heading.
//     Reading chosen: "the first location that is not visible" read as the boundary of what is
//     visible, since a waypoint that cannot be seen cannot be checked.
//     Beyond the thesis: when the imagined motion stalls (a local minimum of phi, such as the
//     inside of a V-shaped obstacle, or a waypoint that does not move the robot) the imagination
//     is replaced by a wavefront: a coarse grid (escape_cell_m) around the robot on which the
//     remembered disks, grown by rho + margin, are blocked and unknown space is free; the
//     waypoint is the furthest point of the wavefront path to g that is visible and accessible.
//     This is what gets the robot out of traps the potential cannot leave.
//     Beyond the thesis, with a guide (SetGuide: a route over what the lasers have mapped, from
//     route_grid.h) and the goal out of reach: the waypoint is the furthest route point, from the
//     one nearest the robot on, that is visible and accessible; failing that, the furthest
//     visible one within guide_near_m along the route (the potential keeps the robot off the
//     disks); imagination and the wavefront take over when neither gives a waypoint.
//  2. Control (eq. 2.6 with the errata fix): alpha_nu is the bearing of -grad phi_{w, theta, O};
//       v = v_max min(1, |c - g| / slow_radius) max(0, cos(alpha_nu - alpha))
//       omega = omega_max sin(alpha_nu - alpha), or +-omega_max beyond 90 degrees (the printed
//       sin falls back to 0 when facing away, an unstable equilibrium).
//  3. Arrival (ArrivalParams): within tau_c the robot stops and turns to alpha_g.
// Accessibility (eq. 2.8, errata): every disk whose projection falls between c and p must keep a
// perpendicular clearance of at least rho + delta_p from the segment.
// All buffers are sized at construction; Step and OnScan do not allocate.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/navigation/nav_types.h"
#include "algorithms/navigation/obstacle_memory.h"
#include "algorithms/navigation/potential.h"
#include "algorithms/navigation/route_points.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct ReactiveParams {
  double v_max_mps = 0.4;
  double omega_max_radps = 1.0;
  double slow_radius_m = 0.5;  // v scales down within this distance of the goal
  PotentialParams potential;
  CoveringParams covering;
  ArrivalParams arrival;
  double delta_p_m = 0.03;        // accessibility margin beyond the robot radius (eq. 2.8)
  int imagine_steps = 50;         // k_max (table 2.2)
  double imagine_dt_s = 0.1;      // step of the imagined motion
  double memory_horizon_s = 9.0;  // K dt (table 2.2: 300 x 0.03 s)
  size_t max_disks = 4096;
  double escape_cell_m = 0.1;     // wavefront fallback grid
  double escape_window_m = 12.0;  // its side, centred on the robot
  double visited_radius_m = 0.4;  // a place counts as visited within this radius
  double stall_visits = 6.0;      // this many 1 s samples near one place: stalled
  size_t max_guide_points = 512;  // SetGuide keeps at most this many
  double guide_near_m = 0.8;      // no route point accessible: a visible one this far along at most
};

// The config keys of ReactiveParams (algorithms/param_table.h).
inline ParamRows<ReactiveParams> ReactiveParamRows() {
  static const ParamRow<ReactiveParams> kRows[] = {
      {"nav.v_max_mps", &ReactiveParams::v_max_mps, 0.01, 2.0, "m/s",
       "top speed of both controllers (capped by robot.max_speed_mps)"},
      {"nav.omega_max_radps", &ReactiveParams::omega_max_radps, 0.05, 10.0, "rad/s",
       "top turn rate of both controllers (capped by robot.max_yaw_rate_radps)"},
      {"nav.slow_radius_m", &ReactiveParams::slow_radius_m, 0.01, 10.0, "m",
       "the speed scales down within this distance of the goal"},
      {"nav.delta_p_m", &ReactiveParams::delta_p_m, 0.0, 1.0, "m",
       "accessibility margin beyond the robot radius (eq. 2.8)"},
      {"nav.imagine_steps", &ReactiveParams::imagine_steps, 1, 1000, "",
       "k_max: steps of the imagined motion (table 2.2)"},
      {"nav.memory_horizon_s", &ReactiveParams::memory_horizon_s, 0.0, 600.0, "s",
       "K dt: how long obstacles are remembered (table 2.2)"},
  };
  return kRows;
}

class ReactiveNavigator {
 public:
  explicit ReactiveNavigator(const ReactiveParams& params);

  // Odom frame; drops the guide; `any_heading`: arrival on position alone (nav_types.h).
  void SetGoal(const Pose2d& goal, bool any_heading = false);
  // A route to the goal (start to goal, same frame) whose points become waypoints; empty: none.
  void SetGuide(std::span<const Pose2d> route);
  // A new merged scan (base_link points, `breaks` = index where each laser's points start) taken
  // at `robot` (odom frame).
  void OnScan(const Pose2d& robot, std::span<const float> xs, std::span<const float> ys,
              std::span<const size_t> breaks, int64_t now_ns);
  NavCommand Step(const Pose2d& robot, int64_t now_ns);

  const Pose2d& waypoint() const { return waypoint_; }
  std::span<const Disk> obstacles() const { return memory_.disks(); }
  bool waypoint_is_goal() const { return waypoint_is_goal_; }
  bool escaping() const { return escaping_; }
  bool guided() const { return guided_; }  // the waypoint came from the guide this cycle

  // Eq. 2.7: the odom-frame point p is seen from the current scan's pose (its viewpoint).
  bool Visible(double px_m, double py_m) const;
  // Eq. 2.8: the robot can go from `robot` straight to p and stand there, against the disks.
  bool Accessible(const Pose2d& robot, double px_m, double py_m) const;

 private:
  void UpdateWaypoint(const Pose2d& robot);
  bool WavefrontWaypoint(const Pose2d& robot);
  bool GuideWaypoint(const Pose2d& robot);
  size_t NearVisibleGuidePoint(size_t nearest) const;
  void MarkBlockedCells(double x0_m, double y0_m);
  double VisitedCount(double x_m, double y_m) const;
  void Remember(const Pose2d& robot, int64_t now_ns);

  ReactiveParams params_;
  ObstacleMemory memory_;
  PolarScan polar_;
  bool has_scan_ = false;
  Pose2d scan_pose_;  // robot pose (odom) when polar_ was taken
  std::vector<Disk> scan_disks_;
  Pose2d goal_;
  bool has_goal_ = false;
  ArrivalTracker arrival_;
  Pose2d waypoint_;
  bool waypoint_is_goal_ = false;
  bool escaping_ = false;
  RoutePoints guide_;
  bool guided_ = false;
  static constexpr size_t kVisited = 256;
  std::array<Pose2d, kVisited> visited_{};
  size_t visited_count_ = 0;
  size_t visited_head_ = 0;
  int64_t last_visit_ns_ = 0;
  // Wavefront fallback state, sized at construction.
  int wave_n_ = 0;
  std::vector<uint8_t> wave_blocked_;
  std::vector<float> wave_cost_;
  std::vector<std::pair<float, int32_t>> wave_heap_;
};

// Eq. 2.6 with the errata fix for one unicycle step towards bearing alpha_nu.
NavCommand PotentialControl(double alpha_rad, double alpha_nu_rad, double dist_to_goal_m,
                            const ReactiveParams& params);

}  // namespace toponav::algorithms
