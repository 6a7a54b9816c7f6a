#include "exec/app/session/session.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/robot_run.h"
#include "exec/app/session/ros_messages.h"
#include "exec/sampled_cpu_meter.h"

namespace toponav::app {
namespace internal {
namespace {

hal::camera::UnwrapParams UnwrapFrom(const DeviceConfig& d) {
  return {d.camera_center_x_px, d.camera_center_y_px, d.camera_radius_min_px,
          d.camera_radius_max_px};
}

}  // namespace

RobotDevices::RobotDevices(const DeviceConfig& d)
    : base(d.base_port, LibSerial::BaudRate::BAUD_115200),
      // USB CDC-ACM ignores the baud rate; 115200 also suits an RS-232 adapter set to it.
      front(d.laser_front_port, LibSerial::BaudRate::BAUD_115200, 25),
      rear(d.laser_rear_port, LibSerial::BaudRate::BAUD_115200, 25),
      camera(d.camera_index, UnwrapFrom(d)) {}

exec::Status RobotDevices::OpenSensors(const Config& config, DevicePorts* ports) {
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

void DeviceWatch::OnFrameEnd(int64_t frame, exec::Duration, const std::vector<uint64_t>&) {
  Check(0, stack_->base()->health().connected, frame);
  if (stack_->laser_front() != nullptr) Check(1, stack_->laser_front()->health().connected, frame);
  if (stack_->laser_rear() != nullptr) Check(2, stack_->laser_rear()->health().connected, frame);
}

void DeviceWatch::Check(int i, bool now, int64_t frame) {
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

namespace {

// SCHED_FIFO and mlockall as the config asks; the reason when refused (empty when granted).
std::string RequestRealtime(const ExecutiveConfig& e) {
  const std::string refused = e.sched_fifo
                                  ? exec::RequestRealtime(e.priority, e.mlockall)
                                  : std::string("real-time scheduling disabled in the config");
  if (!refused.empty()) spdlog::warn("running without real-time guarantees: {}", refused);
  return refused;
}

}  // namespace

exec::Status RobotSession::PrepareMission() {
  args_.operator_goals = args_.ros;  // a map run with --ros waits for goals from RViz
  run_.stack.SetOperatorInput(args_.ros);
  if (exec::Status s = LoadMissionMap(args_, args_.config, &run_.loaded); !s.ok()) return s;
  run_.explore = args_.mission == "explore";
  run_.stack.SetExplore(run_.explore);
  run_.on_map = !args_.map_path.empty();
  if (run_.on_map) UseLoadedMap(&run_);
  return exec::Status::Ok();
}

// Devices, bridge, recording and mission, in that order.
exec::Status RobotSession::Open() {
  const Config& config = args_.config;
  TakeCommonArgs(args_, &run_);
  std::string error;
  // The base first: without it nothing else is worth starting.
  if (!run_.devices.base.Open(&error)) {
    return exec::Status::Error("base: " + error + " (devices.base.port in " + config.source + ")");
  }
  // The bridge's threads (its own and roscpp's) start before the frame thread asks for
  // SCHED_FIFO, so they stay ordinary threads that the frames preempt.
  if (args_.ros) {
    exec::Status s = exec::Status::Ok();
    run_.bridge = StartBridge(config, !args_.map_path.empty(), /*clock=*/false, &s);
    if (!run_.bridge) return s;
  }
  run_.realtime_refused = RequestRealtime(config.executive);
  if (exec::Status s = run_.devices.OpenSensors(config, &run_.ports); !s.ok()) return s;
  if (run_.bridge) run_.ports.operator_in = run_.bridge->operator_stream();
  run_.meter = std::make_unique<exec::SampledCpuMeter>();
  run_.executive = std::make_unique<exec::Executive>(ExecutiveOptionsFrom(config), &run_.clock,
                                                     run_.meter.get());
  run_.frame_ms = config.executive.frame_ms;
  if (args_.record) {
    exec::Status s = exec::Status::Ok();
    run_.bag_path = args_.out_dir + "/run.bag";
    run_.recorder = OpenRecording(run_.bag_path, config, {args_.duration_s, args_.record_if_space},
                                  &run_.ports, &s);
    if (!s.ok()) return s;
  }
  return PrepareMission();
}

exec::Status RobotSession::Build() {
  return BuildAndStart(run_.config, run_.ports, {}, &run_.stack, run_.executive.get());
}

void RobotSession::Refused() {
  if (run_.stack.base() != nullptr) run_.stack.base()->SendVelocity(0.0, 0.0);
}

// Telemetry, the ROS bridge's static frames and map, the device and global-start watches.
exec::Status RobotSession::Attach() {
  // The bag's and ROS's stamps count from the wall clock now (the composition root may read it;
  // no task does), so ROS tools show the run at the time it was.
  run_.epoch_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  AttachCommon(&run_, nullptr, algorithms::Pose2d{}, 1 << 16);
  run_.watch = std::make_unique<DeviceWatch>(&run_.stack);
  run_.executive->AddObserver(run_.watch.get());
  if (run_.recorder) WriteRecordingHead(&run_, {{"bag_epoch_ns", run_.epoch_ns}});
  std::cout << StartLine(run_) << std::endl;
  return exec::Status::Ok();
}

// Where the run's frames start: a robot knows no world, only the map (or its odom frame).
std::string StartLine(const RobotRun& run) {
  if (!run.on_map) {
    return "start: the odom frame's origin (no map); an explored map's frame is this odom frame";
  }
  if (run.loaded.global_start) {
    return "start: on the map, found by the global start before anything moves; goals are in the "
           "map's frame";
  }
  const algorithms::Pose2d& p = run.loaded.map_start;
  char line[160];
  std::snprintf(line, sizeof(line),
                "start: (%.3f m, %.3f m, %.3f rad) in the map (--map-start); goals are in the "
                "map's frame",
                p.x_m, p.y_m, p.yaw_rad);
  return line;
}

// Until the duration, a signal, or 1 s after the mission ended (an exploration that finished, a
// tour whose goals all ended); then the base gets a zero velocity, whatever ended the run.
void RobotSession::Run() {
  const int64_t frames = args_.duration_s > 0
                             ? static_cast<int64_t>(args_.duration_s * 1000.0 / run_.frame_ms)
                             : INT64_MAX;
  const int64_t settle_frames = exec::FramesIn(exec::Seconds(1.0), run_.frame_ms);
  run_.clock.Restart();  // frame 0 is now, not when the clock was built before start-up
  int64_t settle = -1;
  for (int64_t n = 0; n < frames && (args_.stop == nullptr || !args_.stop->load()); ++n) {
    run_.executive->RunFrame();
    if (settle < 0 && MissionEnded(run_.stack, 0, run_.bridge != nullptr)) settle = settle_frames;
    if (run_.loc_watch && run_.loc_watch->gave_up()) break;  // it would drive blind
    if (settle > 0 && --settle == 0) break;
  }
  run_.stack.base()->SendVelocity(0.0, 0.0);
  FinishExploration(&run_);  // after the base is stopped, outside the frames
}

}  // namespace internal

SessionResult RunRobot(const RunArgs& args) {
  internal::RobotSession session(args);
  return internal::RunSession(&session);
}

}  // namespace toponav::app
