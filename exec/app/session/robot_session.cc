#include "exec/app/session/session.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/robot_run.h"
#include "exec/app/session/ros_messages.h"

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

exec::Status PrepareMission(const RunArgs& given, RobotMission* m, RobotStack* stack) {
  RunArgs args = given;
  args.operator_goals = args.ros;  // a map run with --ros waits for goals from RViz
  stack->SetOperatorInput(args.ros);
  if (exec::Status s = LoadMissionMap(args, args.config, &m->loaded); !s.ok()) return s;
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

// The log's meta record and, on a map run, the map it localizes on (frame 0's records).
void WriteRecordingHead(const Config& config, RobotRun* run) {
  exec::log::Recorder& recorder = *run->recorder;
  run->executive->AddObserver(&recorder);
  recorder.SetEpochNs(run->epoch_ns);
  nlohmann::json meta = MetaJson(config, "robot", *run->executive);
  meta["bag_epoch_ns"] = run->epoch_ns;
  if (run->mission.explore) meta["mission"] = "explore";
  if (run->bridge) meta["operator"] = true;  // the operator stream is in the log
  if (run->mission.on_map) {
    const LoadedMap& l = run->mission.loaded;
    AddRouteMeta(l.reference, l.map_start, l.tour, l.edges, &meta);
    if (l.global_start) meta["global_start"] = true;
    meta["route_places"] = l.places;
  }
  recorder.WriteMeta(meta.dump());
  WriteStaticFrames(&recorder, config);
  std::vector<uint8_t> grid;
  if (run->mission.on_map &&
      MapGridMessage(run->mission.loaded.topo, config, run->epoch_ns, &grid)) {
    recorder.WriteTelemetry("/map", OccupancyGridType(), exec::Duration{0}, grid);
  }
}

// Telemetry, the ROS bridge's static frames and map, the device and global-start watches.
void AttachObservers(const Config& config, RobotRun* run) {
  exec::Executive& executive = *run->executive;
  run->telemetry = std::make_unique<Telemetry>(
      executive.bus(), run->recorder.get(), nullptr, algorithms::Pose2d{},
      exec::FramesIn(exec::Milliseconds(100), run->frame_ms), 1 << 16);
  run->telemetry->SetScanRange(0.02, config.explore.tau_max_m);
  run->telemetry->SetMounts(config);
  run->telemetry->SetExploring(run->stack.explore() != nullptr);
  executive.AddObserver(run->telemetry.get());
  // The bag's and ROS's stamps count from the wall clock now (the composition root may read it;
  // no task does), so ROS tools show the run at the time it was.
  run->epoch_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  run->telemetry->SetEpochNs(run->epoch_ns);
  if (run->bridge) {
    run->telemetry->SetBridge(run->bridge.get(), config, &executive, /*clock=*/false);
    PublishStaticFrames(run->bridge.get(), config, run->epoch_ns);
    if (run->mission.on_map)
      PublishMap(run->bridge.get(), run->mission.loaded.topo, config, run->epoch_ns);
  }
  run->watch = std::make_unique<DeviceWatch>(&run->stack);
  executive.AddObserver(run->watch.get());
  run->global_watch = std::make_unique<GlobalStartWatch>(&run->stack, run->frame_ms);
  if (run->mission.on_map) {
    run->loc_watch = std::make_unique<LocalizationWatch>(
        executive.bus(), config.localization.give_up_s, run->frame_ms);
    executive.AddObserver(run->loc_watch.get());
  }
  if (run->stack.global_loc() != nullptr) executive.AddObserver(run->global_watch.get());
  if (run->recorder) WriteRecordingHead(config, run);
}

// Devices, bridge, recording and stack, in that order; the executive started.
exec::Status OpenRobot(const RunArgs& args, RobotRun* run) {
  const Config& config = args.config;
  std::string error;
  // The base first: without it nothing else is worth starting.
  if (!run->devices.base.Open(&error)) {
    return exec::Status::Error("base: " + error + " (devices.base.port in " + config.source + ")");
  }
  // The bridge's threads (its own and roscpp's) start before the frame thread asks for
  // SCHED_FIFO, so they stay ordinary threads that the frames preempt.
  if (args.ros) {
    exec::Status s = exec::Status::Ok();
    run->bridge = StartBridge(config, !args.map_path.empty(), /*clock=*/false, &s);
    if (!run->bridge) return s;
  }
  run->realtime_refused = RequestRealtime(config.executive);
  if (exec::Status s = run->devices.OpenSensors(config, &run->ports); !s.ok()) return s;
  if (run->bridge) run->ports.operator_in = run->bridge->operator_stream();
  run->executive =
      std::make_unique<exec::Executive>(ExecutiveOptionsFrom(config), &run->clock, &run->meter);
  run->frame_ms = config.executive.frame_ms;
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    run->bag_path = args.out_dir + "/run.bag";
    run->recorder = OpenRecording(run->bag_path, config, {args.duration_s, args.record_if_space},
                                  &run->ports, &s);
    if (!s.ok()) return s;
  }
  if (exec::Status s = PrepareMission(args, &run->mission, &run->stack); !s.ok()) return s;
  if (exec::Status s = BuildAndStart(config, run->ports, {}, &run->stack, run->executive.get());
      !s.ok()) {
    return s;
  }
  AttachObservers(config, run);
  return exec::Status::Ok();
}

}  // namespace

