#include "exec/app/bench/ros_decode.h"

#include <nav_msgs/Odometry.h>
#include <ros/serialization.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

namespace toponav::app::bench {
namespace {

// A message of type M from its ROS 1 serialization; false on a truncated or foreign one.
template <class M>
bool Deserialize(const std::vector<uint8_t>& data, M* m) {
  try {
    ros::serialization::IStream stream(const_cast<uint8_t*>(data.data()),
                                       static_cast<uint32_t>(data.size()));
    ros::serialization::deserialize(stream, *m);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

double Seconds(const ros::Time& t) { return t.sec + t.nsec * 1e-9; }

}  // namespace

bool DecodeOdometry(const std::vector<uint8_t>& data, OdometryFields* out) {
  nav_msgs::Odometry m;
  if (!Deserialize(data, &m)) return false;
  out->t_s = Seconds(m.header.stamp);
  out->child_frame = m.child_frame_id;
  out->v_mps = m.twist.twist.linear.x;
  return true;
}

bool DecodeImu(const std::vector<uint8_t>& data, ImuFields* out) {
  sensor_msgs::Imu m;
  if (!Deserialize(data, &m)) return false;
  out->t_s = Seconds(m.header.stamp);
  out->frame = m.header.frame_id;
  out->orientation_xyzw = {m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w};
  for (size_t i = 0; i < 9; ++i) out->orientation_cov[i] = m.orientation_covariance[i];
  out->rate_radps = {m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z};
  return true;
}

bool DecodeTransforms(const std::vector<uint8_t>& data, std::vector<TransformFields>* out) {
  tf2_msgs::TFMessage m;
  if (!Deserialize(data, &m)) return false;
  out->clear();
  for (const geometry_msgs::TransformStamped& t : m.transforms) {
    const geometry_msgs::Quaternion& q = t.transform.rotation;
    out->push_back({t.header.frame_id, t.child_frame_id, {q.x, q.y, q.z, q.w}});
  }
  return true;
}

}  // namespace toponav::app::bench
