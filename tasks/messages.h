// The channel message types of the robot stack: fixed-size, hashed field by field.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "exec/hash.h"

namespace toponav::tasks {

// base_rx -> safety, monitor: the base's discrete state and link health.
struct BaseStateMsg {
  uint8_t bumper = 0;
  uint8_t wheel_drop = 0;
  uint8_t cliff = 0;
  uint8_t buttons = 0;
  uint8_t charger = 0;
  double battery_v = 0.0;
  uint64_t frames_ok = 0;
  uint64_t checksum_errors = 0;
  bool connected = false;

  bool hazard() const { return bumper != 0 || wheel_drop != 0 || cliff != 0; }
  void HashInto(exec::Hasher& h) const {
    h.Add(bumper);
    h.Add(wheel_drop);
    h.Add(cliff);
    h.Add(buttons);
    h.Add(charger);
    h.Add(battery_v);
    h.Add(frames_ok);
    h.Add(checksum_errors);
    h.Add(connected);
  }
};

// base_rx -> everyone: wheel (+ gyro) odometry in the odom frame.
struct OdometryMsg {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double v_mps = 0.0;
  double omega_radps = 0.0;

  void HashInto(exec::Hasher& h) const {
    h.Add(x_m);
    h.Add(y_m);
    h.Add(yaw_rad);
    h.Add(v_mps);
    h.Add(omega_radps);
  }
};

// controller -> safety ("cmd_vel") and safety -> base_tx ("safe_cmd").
struct VelocityMsg {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  uint8_t stop_reason = 0;  // algorithms::StopReason on safe_cmd, 0 on cmd_vel

  void HashInto(exec::Hasher& h) const {
    h.Add(v_mps);
    h.Add(omega_radps);
    h.Add(stop_reason);
  }
};

// monitor -> telemetry: slow health summary.
struct HealthMsg {
  double battery_percent = 0.0;
  uint64_t base_frames_ok = 0;
  uint64_t base_checksum_errors = 0;
  double distance_m = 0.0;
  bool low_battery = false;

  void HashInto(exec::Hasher& h) const {
    h.Add(battery_percent);
    h.Add(base_frames_ok);
    h.Add(base_checksum_errors);
    h.Add(distance_m);
    h.Add(low_battery);
  }
};

// laser -> safety, mapping, telemetry: the merged 360 degree scan in base_link at `stamp`.
struct ScanMsg {
  static constexpr size_t kMaxPoints = 2 * 682 + 16;
  uint32_t count = 0;
  uint32_t front_count = 0;  // points [0, front_count) are the front laser's, the rest the rear's
  uint64_t front_scans = 0;  // scans received so far from each laser
  uint64_t rear_scans = 0;
  bool front_fresh = false;  // this merge used a scan received within the last 0.3 s
  bool rear_fresh = false;
  std::array<float, kMaxPoints> x_m{};
  std::array<float, kMaxPoints> y_m{};

  void HashInto(exec::Hasher& h) const {
    h.Add(count);
    h.Add(front_count);
    h.Add(front_scans);
    h.Add(rear_scans);
    h.Add(front_fresh);
    h.Add(rear_fresh);
    h.AddBytes(x_m.data(), sizeof(float) * count);
    h.AddBytes(y_m.data(), sizeof(float) * count);
  }
};

inline constexpr const char* kChannelScan = "scan";

// camera -> appearance (localization, place detection): the latest unwrapped panorama.
struct PanoramaMsg {
  static constexpr int kWidth = 640;
  static constexpr int kHeight = 142;
  uint32_t device_seq = 0;
  uint64_t frames = 0;
  std::array<uint8_t, static_cast<size_t>(kWidth) * kHeight> gray{};

  void HashInto(exec::Hasher& h) const {
    h.Add(device_seq);
    h.Add(frames);
    h.Add(gray);
  }
};

inline constexpr const char* kChannelPanorama = "panorama";

// laser_loc / camera_loc -> ekf: a pose measurement in the map frame, valid in the frame it is
// published (the fix is computed from data of that frame).
struct PoseFixMsg {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  std::array<double, 9> covariance{};  // row-major 3x3 over (x, y, yaw)
  uint32_t node = 0;                   // the reference node used
  uint32_t quality = 0;                // matched disks (laser) or candidates (camera)

  void HashInto(exec::Hasher& h) const {
    h.Add(x_m);
    h.Add(y_m);
    h.Add(yaw_rad);
    h.Add(covariance);
    h.Add(node);
    h.Add(quality);
  }
};

// global_loc -> ekf: where on the map the robot started, when no start pose was given
// (algorithms/localization/global_start.h). `state` is algorithms::GlobalStartState's value;
// `attempts` counts the searches made, `final` says the task gave up (ambiguous or not found).
struct GlobalStartMsg {
  uint8_t state = 0;
  bool final = false;
  uint32_t attempts = 0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  std::array<double, 9> covariance{};  // row-major 3x3 over (x, y, yaw)
  int32_t best_node = -1;
  double best_score = 0.0;
  double runner_up_x_m = 0.0, runner_up_y_m = 0.0, runner_up_yaw_rad = 0.0;
  int32_t runner_up_node = -1;
  double runner_up_score = 0.0;
  int32_t candidates = 0, accepted = 0;

