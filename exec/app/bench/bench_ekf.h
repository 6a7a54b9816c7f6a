// `toponav bench ekf --bag B.bag`: the pose EKF (algorithms/localization/pose_ekf.h) on a real ROS
// 1 bag. The odometry (nav_msgs/Odometry) and IMU (sensor_msgs/Imu) topics are found by message
// type. The IMU is read in the base frame through its mounting (the bag's tf, else
// --imu-mount-rpy, else level). Each IMU message predicts with the latest odometry speed and the
// IMU's yaw rate (the Kobuki's wheels + gyro arrangement) and fuses its absolute heading; the
// odometry's own heading is not used. Prints the final
// pose, the number of steps and the CPU time per step; with --expect X Y the distance to a
// reference end position (robot_localization's, for the shared bag).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/localization/pose_ekf.h"

namespace toponav::app::bench {

struct BenchEkfArgs {
  std::string bag;
  std::vector<double> expect;  // x, y (optional)
  // Consecutive gated absolute headings before the filter re-acquires (0: never).
  int reacquire_after = 25;
  // Process noise and gate: the config's localization.ekf_* keys (--config), else the defaults.
  algorithms::PoseEkfParams ekf;
  // The IMU's mounting: its frame's rotation in the base frame, roll pitch yaw (rad), e.g. from a
  // URDF or a static_transform_publisher (which takes them as yaw pitch roll). Empty: the bag's
  // tf2_msgs/TFMessage from the odometry's child frame to the IMU's frame, else the identity.
  std::vector<double> imu_mount_rpy_rad;
  // Optional: one CSV row per step (time, inputs, estimate, whether the heading was fused), for
  // PlotJuggler or a spreadsheet.
  std::string trace_csv;
};

int BenchEkf(const BenchEkfArgs& args, nlohmann::json* out);

}  // namespace toponav::app::bench
