// The ROS 1 messages `bench ekf` reads from a bag, decoded by the linked message headers
// (nav_msgs, sensor_msgs, tf2_msgs; compiled as C++17 like the bridge's, ros_decode.cc) into
// plain fields. Each returns false when the bytes do not hold the message (bad input).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace toponav::app::bench {

struct OdometryFields {
  double t_s = 0.0;
  std::string child_frame;
  double v_mps = 0.0;  // twist.linear.x, in the child frame
};

struct ImuFields {
  double t_s = 0.0;
  std::string frame;
  std::array<double, 4> orientation_xyzw{};
  std::array<double, 9> orientation_cov{};  // row-major; element 0 is -1 when not given
  std::array<double, 3> rate_radps{};
};

struct TransformFields {
  std::string parent, child;
  std::array<double, 4> rotation_xyzw{};
};

bool DecodeOdometry(const std::vector<uint8_t>& data, OdometryFields* out);
bool DecodeImu(const std::vector<uint8_t>& data, ImuFields* out);
bool DecodeTransforms(const std::vector<uint8_t>& data, std::vector<TransformFields>* out);

}  // namespace toponav::app::bench