// Where the run's frames start: a robot knows no world, only the map (or its odom frame).
std::string StartLine(const RobotRun& run) {
  if (!run.mission.on_map) {
    return "start: the odom frame's origin (no map); an explored map's frame is this odom frame";
  }
  if (run.mission.loaded.global_start) {
    return "start: on the map, found by the global start before anything moves; goals are in the "
           "map's frame";
  }
  const algorithms::Pose2d& p = run.mission.loaded.map_start;
  char line[160];
  std::snprintf(line, sizeof(line),
                "start: (%.3f m, %.3f m, %.3f rad) in the map (--map-start); goals are in the "
                "map's frame",
                p.x_m, p.y_m, p.yaw_rad);
  return line;
}

namespace {

// Until the duration, a signal, or 1 s after the mission ended (an exploration that finished, a
// tour whose goals all ended); then the base gets a zero velocity, whatever ended the run.
void RunFrames(const RunArgs& args, RobotRun* run) {
  const int64_t frames = args.duration_s > 0
                             ? static_cast<int64_t>(args.duration_s * 1000.0 / run->frame_ms)
                             : INT64_MAX;
  const int64_t settle_frames = exec::FramesIn(exec::Seconds(1.0), run->frame_ms);
  const exec::Duration t0 = exec::MonotonicNow();
  run->clock.Restart();  // frame 0 is now, not when the clock was built before start-up
  int64_t settle = -1;
  for (int64_t n = 0; n < frames && (args.stop == nullptr || !args.stop->load()); ++n) {
    run->executive->RunFrame();
    if (settle < 0 && MissionEnded(run->stack, 0, run->bridge != nullptr)) settle = settle_frames;
    if (run->loc_watch && run->loc_watch->gave_up()) break;  // it would drive blind
    if (settle > 0 && --settle == 0) break;
  }
  run->stack.base()->SendVelocity(0.0, 0.0);
  run->wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
}

}  // namespace
}  // namespace internal

SessionResult RunRobot(const RunArgs& args) {
  internal::RobotRun run(args.config);
  SessionResult result;
  if (exec::Status s = internal::OpenRobot(args, &run); !s.ok()) {
    spdlog::error("{}", s.message());
    if (run.stack.base() != nullptr) run.stack.base()->SendVelocity(0.0, 0.0);
    result.exit_code = 2;
    return result;
  }
  if (args.verbose) std::cout << exec::FormatTaskTable(run.executive->table()) << "\n";
  std::cout << internal::StartLine(run) << std::endl;
  internal::RunFrames(args, &run);
  result.exit_code = internal::FinishRobot(args, &run, &result);
  return result;
}

}  // namespace toponav::app
