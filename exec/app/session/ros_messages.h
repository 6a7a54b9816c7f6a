// Standard ROS 1 messages for the log's telemetry topics (/odom, /cmd_vel, /tf), serialized by
// the message headers Debian ships. ros_messages.cc is compiled as C++17 (ROS 1 headers do not
// build as C++20); this header is plain C++.
#pragma once

#include <cstdint>
#include <vector>

#include "exec/log/bag_writer.h"

namespace toponav::app {

struct PlanarState {
  int64_t time_ns = 0;  // bag time
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

const exec::log::RosMessageType& OdometryType();
const exec::log::RosMessageType& TwistType();
const exec::log::RosMessageType& TfType();

// nav_msgs/Odometry in frame "odom", child "base_link".
void SerializeOdometry(const PlanarState& s, std::vector<uint8_t>* out);
// geometry_msgs/Twist.
void SerializeTwist(double v_mps, double omega_radps, std::vector<uint8_t>* out);
// tf2_msgs/TFMessage with the single transform odom -> base_link.
void SerializeTf(const PlanarState& s, std::vector<uint8_t>* out);

}  // namespace toponav::app
