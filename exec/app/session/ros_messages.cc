// Compiled as C++17: see ros_messages.h.
#include "exec/app/session/ros_messages.h"

#include <cmath>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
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
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

}  // namespace

const exec::log::RosMessageType& OdometryType() { return TypeOf<nav_msgs::Odometry>(); }
const exec::log::RosMessageType& TwistType() { return TypeOf<geometry_msgs::Twist>(); }
const exec::log::RosMessageType& TfType() { return TypeOf<tf2_msgs::TFMessage>(); }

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

void SerializeTf(const PlanarState& s, std::vector<uint8_t>* out) {
  tf2_msgs::TFMessage m;
  geometry_msgs::TransformStamped t;
  t.header.stamp = Stamp(s.time_ns);
  t.header.frame_id = "odom";
  t.child_frame_id = "base_link";
  t.transform.translation.x = s.x_m;
  t.transform.translation.y = s.y_m;
  t.transform.rotation = Yaw(s.yaw_rad);
  m.transforms.push_back(t);
  Serialize(m, out);
}

}  // namespace toponav::app
