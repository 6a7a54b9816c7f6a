// ros_peer: a ROS 1 node that checks `toponav sim --ros` from the outside, as RViz would use it.
// It subscribes /scan, /scan_front, /scan_rear, /odom, /tf, /tf_static, /map, /toponav/route,
// /toponav/map_pose and /toponav/health; once /map and /odom have come it publishes one goal on
// /move_base_simple/goal (map frame) and waits until /toponav/map_pose is within --tolerance-m of
// it. It prints one JSON line: what came, when the goal's route came, whether the robot arrived.
// --stay listens until --timeout-s instead of leaving once every topic came. --csv writes each
// message's topic, header stamp and receipt time (CLOCK_MONOTONIC ns) for the
// bridge's latency figures. --slow-ms makes the /scan callback that slow (a slow subscriber).
// --cmd-vel V,W,S publishes /cmd_vel (V m/s, W rad/s) at 20 Hz for S seconds and leaves.
// Exit 0 when every topic came (and, with --goal, the robot arrived); 1 otherwise; 2 on bad use.
//
// Compiled as C++17 (ROS 1 headers).
#include <ros/ros.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

namespace {

int64_t MonoNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct Receipt {
  std::string topic;
  int64_t stamp_ns;
  int64_t mono_ns;
};

std::mutex g_mutex;
std::map<std::string, int> g_counts;
std::vector<Receipt> g_receipts;
double g_pose_x = NAN, g_pose_y = NAN;
int64_t g_goal_sent_ns = -1, g_route_after_goal_ns = -1;
int g_map_width = 0, g_scan_beams = 0, g_health_statuses = 0;
int g_slow_ms = 0;

void Note(const std::string& topic, const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(g_mutex);
  ++g_counts[topic];
  g_receipts.push_back({topic, static_cast<int64_t>(stamp.toNSec()), MonoNs()});
}

bool ParsePose(const char* text, double* x, double* y, double* yaw) {
  return std::sscanf(text, "%lf,%lf,%lf", x, y, yaw) == 3 && std::isfinite(*x) &&
         std::isfinite(*y) && std::isfinite(*yaw);
}

}  // namespace

