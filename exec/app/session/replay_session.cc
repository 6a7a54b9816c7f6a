#include "exec/app/session/session.h"
#include "exec/app/session/session_internal.h"

#include <sys/resource.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "exec/app/session/reference_survey.h"
#include "exec/app/session/ros_messages.h"
#include "exec/app/session/telemetry.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/log/recorder.h"
#include "exec/log/replay.h"
#include "hal/camera/opencv_camera.h"
#include "hal/serial/serial_stream.h"
#include "hal/sim/scenario_loader.h"
#include "hal/sim/sim_environment.h"
#include "hal/sim/sim_kobuki.h"
#include "hal/sim/world_loader.h"

namespace toponav::app {

namespace {

// [x, y, yaw] from the meta record; false when it is anything else.
bool PoseFromJson(const nlohmann::json& j, algorithms::Pose2d* out) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
      !j[2].is_number()) {
    return false;
  }
  *out = {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
  return true;
}

}  // namespace

SessionResult RunReplay(const ReplayArgs& args) {
  SessionResult result;
  std::ostream null_stream(nullptr);
  std::ostream& out = args.quiet ? null_stream : std::cout;
  exec::log::ReplaySource source;
  if (exec::Status s = source.Open(args.log_path); !s.ok()) {
    std::cerr << s.message() << "\n";
    result.exit_code = 2;
    return result;
  }
  nlohmann::json meta = nlohmann::json::parse(source.meta_json(), nullptr, false);
  if (meta.is_discarded() || !meta.contains("config_yaml") || !meta["config_yaml"].is_string()) {
    std::cerr << args.log_path << ": meta record holds no recorded config\n";
    result.exit_code = 2;
    return result;
  }
  Config config;
  if (exec::Status s = ParseConfig(meta["config_yaml"].get<std::string>(),
                                   args.log_path + " (recorded config)", &config);
      !s.ok()) {
    std::cerr << s.message() << "\n";
    result.exit_code = 2;
    return result;
  }
  source.ExpectTopic("/odom", OdometryType());
  source.ExpectTopic("/tf", TfType());
  source.ExpectTopic("/cmd_vel", TwistType());
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(ExecutiveOptionsFrom(config), &clock, &meter);
  executive.SetEnvironment(&source);
  std::vector<algorithms::Pose2d> waypoints;
  if (meta.contains("waypoints_odom") && meta["waypoints_odom"].is_array()) {
    for (const auto& w : meta["waypoints_odom"]) {
      algorithms::Pose2d p;
      if (!PoseFromJson(w, &p)) {
        std::cerr << args.log_path << ": meta record has a malformed waypoint\n";
        result.exit_code = 2;
        return result;
      }
      waypoints.push_back(p);
    }
  }
  DevicePorts ports{source.Stream("base"), nullptr, nullptr};
  if (config.devices.lasers_enabled) {
    ports.laser_front = source.Stream("laser_front");
    ports.laser_rear = source.Stream("laser_rear");
  }
  if (config.devices.camera_enabled) ports.camera = source.Stream("camera");
  RobotStack stack;
  // The reference map the run localized against is in the meta record.
  algorithms::ReferenceMap map;
  if (config.localization.enabled) {
    algorithms::Pose2d start;
    if (!meta.contains("map_start") || !PoseFromJson(meta["map_start"], &start) ||
        !meta.contains("reference_map")) {
      std::cerr << args.log_path << ": localization was on but the meta record has no map\n";
      result.exit_code = 2;
      return result;
    }
    if (exec::Status s = ReferenceMapFromJson(meta["reference_map"], &map); !s.ok()) {
      std::cerr << args.log_path << ": meta record: " << s.message() << "\n";
      result.exit_code = 2;
      return result;
    }
    stack.SetLocalization(&map, start);
    if (meta.contains("route_to")) {
      algorithms::Pose2d route_to;
      if (!PoseFromJson(meta["route_to"], &route_to)) {
        std::cerr << args.log_path << ": meta record has a malformed route_to\n";
        result.exit_code = 2;
        return result;
      }
      stack.SetRoute(route_to);
    }
  }
  if (exec::Status s = internal::BuildAndStart(config, ports, waypoints, &stack, &executive);
      !s.ok()) {
    std::cerr << s.message() << "\n";
    result.exit_code = 2;
    return result;
  }
  exec::log::ReplayVerifier verifier(&source, &executive.bus());
  executive.AddObserver(&verifier);
  const exec::Duration t0 = exec::MonotonicNow();
  int64_t shown = 0;
  while (source.LoadNextFrame()) {
    executive.RunFrame();
    if (args.verify && !verifier.first_difference().empty()) break;
    if (++shown % 500 == 0) internal::Progress("replay", source.progress());
  }
  internal::Progress("replay", 1.0);
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  result.run_hash = HashHex(executive.run_hash());
  {
    out << "replayed " << result.frames << " frames in " << result.wall_s << " s ("
        << (result.wall_s > 0 ? static_cast<double>(result.frames) * config.executive.frame_ms *
                                    1e-3 / result.wall_s
                              : 0.0)
        << "x real time)\n";
  }
  if (args.verify && !verifier.first_difference().empty()) {
    out << "replay differs from the log at " << verifier.first_difference() << "\n";
    result.exit_code = 1;
    return result;
  }
  if (!source.status().ok()) {
    std::cerr << source.status().message() << " (" << verifier.frames_verified()
              << " frames verified before it)\n";
    result.exit_code = 2;
    return result;
  }
  if (args.verify) {
    std::optional<std::string> summary = source.summary_json();
    if (summary) {
      nlohmann::json s = nlohmann::json::parse(*summary, nullptr, false);
      if (!s.is_discarded() && s.contains("run_hash") && s["run_hash"] != result.run_hash) {
        out << "replay run_hash " << result.run_hash << " differs from the recorded "
            << s["run_hash"] << "\n";
        result.exit_code = 1;
        return result;
      }
    }
    out << "verified " << verifier.frames_verified() << " frames: every channel hash matches\n";
  }
  out << "run_hash " << result.run_hash << "\n";
  return result;
}

}  // namespace toponav::app
