// Compiled as C++17: see ros_node.h.
#include "exec/app/ros/ros_node.h"

#include <ros/ros.h>

#include <array>
#include <cmath>
#include <cstring>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

namespace toponav::app::bridge {

// A message already serialized (the telemetry's bytes), published as its own type: roscpp asks
// the traits for the type's name, hash and definition of this instance.
struct RawMessage {
  const exec::log::RosMessageType* type = nullptr;
  const uint8_t* data = nullptr;
  uint32_t size = 0;
};

}  // namespace toponav::app::bridge

namespace ros::message_traits {
using toponav::app::bridge::RawMessage;
template <>
struct IsMessage<RawMessage> : TrueType {};
template <>
struct MD5Sum<RawMessage> {
  static const char* value(const RawMessage& m) { return m.type->md5sum; }
  static const char* value() { return "*"; }
};
template <>
struct DataType<RawMessage> {
  static const char* value(const RawMessage& m) { return m.type->datatype; }
  static const char* value() { return "*"; }
};
template <>
struct Definition<RawMessage> {
  static const char* value(const RawMessage& m) { return m.type->definition; }
  static const char* value() { return ""; }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<toponav::app::bridge::RawMessage> {
  template <typename Stream>
  static void write(Stream& stream, const toponav::app::bridge::RawMessage& m) {
    if (m.size > 0) std::memcpy(stream.advance(m.size), m.data, m.size);
  }
  static uint32_t serializedLength(const toponav::app::bridge::RawMessage& m) { return m.size; }
};
}  // namespace ros::serialization

namespace toponav::app::bridge {
namespace {

template <class M>
const exec::log::RosMessageType& TypeOf() {
  static const exec::log::RosMessageType type = {::ros::message_traits::DataType<M>::value(),
                                                 ::ros::message_traits::MD5Sum<M>::value(),
                                                 ::ros::message_traits::Definition<M>::value()};
  return type;
}

double YawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

}  // namespace

const char* TopicName(Topic t) {
  static constexpr std::array<const char*, static_cast<size_t>(Topic::kCount)> kNames = {
      "/odom",          "/tf",         "/tf_static",       "/toponav/safe_cmd_vel",
      "/scan",          "/scan_front", "/scan_rear",       "/toponav/map_pose",
      "/toponav/route", "/map",        "/toponav/topomap", "/toponav/health",
      "/clock"};
  return kNames[static_cast<size_t>(t)];
}

const exec::log::RosMessageType& TopicType(Topic t) {
  switch (t) {
    case Topic::kOdom:
      return TypeOf<nav_msgs::Odometry>();
    case Topic::kTf:
    case Topic::kTfStatic:
      return TypeOf<tf2_msgs::TFMessage>();
    case Topic::kCmdVel:
      return TypeOf<geometry_msgs::Twist>();
    case Topic::kScan:
    case Topic::kScanFront:
    case Topic::kScanRear:
      return TypeOf<sensor_msgs::LaserScan>();
    case Topic::kMapPose:
      return TypeOf<geometry_msgs::PoseWithCovarianceStamped>();
    case Topic::kRoute:
      return TypeOf<nav_msgs::Path>();
    case Topic::kMap:
      return TypeOf<nav_msgs::OccupancyGrid>();
    case Topic::kTopomap:
      return TypeOf<visualization_msgs::MarkerArray>();
    case Topic::kHealth:
      return TypeOf<diagnostic_msgs::DiagnosticArray>();
    case Topic::kClock:
    case Topic::kCount:
      break;
  }
  return TypeOf<rosgraph_msgs::Clock>();
}

struct RosNode::Handles {
  std::unique_ptr<::ros::NodeHandle> nh;
  std::array<::ros::Publisher, kTopicCount> pubs;
  ::ros::Subscriber goal_sub, pose_sub, cmd_sub;
};

namespace {
std::unique_ptr<::ros::AsyncSpinner> g_spinner;
}  // namespace

bool RosNode::Init(const std::string& node_name, std::string* error) {
  if (::ros::isInitialized()) {
    *error = "roscpp is already running in this process";
    return false;
  }
  ::ros::M_string remappings;
  ::ros::init(remappings, node_name,
              ::ros::init_options::NoSigintHandler | ::ros::init_options::NoRosout);
  // A call to a missing master gives up instead of retrying for ever.
  ::ros::master::setRetryTimeout(::ros::WallDuration(1.0));
  ::ros::start();
  g_spinner = std::make_unique<::ros::AsyncSpinner>(1);
  g_spinner->start();
  return true;
}

void RosNode::Shutdown() {
  if (g_spinner) g_spinner->stop();
  g_spinner.reset();
  ::ros::shutdown();
}

int RosNode::MasterPid() {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ::ros::this_node::getName();
  if (!::ros::master::execute("getPid", request, response, payload, false)) return -1;
  return payload.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(payload) : 0;
}

std::string RosNode::MasterUri() { return ::ros::master::getURI(); }

RosNode::RosNode(std::function<void(const InboundPose&)> on_pose)
    : on_pose_(std::move(on_pose)), handles_(std::make_unique<Handles>()) {}

RosNode::~RosNode() { Unregister(); }

bool RosNode::registered() const { return handles_->nh != nullptr; }

void RosNode::Register(bool clock, bool cmd_vel) {
  Unregister();
  Handles& h = *handles_;
  h.nh = std::make_unique<::ros::NodeHandle>();
  for (size_t i = 0; i < kTopicCount; ++i) {
    const Topic t = static_cast<Topic>(i);
    if (t == Topic::kClock && !clock) continue;
    const exec::log::RosMessageType& type = TopicType(t);
    ::ros::AdvertiseOptions ao(TopicName(t), IsLatched(t) ? 1 : 20, type.md5sum, type.datatype,
                               type.definition);
    ao.latch = IsLatched(t);
    h.pubs[i] = h.nh->advertise(ao);
  }
  const auto hints = ::ros::TransportHints().tcpNoDelay();
  h.goal_sub = h.nh->subscribe<geometry_msgs::PoseStamped>(
      "/move_base_simple/goal", 10,
      [this](const geometry_msgs::PoseStamped::ConstPtr& m) {
        InboundPose p;
        p.kind = InboundPose::Kind::kGoal;
        p.frame_id = m->header.frame_id;
        p.x_m = m->pose.position.x;
        p.y_m = m->pose.position.y;
        p.yaw_rad = YawOf(m->pose.orientation);
        on_pose_(p);
      },
      ::ros::VoidConstPtr(), hints);
  h.pose_sub = h.nh->subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/initialpose", 10,
      [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        InboundPose p;
        p.kind = InboundPose::Kind::kInitialPose;
        p.frame_id = m->header.frame_id;
        p.x_m = m->pose.pose.position.x;
        p.y_m = m->pose.pose.position.y;
        p.yaw_rad = YawOf(m->pose.pose.orientation);
        p.var_x = m->pose.covariance[0];
        p.var_y = m->pose.covariance[7];
        p.var_yaw = m->pose.covariance[35];
        on_pose_(p);
      },
      ::ros::VoidConstPtr(), hints);
  if (!cmd_vel) return;
  h.cmd_sub = h.nh->subscribe<geometry_msgs::Twist>(
      "/cmd_vel", 1,
      [this](const geometry_msgs::Twist::ConstPtr& m) {
        InboundPose p;
        p.kind = InboundPose::Kind::kVelocity;
        p.x_m = m->linear.x;
        p.yaw_rad = m->angular.z;
        on_pose_(p);
      },
      ::ros::VoidConstPtr(), hints);
}

void RosNode::Unregister() {
  Handles& h = *handles_;
  h.goal_sub.shutdown();
  h.pose_sub.shutdown();
  h.cmd_sub.shutdown();
  for (::ros::Publisher& p : h.pubs) p.shutdown();
  h.nh.reset();
}

void RosNode::Publish(Topic topic, const uint8_t* data, uint32_t size) {
  ::ros::Publisher& p = handles_->pubs[static_cast<size_t>(topic)];
  if (!p) return;
  RawMessage m{&TopicType(topic), data, size};
  p.publish(m);
}

}  // namespace toponav::app::bridge