int main(int argc, char** argv) {
  double gx = 0, gy = 0, gyaw = 0, timeout_s = 60.0, tolerance_m = 0.3;
  bool with_goal = false, stay = false;
  double cmd_v = 0, cmd_w = 0, cmd_s = -1;
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--goal" && next && ParsePose(next, &gx, &gy, &gyaw)) {
      with_goal = true;
    } else if (a == "--timeout-s" && next) {
      timeout_s = std::atof(next);
    } else if (a == "--tolerance-m" && next) {
      tolerance_m = std::atof(next);
    } else if (a == "--csv" && next) {
      csv = next;
    } else if (a == "--slow-ms" && next) {
      g_slow_ms = std::atoi(next);
    } else if (a == "--cmd-vel" && next && ParsePose(next, &cmd_v, &cmd_w, &cmd_s)) {
    } else if (a == "--stay") {
      stay = true;
      continue;
    } else {
      std::fprintf(stderr,
                   "usage: ros_peer [--goal X,Y,YAW] [--timeout-s S] [--tolerance-m M] [--csv F] "
                   "[--slow-ms N] [--stay] [--cmd-vel V,W,S]\n");
      return 2;
    }
    ++i;
  }
  ros::M_string remappings;
  ros::init(remappings, "ros_peer",
            ros::init_options::NoSigintHandler | ros::init_options::NoRosout |
                ros::init_options::AnonymousName);
  ros::master::setRetryTimeout(ros::WallDuration(1.0));
  const int64_t deadline_ns = MonoNs() + static_cast<int64_t>(timeout_s * 1e9);
  while (!ros::master::check()) {
    if (MonoNs() > deadline_ns) {
      std::fprintf(stderr, "ros_peer: no master at %s\n", ros::master::getURI().c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ros::NodeHandle nh;
  const auto hints = ros::TransportHints().tcpNoDelay();
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe<sensor_msgs::LaserScan>(
      "/scan", 50,
      [](const sensor_msgs::LaserScan::ConstPtr& m) {
        Note("/scan", m->header.stamp);
        {
          std::lock_guard<std::mutex> lock(g_mutex);
          g_scan_beams = static_cast<int>(m->ranges.size());
        }
        if (g_slow_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(g_slow_ms));
      },
      ros::VoidConstPtr(), hints));
  for (const char* t : {"/scan_front", "/scan_rear"}) {
    const std::string topic = t;
    subs.push_back(nh.subscribe<sensor_msgs::LaserScan>(
        topic, 50,
        [topic](const sensor_msgs::LaserScan::ConstPtr& m) { Note(topic, m->header.stamp); },
        ros::VoidConstPtr(), hints));
  }
  subs.push_back(nh.subscribe<nav_msgs::Odometry>(
      "/odom", 50, [](const nav_msgs::Odometry::ConstPtr& m) { Note("/odom", m->header.stamp); },
      ros::VoidConstPtr(), hints));
  for (const char* t : {"/tf", "/tf_static"}) {
    const std::string topic = t;
    subs.push_back(nh.subscribe<tf2_msgs::TFMessage>(
        topic, 50,
        [topic](const tf2_msgs::TFMessage::ConstPtr& m) {
          Note(topic, m->transforms.empty() ? ros::Time() : m->transforms[0].header.stamp);
        },
        ros::VoidConstPtr(), hints));
  }
  subs.push_back(nh.subscribe<nav_msgs::OccupancyGrid>(
      "/map", 2,
      [](const nav_msgs::OccupancyGrid::ConstPtr& m) {
        Note("/map", m->header.stamp);
        std::lock_guard<std::mutex> lock(g_mutex);
        g_map_width = static_cast<int>(m->info.width);
      },
      ros::VoidConstPtr(), hints));
  subs.push_back(nh.subscribe<nav_msgs::Path>(
      "/toponav/route", 10,
      [](const nav_msgs::Path::ConstPtr& m) {
        Note("/toponav/route", m->header.stamp);
        std::lock_guard<std::mutex> lock(g_mutex);
        if (g_goal_sent_ns >= 0 && g_route_after_goal_ns < 0 && !m->poses.empty()) {
          g_route_after_goal_ns = MonoNs();
        }
      },
      ros::VoidConstPtr(), hints));
  subs.push_back(nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "/toponav/map_pose", 50,
      [](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        Note("/toponav/map_pose", m->header.stamp);
        std::lock_guard<std::mutex> lock(g_mutex);
        g_pose_x = m->pose.pose.position.x;
        g_pose_y = m->pose.pose.position.y;
      },
      ros::VoidConstPtr(), hints));
  subs.push_back(nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/toponav/health", 10,
      [](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        Note("/toponav/health", m->header.stamp);
        std::lock_guard<std::mutex> lock(g_mutex);
        g_health_statuses = static_cast<int>(m->status.size());
      },
      ros::VoidConstPtr(), hints));
  ros::Publisher goal_pub = nh.advertise<geometry_msgs::PoseStamped>("/move_base_simple/goal", 1);
  if (cmd_s >= 0) {
    // Teleoperation: V m/s and W rad/s on /cmd_vel at 20 Hz for S seconds, then silence.
    ros::Publisher cmd_pub = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 1);
    const int64_t end_ns = MonoNs() + static_cast<int64_t>(cmd_s * 1e9);
    int sent = 0;
    while (MonoNs() < end_ns) {
      geometry_msgs::Twist t;
      t.linear.x = cmd_v;
      t.angular.z = cmd_w;
      cmd_pub.publish(t);
      ++sent;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::printf("{\"cmd_vel_sent\": %d, \"subscribers\": %u}\n", sent, cmd_pub.getNumSubscribers());
    ros::shutdown();
    return 0;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();

  bool arrived = false;
  const std::vector<std::string> needed = {"/scan", "/scan_front", "/scan_rear",     "/odom",
                                           "/tf",   "/tf_static",  "/toponav/health"};
  auto have = [&](const std::string& t) {
    std::lock_guard<std::mutex> lock(g_mutex);
    return g_counts[t] > 0;
  };
  while (MonoNs() < deadline_ns) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    bool all = true;
    for (const std::string& t : needed) all = all && have(t);
    if (!with_goal) {
      if (all && !stay) break;
      continue;
    }
    if (g_goal_sent_ns < 0 && have("/map") && have("/odom") && goal_pub.getNumSubscribers() > 0) {
      geometry_msgs::PoseStamped g;
      g.header.frame_id = "map";
      g.pose.position.x = gx;
      g.pose.position.y = gy;
      g.pose.orientation.z = std::sin(0.5 * gyaw);
      g.pose.orientation.w = std::cos(0.5 * gyaw);
      {
        std::lock_guard<std::mutex> lock(g_mutex);
        g_goal_sent_ns = MonoNs();
      }
      goal_pub.publish(g);
    }
    std::lock_guard<std::mutex> lock(g_mutex);
    if (g_goal_sent_ns >= 0 && std::hypot(g_pose_x - gx, g_pose_y - gy) < tolerance_m && all) {
      arrived = true;
      break;
    }
  }
  spinner.stop();
  std::lock_guard<std::mutex> lock(g_mutex);
  bool all = true;
  std::string counts;
  for (const std::string& t : needed) {
    all = all && g_counts[t] > 0;
  }
  for (const auto& [t, n] : g_counts) {
    counts += (counts.empty() ? "" : ", ") + std::string("\"") + t + "\": " + std::to_string(n);
  }
  const double route_ms = g_route_after_goal_ns >= 0
                              ? 1e-6 * static_cast<double>(g_route_after_goal_ns - g_goal_sent_ns)
                              : -1.0;
  std::printf(
      "{\"counts\": {%s}, \"map_width\": %d, \"scan_beams\": %d, \"health_statuses\": %d, "
      "\"goal_sent\": %s, \"goal_to_route_ms\": %.3f, \"arrived\": %s, \"final_xy\": [%.3f, "
      "%.3f]}\n",
      counts.c_str(), g_map_width, g_scan_beams, g_health_statuses,
      g_goal_sent_ns >= 0 ? "true" : "false", route_ms, arrived ? "true" : "false", g_pose_x,
      g_pose_y);
  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "topic,stamp_ns,received_mono_ns\n";
    for (const Receipt& r : g_receipts)
      out << r.topic << ',' << r.stamp_ns << ',' << r.mono_ns << '\n';
  }
  ros::shutdown();
  return all && (!with_goal || arrived) ? 0 : 1;
}
