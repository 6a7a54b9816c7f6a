// `toponav bench ekf --bag B.bag`: the pose EKF (algorithms/localization/pose_ekf.h) on a real ROS
// 1 bag. The odometry (nav_msgs/Odometry) and IMU (sensor_msgs/Imu) topics are found by message
// type. Each IMU message predicts with the latest odometry speed and the IMU's yaw rate (the
// Kobuki's wheels + gyro arrangement); the odometry's own heading is not used. Prints the final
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
};

int BenchEkf(const BenchEkfArgs& args, nlohmann::json* out);

}  // namespace toponav::app::bench
