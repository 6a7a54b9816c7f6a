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

SessionResult RunRobot(const RunArgs& args) {
  SessionResult result;
  const Config& config = args.config;
  std::error_code ec;
  std::filesystem::create_directories(args.out_dir, ec);
  hal::SerialStream serial(config.devices.base_port, LibSerial::BaudRate::BAUD_115200);
  std::string error;
  if (!serial.Open(&error)) {
    spdlog::error("base: {} (devices.base.port in {})", error, config.source);
    result.exit_code = 2;
    return result;
  }
  const std::string refused =
      config.executive.sched_fifo
          ? exec::RequestRealtime(config.executive.priority, config.executive.mlockall)
          : std::string("real-time scheduling disabled in the config");
  if (!refused.empty()) spdlog::warn("running without real-time guarantees: {}", refused);

  // USB CDC-ACM ignores the baud rate; 115200 also suits an RS-232 adapter set to it.
  hal::SerialStream front(config.devices.laser_front_port, LibSerial::BaudRate::BAUD_115200, 25);
  hal::SerialStream rear(config.devices.laser_rear_port, LibSerial::BaudRate::BAUD_115200, 25);
  DevicePorts ports{&serial, nullptr, nullptr};
  if (config.devices.lasers_enabled) {
    for (hal::SerialStream* laser : {&front, &rear}) {
      if (!laser->Open(&error)) {
        spdlog::error("laser: {} (devices.laser_*.port in {})", error, config.source);
        result.exit_code = 2;
        return result;
      }
    }
    ports.laser_front = &front;
    ports.laser_rear = &rear;
  }
  hal::camera::UnwrapParams unwrap{
      config.devices.camera_center_x_px, config.devices.camera_center_y_px,
      config.devices.camera_radius_min_px, config.devices.camera_radius_max_px};
  hal::camera::OpenCvCameraSource camera(config.devices.camera_index, unwrap);
  if (config.devices.camera_enabled) {
    if (!camera.Start(&error)) {
      spdlog::error("{} (devices.camera in {}; set enabled: false to run without it)", error,
                    config.source);
      result.exit_code = 2;
      return result;
    }
    ports.camera = &camera;
  }
  exec::MonotonicClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(ExecutiveOptionsFrom(config), &clock, &meter);
  std::unique_ptr<exec::log::Recorder> recorder;
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    recorder = internal::OpenRecording(args.out_dir + "/run.bag", config, &ports, &s);
    if (!recorder) {
      spdlog::error("{}", s.message());
      result.exit_code = 2;
      return result;
    }
  }
  RobotStack stack;
  if (exec::Status s = internal::BuildAndStart(config, ports, {}, &stack, &executive); !s.ok()) {
    spdlog::error("{}", s.message());
    result.exit_code = 2;
    return result;
  }
  const int telemetry_every = exec::FramesIn(exec::Milliseconds(100), config.executive.frame_ms);
  Telemetry telemetry(executive.bus(), recorder.get(), nullptr, {}, telemetry_every, 1 << 16);
  executive.AddObserver(&telemetry);
  if (recorder) {
    executive.AddObserver(recorder.get());
    recorder->WriteMeta(internal::MetaJson(config, "robot", executive).dump());
  }
  std::cout << exec::FormatTaskTable(executive.table()) << "\n";
  const int64_t frames =
      args.duration_s > 0
          ? static_cast<int64_t>(args.duration_s * 1000.0 / config.executive.frame_ms)
          : INT64_MAX;
  const exec::Duration t0 = exec::MonotonicNow();
  clock.Restart();  // frame 0 is now, not when the clock was built before start-up
  executive.Run(frames, args.stop);
  // Safe stop: whatever ended the run, the base gets a zero velocity.
  stack.base()->SendVelocity(0.0, 0.0);
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  nlohmann::json summary = internal::SummaryJson(executive, "robot", result.wall_s);
  summary["devices"] = internal::DeviceHealthJson(stack);
  summary["duration_s"] = static_cast<double>(result.frames) * config.executive.frame_ms * 1e-3;
  summary["realtime_refused"] = refused;
  if (recorder)
    recorder->Close(summary.dump(), exec::Milliseconds(result.frames * config.executive.frame_ms));
  internal::WriteJson(args.out_dir + "/summary.json", summary);
  report::PictureInput picture;
  picture.title = "toponav run: " + std::to_string(result.frames) + " frames";
  picture.track = &telemetry.track();
  picture.laser_points = &telemetry.laser_points();
  report::WriteRunPng(args.out_dir + "/run.png", picture, &error);
  std::cout << exec::FormatStatsTable(executive.table(), executive.task_stats(),
                                      executive.frame_stats());
  return result;
}

}  // namespace toponav::app
