#include "exec/app/session/session.h"
#include "exec/app/session/session_internal.h"

#include <sys/resource.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/mission_map.h"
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

hal::camera::UnwrapParams UnwrapFrom(const DeviceConfig& d) {
  return {d.camera_center_x_px, d.camera_center_y_px, d.camera_radius_min_px,
          d.camera_radius_max_px};
}

// The robot's devices: the Kobuki and the two lasers on serial ports, the camera through OpenCV.
struct RobotDevices {
  explicit RobotDevices(const DeviceConfig& d)
      : base(d.base_port, LibSerial::BaudRate::BAUD_115200),
        // USB CDC-ACM ignores the baud rate; 115200 also suits an RS-232 adapter set to it.
        front(d.laser_front_port, LibSerial::BaudRate::BAUD_115200, 25),
        rear(d.laser_rear_port, LibSerial::BaudRate::BAUD_115200, 25),
        camera(d.camera_index, UnwrapFrom(d)) {}
  hal::SerialStream base, front, rear;
  hal::camera::OpenCvCameraSource camera;

  // Opens the sensors the config enables (the base is opened first, on its own); the message
  // names the device and its config key.
  exec::Status OpenSensors(const Config& config, DevicePorts* ports) {
    std::string error;
    *ports = DevicePorts{&base, nullptr, nullptr};
    if (config.devices.lasers_enabled) {
      for (hal::SerialStream* laser : {&front, &rear}) {
        if (!laser->Open(&error)) {
          return exec::Status::Error("laser: " + error + " (devices.laser_*.port in " +
                                     config.source + ")");
        }
      }
      ports->laser_front = &front;
      ports->laser_rear = &rear;
    }
    if (config.devices.camera_enabled) {
      if (!camera.Start(&error)) {
        return exec::Status::Error(error + " (devices.camera in " + config.source +
                                   "; set enabled: false to run without it)");
      }
      ports->camera = &camera;
    }
    return exec::Status::Ok();
  }
};

// SCHED_FIFO and mlockall as the config asks; the reason when refused (empty when granted).
std::string RequestRealtime(const ExecutiveConfig& e) {
  const std::string refused = e.sched_fifo
                                  ? exec::RequestRealtime(e.priority, e.mlockall)
                                  : std::string("real-time scheduling disabled in the config");
  if (!refused.empty()) spdlog::warn("running without real-time guarantees: {}", refused);
  return refused;
}

// Says at once when a device that was connected is lost, and when it is back; counts the losses
// for summary.json and the end of the run. (A log line only on a change: no cost per frame.)
class DeviceWatch final : public exec::FrameObserver {
 public:
  explicit DeviceWatch(const RobotStack* stack) : stack_(stack) {}
  void OnFrameEnd(int64_t frame, exec::Duration, const std::vector<uint64_t>&) override {
    Check(0, stack_->base()->health().connected, frame);
    if (stack_->laser_front() != nullptr)
      Check(1, stack_->laser_front()->health().connected, frame);
    if (stack_->laser_rear() != nullptr) Check(2, stack_->laser_rear()->health().connected, frame);
  }
  static constexpr const char* kNames[3] = {"base", "laser_front", "laser_rear"};
  int losses(int i) const { return losses_[static_cast<size_t>(i)]; }
  bool connected(int i) const { return connected_[static_cast<size_t>(i)]; }

 private:
  void Check(int i, bool now, int64_t frame) {
    const size_t k = static_cast<size_t>(i);
    if (now == connected_[k]) return;
    connected_[k] = now;
    if (now) {
      if (seen_[k]) spdlog::warn("{}: back at frame {}", kNames[k], frame);
      seen_[k] = true;
    } else if (seen_[k]) {
      ++losses_[k];
      spdlog::error("{}: lost at frame {}: the robot is held until it is back", kNames[k], frame);
    }
  }
  const RobotStack* stack_;
  std::array<bool, 3> connected_{}, seen_{};
  std::array<int, 3> losses_{};
};

// A mission's map and goals, loaded before the stack is built.
struct RobotMission {
  bool explore = false;
  bool on_map = false;
  internal::LoadedMap loaded;
};

