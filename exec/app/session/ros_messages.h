// Standard ROS 1 messages for the log's telemetry topics (/odom, /cmd_vel, /tf, /scan and each
// laser's, /toponav/map_pose, /toponav/route, /map), serialized by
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
const exec::log::RosMessageType& LaserScanType();
const exec::log::RosMessageType& PoseWithCovarianceType();
const exec::log::RosMessageType& PathType();
const exec::log::RosMessageType& OccupancyGridType();

// Every telemetry topic a log may hold, with its type (what replay accepts).
struct TelemetryTopic {
  const char* topic;
  const exec::log::RosMessageType& (*type)();
};
inline constexpr TelemetryTopic kTelemetryTopics[] = {
    {"/odom", &OdometryType},        {"/tf", &TfType},
    {"/cmd_vel", &TwistType},        {"/scan", &LaserScanType},
    {"/scan_front", &LaserScanType}, {"/scan_rear", &LaserScanType},
    {"/map", &OccupancyGridType},    {"/toponav/map_pose", &PoseWithCovarianceType},
    {"/toponav/route", &PathType},   {"/tf_static", &TfType}};

// nav_msgs/Odometry in frame "odom", child "base_link".
void SerializeOdometry(const PlanarState& s, std::vector<uint8_t>* out);
// geometry_msgs/Twist.
void SerializeTwist(double v_mps, double omega_radps, std::vector<uint8_t>* out);
// tf2_msgs/TFMessage with the single transform odom -> base_link.
void SerializeTf(const PlanarState& s, std::vector<uint8_t>* out);
// tf2_msgs/TFMessage with the single transform map -> odom (`s` is odom's pose in the map).
void SerializeTfMapOdom(const PlanarState& s, std::vector<uint8_t>* out);

// sensor_msgs/LaserScan in base_link from the merged 360 degree scan's points: `bins` beams from
// -pi, each the nearest point in its bin; +Inf where none (REP 117).
void SerializeLaserScan(int64_t time_ns, const float* xs_m, const float* ys_m, uint32_t count,
                        int bins, double range_min_m, double range_max_m,
                        std::vector<uint8_t>* out);
// sensor_msgs/LaserScan in `frame` from points in that frame: `bins` beams, the first at
// angle_min_rad, every angle_increment_rad; a point goes to the beam nearest its bearing (points
// outside the beams are left out), each beam the nearest point; +Inf where none.
void SerializeLaserScanIn(int64_t time_ns, const char* frame, const float* xs_m, const float* ys_m,
                          uint32_t count, int bins, double angle_min_rad,
                          double angle_increment_rad, double range_min_m, double range_max_m,
                          std::vector<uint8_t>* out);
// geometry_msgs/PoseWithCovarianceStamped in "map" (the variances on the x, y and yaw diagonal).
void SerializeMapPose(const PlanarState& s, double var_x, double var_y, double var_yaw,
                      std::vector<uint8_t>* out);
// sensor_msgs/Imu in `frame`: the orientation (x, y, z, w) with its covariance (row-major, element
// 0 being -1 when there is none) and the angular velocity; no acceleration. Not a telemetry topic:
// it writes the synthetic odometry + IMU bags that `bench ekf`'s tests read.
struct ImuReading {
  int64_t time_ns = 0;
  const char* frame = "imu_link";
  double orientation_xyzw[4] = {0.0, 0.0, 0.0, 1.0};
  double orientation_cov[9] = {};
  double rate_radps[3] = {};
};
const exec::log::RosMessageType& ImuType();
void SerializeImu(const ImuReading& r, std::vector<uint8_t>* out);
// tf2_msgs/TFMessage with one transform parent -> child: a rotation (x, y, z, w), no translation
// (a sensor's mounting, as on /tf_static).
void SerializeRotation(int64_t time_ns, const char* parent, const char* child,
                       const double rotation_xyzw[4], std::vector<uint8_t>* out);
// nav_msgs/Path in `frame` through the given poses.
void SerializePath(int64_t time_ns, const char* frame, const double* xs_m, const double* ys_m,
                   const double* yaws_rad, uint32_t count, std::vector<uint8_t>* out);

}  // namespace toponav::app
