#include "exec/app/session/session.h"
#include "exec/app/session/session_core.h"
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

// --ros: the telemetry that publishes the replayed stack on the bridge, as the run did (the
// log's goals came from it), stamped from the run's own epoch (a robot's log counts from the
// wall clock when it was recorded).
exec::Status AttachRos(internal::SessionCore* core, const nlohmann::json& meta) {
  exec::Status s = exec::Status::Ok();
  core->bridge = internal::StartBridge(core->config, /*on_map=*/false, /*clock=*/true, &s);
  if (!core->bridge) return s;
  exec::Executive& executive = *core->executive;
  const int every = exec::FramesIn(exec::Milliseconds(100), core->frame_ms);
  core->telemetry = std::make_unique<Telemetry>(executive.bus(), nullptr, nullptr,
                                                algorithms::Pose2d{}, every, 1 << 12);
  core->telemetry->SetScanRange(0.02, core->config.explore.tau_max_m);
  core->epoch_ns = meta.value("bag_epoch_ns", exec::log::Recorder::kFixedEpochNs);
  core->telemetry->SetEpochNs(core->epoch_ns);
  core->telemetry->SetBridge(core->bridge.get(), core->config, &executive, /*clock=*/true);
  executive.AddObserver(core->telemetry.get());
  internal::PublishStaticFrames(core->bridge.get(), core->config, core->epoch_ns);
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

// `toponav replay`: the log's streams in place of devices, the stack rebuilt from its meta
// record; no outputs, its verdict is whether the replay matched the log.
class ReplaySession final : public internal::SessionKind {
 public:
  explicit ReplaySession(const ReplayArgs& args)
      : args_(args), out_(args.quiet ? &null_stream_ : &std::cout) {}
  internal::SessionCore& core() override { return core_; }

  // The log, its meta record, the recorded config, the executive over the log's streams.
  exec::Status Open() override {
    if (exec::Status s = source_.Open(args_.log_path); !s.ok()) return s;
    meta_ = nlohmann::json::parse(source_.meta_json(), nullptr, false);
    if (exec::Status s = RecordedConfig(meta_, args_.log_path, &core_.config); !s.ok()) return s;
    for (const TelemetryTopic& t : kTelemetryTopics) source_.ExpectTopic(t.topic, t.type());
    core_.frame_ms = core_.config.executive.frame_ms;
    core_.executive = std::make_unique<exec::Executive>(ExecutiveOptionsFrom(core_.config), &clock_,
                                                        core_.meter.get());
    core_.executive->SetEnvironment(&source_);
    return RecordedWaypoints(meta_, args_.log_path, &core_.waypoints);
  }

  // The stack as the run had it: its map, route, mission and operator input.
  exec::Status Build() override {
    const bool operator_in = meta_.value("operator", false);
    const DevicePorts ports = ReplayPorts(core_.config, operator_in, &source_);
    // A run that had no reference map (an explore mission, a run without goals) localized on
    // nothing, whatever the config says.
    if (core_.config.localization.enabled && meta_.contains("reference_map")) {
      if (exec::Status s = RecordedLocalization(meta_, args_.log_path, &map_, &core_.stack);
          !s.ok()) {
        return s;
      }
    }
    core_.stack.SetExplore(meta_.value("mission", std::string()) == "explore");
    core_.stack.SetOperatorInput(operator_in);
    return internal::BuildAndStart(core_.config, ports, core_.waypoints, &core_.stack,
                                   core_.executive.get());
  }

  // The verifier, and with --ros the bridge.
  exec::Status Attach() override {
    verifier_ = std::make_unique<exec::log::ReplayVerifier>(&source_, &core_.executive->bus());
    core_.executive->AddObserver(verifier_.get());
    return args_.ros ? AttachRos(&core_, meta_) : exec::Status::Ok();
  }

  void Run() override {
    internal::Pacer pacer(args_.PacedSpeed(), core_.frame_ms);
    int64_t shown = 0;
    while (source_.LoadNextFrame()) {
      pacer.WaitFor(shown);
      core_.executive->RunFrame();
      if (args_.verify && !verifier_->first_difference().empty()) break;
      if (++shown % 500 == 0) internal::Progress("replay", source_.progress());
    }
    internal::Progress("replay", 1.0);
  }

  int Finish(SessionResult* result) override {
    result->frames = core_.frames_run();
    result->run_hash = HashHex(core_.executive->run_hash());
    const double simulated_s = core_.Seconds(result->frames);
    *out_ << "replayed " << result->frames << " frames in " << result->wall_s << " s ("
          << (result->wall_s > 0 ? simulated_s / result->wall_s : 0.0) << "x real time)\n";
    const int code = ReplayVerdict(args_, source_, *verifier_, result->run_hash, *out_);
    if (code == 0) *out_ << "run_hash " << result->run_hash << "\n";
    return code;
  }

 private:
  ReplayArgs args_;
  std::ostream null_stream_{nullptr};
  std::ostream* out_;
  exec::log::ReplaySource source_;
  nlohmann::json meta_;
  exec::VirtualClock clock_;
  algorithms::ReferenceMap map_;  // the recorded reference map the stack localizes on
  internal::SessionCore core_{"replay"};
  std::unique_ptr<exec::log::ReplayVerifier> verifier_;
};

}  // namespace

SessionResult RunReplay(const ReplayArgs& args) {
  ReplaySession session(args);
  return internal::RunSession(&session);
}

}  // namespace toponav::app