exec::Status PrepareMission(const RunArgs& given, RobotMission* m, RobotStack* stack) {
  RunArgs args = given;
  args.operator_goals = args.ros;  // a map run with --ros waits for goals from RViz
  stack->SetOperatorInput(args.ros);
  if (exec::Status s = internal::LoadMissionMap(args, args.config, &m->loaded); !s.ok()) return s;
  m->explore = args.mission == "explore";
  stack->SetExplore(m->explore);
  if (args.map_path.empty()) return exec::Status::Ok();
  m->on_map = true;
  stack->SetLocalization(&m->loaded.reference, m->loaded.map_start);
  stack->SetGlobalStart(m->loaded.global_start);
  stack->SetRouteEdges(m->loaded.edges);
  stack->SetRoutePlaces(m->loaded.places);
  stack->SetRoute(m->loaded.tour);
  return exec::Status::Ok();
}

SessionResult Fail(const std::string& message) {
  spdlog::error("{}", message);
  SessionResult result;
  result.exit_code = 2;
  return result;
}

}  // namespace

SessionResult RunRobot(const RunArgs& args) {
  const Config& config = args.config;
  std::error_code ec;
  std::filesystem::create_directories(args.out_dir, ec);
  RobotDevices devices(config.devices);
  DevicePorts ports;
  // The base first: without it nothing else is worth starting.
  std::string error;
  if (!devices.base.Open(&error)) {
    return Fail("base: " + error + " (devices.base.port in " + config.source + ")");
  }
  // The bridge's threads (its own and roscpp's) start before the frame thread asks for SCHED_FIFO,
  // so they stay ordinary threads that the frames preempt.
  std::unique_ptr<bridge::RosBridge> bridge;
  if (args.ros) {
    exec::Status s = exec::Status::Ok();
    bridge = internal::StartBridge(config, !args.map_path.empty(), /*clock=*/false, &s);
    if (!bridge) return Fail(s.message());
  }
  const std::string refused = RequestRealtime(config.executive);
  if (exec::Status s = devices.OpenSensors(config, &ports); !s.ok()) return Fail(s.message());
  if (bridge) ports.operator_in = bridge->operator_stream();
  exec::MonotonicClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(ExecutiveOptionsFrom(config), &clock, &meter);
  std::unique_ptr<exec::log::Recorder> recorder;
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    recorder = internal::OpenRecording(args.out_dir + "/run.bag", config, &ports, &s);
    if (!recorder) return Fail(s.message());
  }
  RobotStack stack;
  RobotMission mission;
  if (exec::Status s = PrepareMission(args, &mission, &stack); !s.ok()) return Fail(s.message());
  if (exec::Status s = internal::BuildAndStart(config, ports, {}, &stack, &executive); !s.ok()) {
    return Fail(s.message());
  }
  const int frame_ms = config.executive.frame_ms;
  Telemetry telemetry(executive.bus(), recorder.get(), nullptr, {},
                      exec::FramesIn(exec::Milliseconds(100), frame_ms), 1 << 16);
  telemetry.SetScanRange(0.02, config.explore.tau_max_m);
  telemetry.SetMounts(config);
  executive.AddObserver(&telemetry);
  // The bag's and ROS's stamps count from the wall clock now (the composition root may read it; no
  // task does), so ROS tools show the run at the time it was.
  const int64_t epoch_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  telemetry.SetEpochNs(epoch_ns);
  if (bridge) {
    telemetry.SetBridge(bridge.get(), config, &executive, /*clock=*/false);
    internal::PublishStaticFrames(bridge.get(), config, epoch_ns);
    if (mission.on_map) internal::PublishMap(bridge.get(), mission.loaded.topo, config, epoch_ns);
  }
  DeviceWatch watch(&stack);
  executive.AddObserver(&watch);
  internal::GlobalStartWatch global_watch(&stack, frame_ms);  // said at once, and at the end
  if (stack.global_loc() != nullptr) executive.AddObserver(&global_watch);
  if (recorder) {
    executive.AddObserver(recorder.get());
    recorder->SetEpochNs(epoch_ns);
    nlohmann::json meta = internal::MetaJson(config, "robot", executive);
    meta["bag_epoch_ns"] = epoch_ns;
    if (mission.explore) meta["mission"] = "explore";
    if (bridge) meta["operator"] = true;  // the operator stream is in the log
    if (mission.on_map) {
      const internal::LoadedMap& l = mission.loaded;
      internal::AddRouteMeta(l.reference, l.map_start, l.tour, l.edges, &meta);
      if (l.global_start) meta["global_start"] = true;
      meta["route_places"] = l.places;
    }
    recorder->WriteMeta(meta.dump());
    std::vector<uint8_t> grid;  // the map the run localizes on, once (frame 0's records)
    if (mission.on_map && internal::MapGridMessage(mission.loaded.topo, config, epoch_ns, &grid)) {
      recorder->WriteTelemetry("/map", OccupancyGridType(), exec::Duration{0}, grid);
    }
  }
  std::cout << exec::FormatTaskTable(executive.table()) << "\n";
  const int64_t frames =
      args.duration_s > 0 ? static_cast<int64_t>(args.duration_s * 1000.0 / frame_ms) : INT64_MAX;
  const exec::Duration t0 = exec::MonotonicNow();
  clock.Restart();  // frame 0 is now, not when the clock was built before start-up
  executive.Run(frames, args.stop);
  // Safe stop: whatever ended the run, the base gets a zero velocity.
  stack.base()->SendVelocity(0.0, 0.0);
  SessionResult result;
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  nlohmann::json summary = internal::SummaryJson(executive, "robot", result.wall_s);
  summary["devices"] = internal::DeviceHealthJson(stack);
  if (nlohmann::json k = internal::KeyframesJson(stack); !k.is_null()) {
    summary["localization"] = {{"keyframes", std::move(k)}};
  }
  for (int i = 0; i < 3; ++i) {
    const char* name = DeviceWatch::kNames[i];
    if (!summary["devices"].contains(name)) continue;
    summary["devices"][name]["losses"] = watch.losses(i);
    if (watch.losses(i) > 0 || !watch.connected(i)) {
      spdlog::warn("{}: lost {} time(s) during the run, {} at its end", name, watch.losses(i),
                   watch.connected(i) ? "connected" : "not connected");
    }
  }
  if (stack.route_planner() != nullptr)
    summary["route_hierarchy"] = internal::RouteHierarchyJson(stack);
  if (stack.global_loc() != nullptr) {
    summary["global_start"] = global_watch.Json();
    if (global_watch.rejected() && !stack.localized()) {  // no operator pose came either
      spdlog::error("{}", global_watch.message());
      result.exit_code = 2;
    }
  }
  summary["duration_s"] = static_cast<double>(result.frames) * frame_ms * 1e-3;
  summary["realtime_refused"] = refused;
  if (bridge) {
    bridge->Stop();
    summary["ros"] = internal::BridgeJson(*bridge);
    internal::WriteBridgeTimings(*bridge, args.out_dir + "/ros_timing.csv");
  }
  const exec::Duration end = exec::Milliseconds(result.frames * frame_ms);
  const bool save = !args.save_map_path.empty();
  if (stack.explore() != nullptr && (save || recorder)) {
    // Built once the base is stopped: a file write has no place between real-time frames.
    stack.mutable_explore()->FinishPoseGraph();
    stack.mutable_explore()->FinishPlaces();
    const algorithms::TopoMap m = mapfile::MissionMap(*stack.explore(), config, nullptr);
    std::vector<uint8_t> grid;  // the explored grid, once
    if (recorder && internal::MapGridMessage(m, config, recorder->BagTimeNs(end), &grid)) {
      recorder->WriteFinal("/map", OccupancyGridType(), end, grid);
    }
    const exec::Status s = save ? mapfile::WriteMapFile(args.save_map_path, m) : exec::Status::Ok();
    if (save)
      summary["map"] = internal::SavedMapJson(args.save_map_path, m, s.ok() ? "" : s.message());
    if (!s.ok()) {
      spdlog::error("{}", s.message());
      result.exit_code = 1;
    } else if (save) {
      std::cout << internal::SavedMapLine(args.save_map_path, m) << "\n";
    }
  }
  if (recorder) recorder->Close(summary.dump(), end);
  internal::WriteJson(args.out_dir + "/summary.json", summary);
  report::PictureInput picture;
  picture.title = "toponav run: " + std::to_string(result.frames) + " frames";
  picture.track = &telemetry.track();
  picture.laser_points = &telemetry.laser_points();
  report::WriteRunPng(args.out_dir + "/run.png", picture, &error);
  std::cout << exec::FormatStatsTable(executive.table(), executive.task_stats(),
                                      executive.frame_stats());
  std::cout << "wrote " << args.out_dir << "/summary.json, " << args.out_dir << "/run.png"
            << (recorder ? ", " + args.out_dir + "/run.bag" : std::string()) << "\n";
  return result;
}

}  // namespace toponav::app
