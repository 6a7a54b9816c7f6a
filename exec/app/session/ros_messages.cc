// Compiled as C++17: see ros_messages.h.
#include "exec/app/session/ros_messages.h"

#include <cmath>
#include <limits>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

namespace toponav::app {
namespace {

template <class M>
const exec::log::RosMessageType& TypeOf() {
  static const exec::log::RosMessageType type = {ros::message_traits::DataType<M>::value(),
                                                 ros::message_traits::MD5Sum<M>::value(),
                                                 ros::message_traits::Definition<M>::value()};
  return type;
}

template <class M>
void Serialize(const M& msg, std::vector<uint8_t>* out) {
  const uint32_t len = ros::serialization::serializationLength(msg);
  out->resize(len);
  ros::serialization::OStream stream(out->data(), len);
  ros::serialization::serialize(stream, msg);
}

ros::Time Stamp(int64_t ns) {
  return ros::Time(static_cast<uint32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000));
}

geometry_msgs::Quaternion Yaw(double yaw) {
  geometry_msgs::Quaternion q;
  // A goal of any heading (NaN: an exploration's goals) is drawn facing +x: RViz refuses a NaN
  // quaternion, and the Path display goes to Error on it.
  if (!std::isfinite(yaw)) yaw = 0.0;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

}  // namespace

const exec::log::RosMessageType& OdometryType() { return TypeOf<nav_msgs::Odometry>(); }
const exec::log::RosMessageType& TwistType() { return TypeOf<geometry_msgs::Twist>(); }
const exec::log::RosMessageType& TfType() { return TypeOf<tf2_msgs::TFMessage>(); }
const exec::log::RosMessageType& LaserScanType() { return TypeOf<sensor_msgs::LaserScan>(); }
const exec::log::RosMessageType& PoseWithCovarianceType() {
  return TypeOf<geometry_msgs::PoseWithCovarianceStamped>();
}
const exec::log::RosMessageType& ImuType() { return TypeOf<sensor_msgs::Imu>(); }
const exec::log::RosMessageType& PathType() { return TypeOf<nav_msgs::Path>(); }
const exec::log::RosMessageType& OccupancyGridType() { return TypeOf<nav_msgs::OccupancyGrid>(); }

void SerializeOdometry(const PlanarState& s, std::vector<uint8_t>* out) {
  nav_msgs::Odometry m;
  m.header.stamp = Stamp(s.time_ns);
  m.header.frame_id = "odom";
  m.child_frame_id = "base_link";
  m.pose.pose.position.x = s.x_m;
  m.pose.pose.position.y = s.y_m;
  m.pose.pose.orientation = Yaw(s.yaw_rad);
  m.twist.twist.linear.x = s.v_mps;
  m.twist.twist.angular.z = s.omega_radps;
  Serialize(m, out);
}

void SerializeTwist(double v_mps, double omega_radps, std::vector<uint8_t>* out) {
  geometry_msgs::Twist m;
  m.linear.x = v_mps;
  m.angular.z = omega_radps;
  Serialize(m, out);
}

namespace {

// tf2_msgs/TFMessage with one transform parent -> child at the planar pose `s`.
void SerializeTransform(const PlanarState& s, const char* parent, const char* child,
                        std::vector<uint8_t>* out) {
  tf2_msgs::TFMessage m;
  geometry_msgs::TransformStamped t;
  t.header.stamp = Stamp(s.time_ns);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = s.x_m;
  t.transform.translation.y = s.y_m;
  t.transform.rotation = Yaw(s.yaw_rad);
  m.transforms.push_back(t);
  Serialize(m, out);
}

}  // namespace

void SerializeImu(const ImuReading& r, std::vector<uint8_t>* out) {
  sensor_msgs::Imu m;
  m.header.stamp = Stamp(r.time_ns);
  m.header.frame_id = r.frame;
  m.orientation.x = r.orientation_xyzw[0];
  m.orientation.y = r.orientation_xyzw[1];
  m.orientation.z = r.orientation_xyzw[2];
  m.orientation.w = r.orientation_xyzw[3];
  for (int i = 0; i < 9; ++i) m.orientation_covariance[i] = r.orientation_cov[i];
  m.angular_velocity.x = r.rate_radps[0];
  m.angular_velocity.y = r.rate_radps[1];
  m.angular_velocity.z = r.rate_radps[2];
  m.linear_acceleration_covariance[0] = -1.0;
  Serialize(m, out);
}

void SerializeRotation(int64_t time_ns, const char* parent, const char* child,
                       const double rotation_xyzw[4], std::vector<uint8_t>* out) {
  tf2_msgs::TFMessage m;
  geometry_msgs::TransformStamped t;
  t.header.stamp = Stamp(time_ns);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.rotation.x = rotation_xyzw[0];
  t.transform.rotation.y = rotation_xyzw[1];
  t.transform.rotation.z = rotation_xyzw[2];
  t.transform.rotation.w = rotation_xyzw[3];
  m.transforms.push_back(t);
  Serialize(m, out);
}

void SerializeTf(const PlanarState& s, std::vector<uint8_t>* out) {
  SerializeTransform(s, "odom", "base_link", out);
}

void SerializeTfMapOdom(const PlanarState& s, std::vector<uint8_t>* out) {
  SerializeTransform(s, "map", "odom", out);
}

namespace {

// A LaserScan of `bins` beams from angle_min_rad, every increment_rad, in `frame`: each beam the
// nearest point that `bin_of` (a point's bearing -> its beam, or -1) gives it, +Inf where none.
template <class BinOf>
void SerializeScan(int64_t time_ns, const char* frame, const float* xs_m, const float* ys_m,
                   uint32_t count, int bins, double angle_min_rad, double increment_rad,
                   double range_min_m, double range_max_m, BinOf bin_of,
                   std::vector<uint8_t>* out) {
  sensor_msgs::LaserScan m;
  m.header.stamp = Stamp(time_ns);
  m.header.frame_id = frame;
  m.angle_min = static_cast<float>(angle_min_rad);
  m.angle_increment = static_cast<float>(increment_rad);
  m.angle_max = static_cast<float>(angle_min_rad + (bins - 1) * increment_rad);
  m.range_min = static_cast<float>(range_min_m);
  m.range_max = static_cast<float>(range_max_m);
  m.scan_time = 0.1f;
  m.ranges.assign(static_cast<size_t>(bins), std::numeric_limits<float>::infinity());
  for (uint32_t i = 0; i < count; ++i) {
    const double r = std::hypot(xs_m[i], ys_m[i]);
    if (!(r >= range_min_m && r <= range_max_m)) continue;
    const int b = bin_of(std::atan2(ys_m[i], xs_m[i]));
    if (b < 0) continue;
    float& slot = m.ranges[static_cast<size_t>(b)];
    slot = std::min(slot, static_cast<float>(r));
  }
  Serialize(m, out);
}

}  // namespace

void SerializeLaserScan(int64_t time_ns, const float* xs_m, const float* ys_m, uint32_t count,
                        int bins, double range_min_m, double range_max_m,
                        std::vector<uint8_t>* out) {
  // The full circle from -pi: every bearing has a beam.
  SerializeScan(
      time_ns, "base_link", xs_m, ys_m, count, bins, -M_PI, 2.0 * M_PI / bins, range_min_m,
      range_max_m,
      [bins](double a) {
        const int b = static_cast<int>(std::floor((a + M_PI) / (2.0 * M_PI) * bins));
        return std::min(std::max(b, 0), bins - 1);
      },
      out);
}

void SerializeLaserScanIn(int64_t time_ns, const char* frame, const float* xs_m, const float* ys_m,
                          uint32_t count, int bins, double angle_min_rad,
                          double angle_increment_rad, double range_min_m, double range_max_m,
                          std::vector<uint8_t>* out) {
  SerializeScan(
      time_ns, frame, xs_m, ys_m, count, bins, angle_min_rad, angle_increment_rad, range_min_m,
      range_max_m,
      [&](double a) {
        const double b = std::round((a - angle_min_rad) / angle_increment_rad);
        return b >= 0.0 && b < bins ? static_cast<int>(b) : -1;
      },
      out);
}

void SerializeMapPose(const PlanarState& s, double var_x, double var_y, double var_yaw,
                      std::vector<uint8_t>* out) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = Stamp(s.time_ns);
  m.header.frame_id = "map";
  m.pose.pose.position.x = s.x_m;
  m.pose.pose.position.y = s.y_m;
  m.pose.pose.orientation = Yaw(s.yaw_rad);
  m.pose.covariance[0] = var_x;     // x
  m.pose.covariance[7] = var_y;     // y
  m.pose.covariance[35] = var_yaw;  // rotation about z
  Serialize(m, out);
}

void SerializePath(int64_t time_ns, const char* frame, const double* xs_m, const double* ys_m,
                   const double* yaws_rad, uint32_t count, std::vector<uint8_t>* out) {
  nav_msgs::Path m;
  m.header.stamp = Stamp(time_ns);
  m.header.frame_id = frame;
  for (uint32_t i = 0; i < count; ++i) {
    geometry_msgs::PoseStamped p;
    p.header = m.header;
    p.pose.position.x = xs_m[i];
    p.pose.position.y = ys_m[i];
    p.pose.orientation = Yaw(yaws_rad[i]);
    m.poses.push_back(p);
  }
  Serialize(m, out);
}

}  // namespace toponav::app
