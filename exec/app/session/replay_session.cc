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

#include "exec/app/session/reference_map_json.h"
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

// The config the run recorded in its meta record.
exec::Status RecordedConfig(const nlohmann::json& meta, const std::string& log_path,
                            Config* config) {
  if (meta.is_discarded() || !meta.contains("config_yaml") || !meta["config_yaml"].is_string()) {
    return exec::Status::Error(log_path + ": meta record holds no recorded config");
  }
  return ParseConfig(meta["config_yaml"].get<std::string>(), log_path + " (recorded config)",
                     config);
}

// The scripted drive's or the controller's goals (odom frame) the run was given.
exec::Status RecordedWaypoints(const nlohmann::json& meta, const std::string& log_path,
                               std::vector<algorithms::Pose2d>* waypoints) {
  if (!meta.contains("waypoints_odom") || !meta["waypoints_odom"].is_array()) {
    return exec::Status::Ok();
  }
  for (const auto& w : meta["waypoints_odom"]) {
    algorithms::Pose2d p;
    if (!PoseFromJson(w, &p)) {
      return exec::Status::Error(log_path + ": meta record has a malformed waypoint");
    }
    waypoints->push_back(p);
  }
  return exec::Status::Ok();
}

// The reference map and start pose the run localized against, and its route_to, if any.
exec::Status RecordedLocalization(const nlohmann::json& meta, const std::string& log_path,
                                  algorithms::ReferenceMap* map, RobotStack* stack) {
  algorithms::Pose2d start;
  if (!meta.contains("map_start") || !PoseFromJson(meta["map_start"], &start) ||
      !meta.contains("reference_map")) {
    return exec::Status::Error(log_path + ": localization was on but the meta record has no map");
  }
  if (exec::Status s = ReferenceMapFromJson(meta["reference_map"], map); !s.ok()) {
    return exec::Status::Error(log_path + ": meta record: " + s.message());
  }
  stack->SetLocalization(map, start);
  stack->SetGlobalStart(meta.value("global_start", false));
  if (meta.contains("route_tour")) {
    std::vector<algorithms::Pose2d> tour;
    for (const nlohmann::json& g : meta["route_tour"]) {
      algorithms::Pose2d p;
      if (!PoseFromJson(g, &p)) {
        return exec::Status::Error(log_path + ": meta record has a malformed route_tour");
      }
      tour.push_back(p);
    }
    stack->SetRoute(std::move(tour));
  } else if (meta.contains("route_to")) {
    algorithms::Pose2d route_to;
    if (!PoseFromJson(meta["route_to"], &route_to)) {
      return exec::Status::Error(log_path + ": meta record has a malformed route_to");
    }
    stack->SetRoute(route_to);
  }
  if (meta.contains("route_edges")) {
    std::vector<std::pair<int32_t, int32_t>> edges;
    for (const nlohmann::json& e : meta["route_edges"]) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() ||
          !e[1].is_number_integer()) {
        return exec::Status::Error(log_path + ": meta record has a malformed route edge");
      }
      edges.push_back({e[0].get<int32_t>(), e[1].get<int32_t>()});
    }
    stack->SetRouteEdges(std::move(edges));
  }
  if (meta.contains("route_places")) {
    std::vector<int32_t> places;
    for (const nlohmann::json& p : meta["route_places"]) {
      if (!p.is_number_integer()) {
        return exec::Status::Error(log_path + ": meta record has a malformed route place");
      }
      places.push_back(p.get<int32_t>());
    }
    stack->SetRoutePlaces(std::move(places));
  }
  return exec::Status::Ok();
}

// The replayed device streams, as the config had them (and the operator's commands, when the run
// took them from ROS).
DevicePorts ReplayPorts(const Config& config, bool operator_in, exec::log::ReplaySource* source) {
  DevicePorts ports{source->Stream("base"), nullptr, nullptr};
  if (config.devices.lasers_enabled) {
    ports.laser_front = source->Stream("laser_front");
    ports.laser_rear = source->Stream("laser_rear");
  }
  if (config.devices.camera_enabled) ports.camera = source->Stream("camera");
  if (operator_in) ports.operator_in = source->Stream("operator");
  return ports;
}

// With --verify, the recorded run hash must match the replayed one. Exit code 0 or 1.
int CheckRecordedHash(const exec::log::ReplaySource& source, const std::string& run_hash,
                      std::ostream& out) {
  const std::optional<std::string> summary = source.summary_json();
  if (!summary) return 0;
  const nlohmann::json s = nlohmann::json::parse(*summary, nullptr, false);
  if (!s.is_discarded() && s.contains("run_hash") && s["run_hash"] != run_hash) {
    out << "replay run_hash " << run_hash << " differs from the recorded " << s["run_hash"] << "\n";
    return 1;
  }
  return 0;
}

SessionResult Fail(int exit_code, const std::string& message) {
  std::cerr << message << "\n";
  SessionResult result;
  result.exit_code = exit_code;
  return result;
}

// The ROS bridge and the telemetry that publishes the replayed stack on it.
struct ReplayRos {
  std::unique_ptr<bridge::RosBridge> bridge;
  std::unique_ptr<Telemetry> telemetry;
};