  void HashInto(exec::Hasher& h) const {
    h.Add(state);
    h.Add(final);
    h.Add(attempts);
    h.Add(x_m);
    h.Add(y_m);
    h.Add(yaw_rad);
    h.Add(covariance);
    h.Add(best_node);
    h.Add(best_score);
    h.Add(runner_up_x_m);
    h.Add(runner_up_y_m);
    h.Add(runner_up_yaw_rad);
    h.Add(runner_up_node);
    h.Add(runner_up_score);
    h.Add(candidates);
    h.Add(accepted);
  }
};
inline constexpr const char* kChannelGlobalStart = "global_start";

// ekf -> everyone: the robot's pose in the map frame.
struct MapPoseMsg {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double var_x = 0.0, var_y = 0.0, var_yaw = 0.0;
  uint64_t fused = 0;     // measurements fused so far
  uint64_t gated = 0;     // rejected by the Mahalanobis gate
  uint64_t invalid = 0;   // refused as NaN or with an absurd covariance
  bool degraded = false;  // no measurement fused for 5 s: odometry only
  // Times the filter was started afresh: a global start, an operator's pose, a re-acquisition
  // (pose_ekf.h). Before the first, nothing is published.
  uint64_t restarts = 0;

  void HashInto(exec::Hasher& h) const {
    h.Add(x_m);
    h.Add(y_m);
    h.Add(yaw_rad);
    h.Add(var_x);
    h.Add(var_y);
    h.Add(var_yaw);
    h.Add(fused);
    h.Add(gated);
    h.Add(invalid);
    h.Add(degraded);
    h.Add(restarts);
  }
};

// planner -> nav: a goal sequence (map frame) along a route on the topological map.
struct RouteMsg {
  static constexpr size_t kMaxGoals = 64;
  uint32_t id = 0;     // a new id replaces the sequence nav is driving
  uint32_t count = 0;  // 0: no route
  std::array<double, kMaxGoals> x_m{}, y_m{}, yaw_rad{};

  void HashInto(exec::Hasher& h) const {
    h.Add(id);
    h.Add(count);
    h.Add(x_m);
    h.Add(y_m);
    h.Add(yaw_rad);
  }
};
inline constexpr const char* kChannelRoute = "route";

// operator -> planner, ekf: the latest commands from outside (a goal, an initial pose), each with
// the count of its kind accepted so far (0: none yet), map frame.
struct OperatorMsg {
  uint64_t goals = 0;  // goals accepted so far; a new count is a new goal
  double goal_x_m = 0.0, goal_y_m = 0.0, goal_yaw_rad = 0.0;
  uint64_t poses = 0;  // initial poses accepted so far
  double pose_x_m = 0.0, pose_y_m = 0.0, pose_yaw_rad = 0.0;
  double pose_var_x = 0.0, pose_var_y = 0.0, pose_var_yaw = 0.0;
  uint64_t velocities = 0;  // velocities accepted so far (teleoperation)
  double cmd_v_mps = 0.0, cmd_omega_radps = 0.0;
  int64_t velocity_at_ns = 0;  // when the last velocity was taken (frame time)
  uint64_t refused = 0;        // commands refused: not finite, out of range, a negative variance
  uint64_t bad_frames = 0;     // frames refused by the decoder (CRC, version, kind)

  void HashInto(exec::Hasher& h) const {
    h.Add(goals);
    h.Add(goal_x_m);
    h.Add(goal_y_m);
    h.Add(goal_yaw_rad);
    h.Add(poses);
    h.Add(pose_x_m);
    h.Add(pose_y_m);
    h.Add(pose_yaw_rad);
    h.Add(pose_var_x);
    h.Add(pose_var_y);
    h.Add(pose_var_yaw);
    h.Add(velocities);
    h.Add(cmd_v_mps);
    h.Add(cmd_omega_radps);
    h.Add(velocity_at_ns);
    h.Add(refused);
    h.Add(bad_frames);
  }
};
inline constexpr const char* kChannelOperator = "operator";

inline constexpr const char* kChannelLaserFix = "laser_fix";
inline constexpr const char* kChannelCameraFix = "camera_fix";
inline constexpr const char* kChannelMapPose = "map_pose";
inline constexpr const char* kChannelBaseState = "base_state";
inline constexpr const char* kChannelOdom = "odom";
inline constexpr const char* kChannelCmdVel = "cmd_vel";
inline constexpr const char* kChannelSafeCmd = "safe_cmd";
inline constexpr const char* kChannelHealth = "health";

}  // namespace toponav::tasks
