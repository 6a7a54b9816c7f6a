// The roscpp side of the ROS bridge (ros_bridge.h), behind a plain header that C++17 and C++20
// files both compile: ros_node.cc is compiled as C++17 (ROS 1 headers do not build as C++20),
// the bridge's queues and thread (ros_bridge.cc) as C++20. Nothing here is called from a frame.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "exec/log/bag_writer.h"

namespace toponav::app::bridge {

// Every topic the bridge publishes.
enum class Topic : uint32_t {
  kOdom,
  kTf,
  kTfStatic,  // latched
  kCmdVel,    // what the safety task let through, as /toponav/safe_cmd_vel (never /cmd_vel: that is
              // the operator's, taken with ros.accept_cmd_vel)
  kScan,      // merged 360 degree scan in base_link
  kScanFront,  // each laser's own, in its frame
  kScanRear,
  kMapPose,
  kRoute,
  kMap,      // nav_msgs/OccupancyGrid, latched
  kTopomap,  // visualization_msgs/MarkerArray, latched
  kHealth,   // diagnostic_msgs/DiagnosticArray
  kClock,    // rosgraph_msgs/Clock (sim and replay: their time is not the wall clock)
  kCount
};
inline constexpr size_t kTopicCount = static_cast<size_t>(Topic::kCount);
const char* TopicName(Topic t);
const exec::log::RosMessageType& TopicType(Topic t);
// The route is latched too (published through the frame queue as it changes): a subscriber that
// joins later (RViz opened mid-run) sees the route the robot is on, not nothing until it changes.
inline bool IsLatched(Topic t) {
  return t == Topic::kTfStatic || t == Topic::kMap || t == Topic::kTopomap || t == Topic::kRoute;
}

// What came in: a goal (/move_base_simple/goal), an initial pose (/initialpose) or a velocity
// (/cmd_vel: v_mps in x_m, omega_radps in yaw_rad).
struct InboundPose {
  enum class Kind { kGoal, kInitialPose, kVelocity };
  Kind kind = Kind::kGoal;
  std::string frame_id;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double var_x = 0.0, var_y = 0.0, var_yaw = 0.0;  // initial pose only
};

class RosNode {
 public:
  // roscpp for this process: init (no SIGINT handler, no /rosout), start, one spinner thread for
  // the subscriptions. False with *error when roscpp is already up.
  static bool Init(const std::string& node_name, std::string* error);
  static void Shutdown();
  // The master's pid (a new master has a new one), or -1 when none answers.
  static int MasterPid();
  static std::string MasterUri();

  // `on_pose` runs on the spinner's thread.
  explicit RosNode(std::function<void(const InboundPose&)> on_pose);
  ~RosNode();
  // Advertises every topic (/clock only with `clock`) and subscribes the inbound ones (/cmd_vel
  // only with `cmd_vel`).
  void Register(bool clock, bool cmd_vel);
  void Unregister();
  bool registered() const;
  // Publishes one serialized message of `topic`'s type.
  void Publish(Topic topic, const uint8_t* data, uint32_t size);

 private:
  struct Handles;
  std::function<void(const InboundPose&)> on_pose_;
  std::unique_ptr<Handles> handles_;
};

}  // namespace toponav::app::bridge