exec::Status AttachRos(const Config& config, const nlohmann::json& meta, exec::Executive* executive,
                       ReplayRos* ros) {
  exec::Status s = exec::Status::Ok();
  ros->bridge = internal::StartBridge(config, /*on_map=*/false, /*clock=*/true, &s);
  if (!ros->bridge) return s;
  const int every = exec::FramesIn(exec::Milliseconds(100), config.executive.frame_ms);
  ros->telemetry = std::make_unique<Telemetry>(executive->bus(), nullptr, nullptr,
                                               algorithms::Pose2d{}, every, 1 << 12);
  ros->telemetry->SetScanRange(0.02, config.explore.tau_max_m);
  // The run's own stamps: a robot's log counts from the wall clock when it was recorded.
  const int64_t epoch_ns = meta.value("bag_epoch_ns", exec::log::Recorder::kFixedEpochNs);
  ros->telemetry->SetEpochNs(epoch_ns);
  ros->telemetry->SetBridge(ros->bridge.get(), config, executive, /*clock=*/true);
  executive->AddObserver(ros->telemetry.get());
  internal::PublishStaticFrames(ros->bridge.get(), config, epoch_ns);
  return exec::Status::Ok();
}

// The replay's exit code: 1 when it differs from the log (with --verify), 2 when the log could
// not be read to its end, else the recorded run hash's check (with --verify) or 0.
int ReplayVerdict(const ReplayArgs& args, const exec::log::ReplaySource& source,
                  const exec::log::ReplayVerifier& verifier, const std::string& run_hash,
                  std::ostream& out) {
  if (args.verify && !verifier.first_difference().empty()) {
    out << "replay differs from the log at " << verifier.first_difference() << "\n";
    return 1;
  }
  if (!source.status().ok()) {
    std::cerr << source.status().message() << " (" << verifier.frames_verified()
              << " frames verified before it)\n";
    return 2;
  }
  if (args.verify) {
    if (const int code = CheckRecordedHash(source, run_hash, out); code != 0) return code;
    out << "verified " << verifier.frames_verified() << " frames: every channel hash matches\n";
  }
  return 0;
}

}  // namespace

SessionResult RunReplay(const ReplayArgs& args) {
  std::ostream null_stream(nullptr);
  std::ostream& out = args.quiet ? null_stream : std::cout;
  exec::log::ReplaySource source;
  if (exec::Status s = source.Open(args.log_path); !s.ok()) return Fail(2, s.message());
  const nlohmann::json meta = nlohmann::json::parse(source.meta_json(), nullptr, false);
  Config config;
  if (exec::Status s = RecordedConfig(meta, args.log_path, &config); !s.ok()) {
    return Fail(2, s.message());
  }
  for (const TelemetryTopic& t : kTelemetryTopics) source.ExpectTopic(t.topic, t.type());
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(ExecutiveOptionsFrom(config), &clock, &meter);
  executive.SetEnvironment(&source);
  std::vector<algorithms::Pose2d> waypoints;
  if (exec::Status s = RecordedWaypoints(meta, args.log_path, &waypoints); !s.ok()) {
    return Fail(2, s.message());
  }
  const bool operator_in = meta.value("operator", false);
  const DevicePorts ports = ReplayPorts(config, operator_in, &source);
  RobotStack stack;
  algorithms::ReferenceMap map;
  // A run that had no reference map (an explore mission, a run without goals) localized on
  // nothing, whatever the config says.
  if (config.localization.enabled && meta.contains("reference_map")) {
    if (exec::Status s = RecordedLocalization(meta, args.log_path, &map, &stack); !s.ok()) {
      return Fail(2, s.message());
    }
  }
  stack.SetExplore(meta.value("mission", std::string()) == "explore");
  stack.SetOperatorInput(operator_in);
  if (exec::Status s = internal::BuildAndStart(config, ports, waypoints, &stack, &executive);
      !s.ok()) {
    return Fail(2, s.message());
  }
  exec::log::ReplayVerifier verifier(&source, &executive.bus());
  executive.AddObserver(&verifier);
  // --ros: what the replayed stack does, published as the run did (the log's goals came from it).
  ReplayRos ros;
  if (args.ros) {
    if (exec::Status s = AttachRos(config, meta, &executive, &ros); !s.ok()) {
      return Fail(2, s.message());
    }
  }
  internal::Pacer pacer(args.PacedSpeed(), config.executive.frame_ms);
  const exec::Duration t0 = exec::MonotonicNow();
  int64_t shown = 0;
  while (source.LoadNextFrame()) {
    pacer.WaitFor(shown);
    executive.RunFrame();
    if (args.verify && !verifier.first_difference().empty()) break;
    if (++shown % 500 == 0) internal::Progress("replay", source.progress());
  }
  internal::Progress("replay", 1.0);
  SessionResult result;
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  result.run_hash = HashHex(executive.run_hash());
  const double simulated_s = static_cast<double>(result.frames) * config.executive.frame_ms * 1e-3;
  out << "replayed " << result.frames << " frames in " << result.wall_s << " s ("
      << (result.wall_s > 0 ? simulated_s / result.wall_s : 0.0) << "x real time)\n";
  result.exit_code = ReplayVerdict(args, source, verifier, result.run_hash, out);
  if (result.exit_code != 0) return result;
  out << "run_hash " << result.run_hash << "\n";
  return result;
}

}  // namespace toponav::app
