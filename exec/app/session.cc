#include "exec/app/session.h"

#include <sys/resource.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "exec/app/robot_stack.h"
#include "exec/app/ros_messages.h"
#include "exec/app/scenario_loader.h"
#include "exec/app/telemetry.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/recorder.h"
#include "exec/replay.h"
#include "hal/camera/opencv_camera.h"
#include "hal/serial/serial_stream.h"
#include "hal/sim/sim_environment.h"
#include "hal/sim/sim_kobuki.h"
#include "hal/sim/world_loader.h"

namespace toponav::app {
namespace {

constexpr size_t kMaxBaseBytesPerFrame = 1 << 16;
constexpr size_t kMaxCameraBytesPerFrame = 1 << 18;  // two encoded panoramas
std::atomic<bool> g_stop{false};

void OnSignal(int /*signal*/) { g_stop.store(true); }

hal::sim::SimKobukiParams SimParamsFrom(const Config& c) {
  hal::sim::SimKobukiParams p;
  p.max_speed_mps = c.robot.max_speed_mps;
  p.max_yaw_rate_radps = c.robot.max_yaw_rate_radps;
  p.max_accel_mps2 = c.robot.max_accel_mps2;
  p.max_yaw_accel_radps2 = c.robot.max_yaw_accel_radps2;
  p.wheel_base_m = c.robot.wheel_base_m;
  p.wheel_radius_m = c.robot.wheel_radius_m;
  p.ticks_per_rev = c.robot.ticks_per_rev;
  p.wheel_slip_stddev = c.sim.wheel_slip_stddev;
  p.gyro_noise_stddev_dps = c.sim.gyro_noise_stddev_dps;
  p.gyro_bias_dps = c.sim.gyro_bias_dps;
  p.frame_s = c.executive.frame_ms * 1e-3;
  return p;
}

nlohmann::json MetaJson(const Config& config, const std::string& mode,
                        const exec::Executive& executive) {
  nlohmann::json channels = nlohmann::json::array();
  for (const exec::ChannelBase* c : executive.bus().channels()) {
    channels.push_back(
        {{"name", c->name()}, {"producer", executive.bus().endpoints(c->name()).producer}});
  }
  return {{"toponav_version", "0.1.0"},
          {"mode", mode},
          {"config_source", config.source},
          {"config_yaml", config.text},
          {"seed", config.executive.seed},
          {"frame_ms", config.executive.frame_ms},
          {"channels", channels},
          {"task_table", exec::StatsToJson(executive.table(), executive.task_stats())}};
}

nlohmann::json SummaryJson(const exec::Executive& executive, const std::string& mode,
                           double wall_s) {
  const exec::FrameStats& f = executive.frame_stats();
  return {{"mode", mode},
          {"frames", f.frames},
          {"missed_frames", f.missed_frames},
          {"wall_s", wall_s},
          {"run_hash", HashHex(executive.run_hash())},
          {"lateness_us_p50", static_cast<double>(f.lateness_ns.Percentile(0.5)) / 1000.0},
          {"lateness_us_p99", static_cast<double>(f.lateness_ns.Percentile(0.99)) / 1000.0},
          {"lateness_us_max", static_cast<double>(f.lateness_ns.max()) / 1000.0},
          {"tasks", exec::StatsToJson(executive.table(), executive.task_stats())}};
}

bool WriteJson(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  return static_cast<bool>(out);
}

void Progress(const char* what, double fraction) {
  if (isatty(STDERR_FILENO) == 0) return;
  std::fprintf(stderr, "\r%s %5.1f %%", what, 100.0 * fraction);
  if (fraction >= 1.0) std::fprintf(stderr, "\n");
}

}  // namespace

std::string HashHex(uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

long PeakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

namespace {

// Spirals out from the grid's centre to the nearest cell with `clearance_m` free around it.
bool FindFreeSpot(const algorithms::OccupancyGrid& g, double clearance_m, algorithms::Pose2d* out) {
  const int cx = g.width() / 2, cy = g.height() / 2;
  const int max_r = std::max(g.width(), g.height());
  const int step = std::max(1, static_cast<int>(0.1 / g.resolution_m()));
  for (int r = 0; r < max_r; r += step) {
    for (int dy = -r; dy <= r; dy += step) {
      for (int dx = -r; dx <= r; dx += step) {
        if (std::max(std::abs(dx), std::abs(dy)) != r && r != 0) continue;
        const double x = g.origin_x_m() + (cx + dx + 0.5) * g.resolution_m();
        const double y = g.origin_y_m() + (cy + dy + 0.5) * g.resolution_m();
        if (!g.DiskOverlaps(x, y, clearance_m)) {
          *out = {x, y, 0.0};
          return true;
        }
      }
    }
  }
  return false;
}

// The simulated world of a run: the scenario (or an empty room) and its world.
exec::Status PrepareWorld(const SimArgs& args, hal::sim::Scenario* scenario,
                          hal::sim::World* world) {
  if (!args.scenario_path.empty()) {
    if (exec::Status s = LoadScenario(args.scenario_path, scenario); !s.ok()) return s;
  }
  if (!args.world_path.empty()) scenario->world_path = args.world_path;
  if (scenario->world_path.empty()) {
    // No world given: an empty 12 m x 12 m room with walls, the robot in the middle.
    *world = hal::sim::EmptyRoom();
    scenario->source = "(no scenario)";
    return exec::Status::Ok();
  }
  if (exec::Status s = hal::sim::LoadWorld(scenario->world_path, scenario->resolution_m, world);
      !s.ok()) {
    return s;
  }
  if (args.scenario_path.empty() && scenario->world_path.ends_with(".world")) {
    scenario->start = {-2.25, 3.0, M_PI / 2};  // the BARN challenge's start and goal
    scenario->goals = {{-2.25, 13.0, M_PI / 2}};
  } else if (args.scenario_path.empty()) {
    // A world without a scenario: start at the free spot nearest the world's centre.
    if (!FindFreeSpot(world->grid, args.config.robot.radius_m + 0.1, &scenario->start)) {
      return exec::Status::Error(scenario->world_path + ": no free spot for the robot");
    }
  }
  return CheckScenarioAgainstWorld(*scenario, *world, args.config.robot.radius_m);
}

// Goals are given in the world frame; the drive works in the odom frame, which starts at the
// start pose.
std::vector<algorithms::Pose2d> GoalsInOdom(const hal::sim::Scenario& s) {
  std::vector<algorithms::Pose2d> out;
  const double c = std::cos(s.start.yaw_rad), sn = std::sin(s.start.yaw_rad);
  for (const algorithms::Pose2d& g : s.goals) {
    const double dx = g.x_m - s.start.x_m, dy = g.y_m - s.start.y_m;
    out.push_back(
        {c * dx + sn * dy, -sn * dx + c * dy, algorithms::WrapAngle(g.yaw_rad - s.start.yaw_rad)});
  }
  return out;
}

nlohmann::json PosesJson(const std::vector<algorithms::Pose2d>& poses) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : poses) j.push_back({p.x_m, p.y_m, p.yaw_rad});
  return j;
}

hal::sim::SimEnvironmentParams EnvironmentParamsFrom(const Config& c) {
  hal::sim::SimEnvironmentParams p;
  p.base = SimParamsFrom(c);
  p.laser.noise_stddev_m = c.sim.laser_noise_stddev_m;
  p.laser.scan_every_frames = std::max(1, 100 / c.executive.frame_ms);
  p.robot_radius_m = c.robot.radius_m;
  p.front = {c.robot.laser_front_x_m, c.robot.laser_front_y_m, c.robot.laser_front_yaw_rad};
  p.rear = {c.robot.laser_rear_x_m, c.robot.laser_rear_y_m, c.robot.laser_rear_yaw_rad};
  return p;
}

}  // namespace

SessionResult RunSim(const SimArgs& args) {
  SessionResult result;
  Config config = args.config;
  std::error_code ec;
  std::filesystem::create_directories(args.out_dir, ec);
  if (ec) {
    spdlog::error("{}: cannot create output folder: {}", args.out_dir, ec.message());
    result.exit_code = 2;
    return result;
  }
  hal::sim::Scenario scenario;
  hal::sim::World world;
  if (exec::Status s = PrepareWorld(args, &scenario, &world); !s.ok()) {
    spdlog::error("{}", s.message());
    result.exit_code = 2;
    return result;
  }
  if (scenario.has_seed) config.executive.seed = scenario.seed;
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(ExecutiveOptionsFrom(config), &clock, &meter);
  hal::sim::SimEnvironment sim(EnvironmentParamsFrom(config), world.grid, scenario,
                               config.executive.seed);
  executive.SetEnvironment(&sim);

  std::unique_ptr<exec::Recorder> recorder;
  DevicePorts ports{sim.base_port(), sim.front_laser_port(), sim.rear_laser_port(),
                    sim.camera_port()};
  const std::string bag_path = args.out_dir + "/run.bag";
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    recorder = exec::Recorder::Open(bag_path, config.record.chunk_kb, &s);
    if (!recorder) {
      spdlog::error("{}", s.message());
      result.exit_code = 2;
      return result;
    }
    ports.base = recorder->Tap("base", ports.base, kMaxBaseBytesPerFrame);
    ports.laser_front = recorder->Tap("laser_front", ports.laser_front, kMaxBaseBytesPerFrame);
    ports.laser_rear = recorder->Tap("laser_rear", ports.laser_rear, kMaxBaseBytesPerFrame);
    if (config.devices.camera_enabled) {
      ports.camera = recorder->Tap("camera", ports.camera, kMaxCameraBytesPerFrame);
    }
  }
  if (!config.devices.lasers_enabled) ports.laser_front = ports.laser_rear = nullptr;
  if (!config.devices.camera_enabled) ports.camera = nullptr;
  const std::vector<algorithms::Pose2d> waypoints = GoalsInOdom(scenario);
  RobotStack stack;
  if (exec::Status s = stack.Build(config, ports, waypoints, &executive); !s.ok()) {
    spdlog::error("{}", s.message());
    result.exit_code = 2;
    return result;
  }
  if (exec::Status s = executive.Start(); !s.ok()) {
    spdlog::error("{}: {}", config.source, s.message());
    result.exit_code = 2;
    return result;
  }
  const double duration_s = args.duration_s > 0           ? args.duration_s
                            : !args.scenario_path.empty() ? scenario.time_limit_s
                                                          : config.sim.duration_s;
  const int frame_ms = config.executive.frame_ms;
  const auto frames = static_cast<int64_t>(std::llround(duration_s * 1000.0 / frame_ms));
  const int every = std::max(1, 100 / frame_ms);
  Telemetry telemetry(executive.bus(), recorder.get(), &sim, scenario.start, every,
                      static_cast<size_t>(frames / every + 2));
  executive.AddObserver(&telemetry);
  if (recorder) {
    executive.AddObserver(recorder.get());
    nlohmann::json meta = MetaJson(config, "sim", executive);
    meta["waypoints_odom"] = PosesJson(waypoints);
    meta["scenario"] = scenario.source;
    meta["world"] = world.source;
    recorder->WriteMeta(meta.dump());
  }
  if (!args.quiet) std::cout << exec::FormatTaskTable(executive.table()) << "\n";

  const exec::Duration t0 = exec::MonotonicNow();
  // Runs to the time limit, or 1 s past the last goal.
  const int64_t step = std::max<int64_t>(1, frames / 50);
  int64_t done = 0;
  int64_t settle = -1;
  while (done < frames && !g_stop.load()) {
    const int64_t n = std::min(step, frames - done);
    for (int64_t i = 0; i < n && settle != 0; ++i) {
      executive.RunFrame();
      if (settle > 0) --settle;
      if (settle < 0 && !waypoints.empty() && stack.waypoints_reached() == waypoints.size()) {
        settle = 1000 / frame_ms;
      }
    }
    done += n;
    if (!args.quiet) Progress("sim", static_cast<double>(done) / static_cast<double>(frames));
    if (settle == 0) break;
  }
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  result.run_hash = HashHex(executive.run_hash());
  result.collisions = sim.collisions();
  result.goals_total = waypoints.size();
  result.goals_reached = stack.waypoints_reached();

  nlohmann::json summary = SummaryJson(executive, "sim", result.wall_s);
  summary["duration_s"] = static_cast<double>(result.frames) * frame_ms * 1e-3;
  summary["seed"] = config.executive.seed;
  summary["config"] = config.source;
  summary["world"] = world.source;
  summary["scenario"] = scenario.source;
  summary["collisions"] = result.collisions;
  summary["goals_total"] = result.goals_total;
  summary["goals_reached"] = result.goals_reached;
  summary["obstacles_appeared"] = sim.obstacles_appeared();
  const auto& track = telemetry.track();
  if (!track.empty()) {
    summary["odom_final"] = {{"x_m", track.back().odom_x_m}, {"y_m", track.back().odom_y_m}};
    summary["truth_final"] = {
        {"x_m", sim.pose().x_m}, {"y_m", sim.pose().y_m}, {"yaw_rad", sim.pose().yaw_rad}};
  }
  summary["safety_stop_frames"] = telemetry.stop_frames();
  result.peak_rss_kb = PeakRssKb();
  summary["peak_rss_kb"] = result.peak_rss_kb;
  if (recorder) {
    recorder->Close(summary.dump(), exec::Milliseconds(result.frames * frame_ms));
    summary["log"] = bag_path;
    if (!recorder->status().ok()) {
      summary["log_error"] = recorder->status().message();
      spdlog::error("{}", recorder->status().message());
      result.exit_code = 1;
    }
  }
  PictureInput picture;
  picture.title = "toponav sim: " + world.source + ", " + std::to_string(result.frames) +
                  " frames, " + std::to_string(result.goals_reached) + "/" +
                  std::to_string(result.goals_total) + " goals, " +
                  std::to_string(result.collisions) + " collisions";
  picture.world = &sim.world();
  picture.track = &track;
  picture.laser_points = &telemetry.laser_points();
  picture.goals = scenario.goals;
  picture.has_truth = true;
  std::string error;
  if (!WriteRunPng(args.out_dir + "/run.png", picture, &error)) spdlog::warn("{}", error);
  if (auto pano = executive.bus().Peek<tasks::PanoramaMsg>(tasks::kChannelPanorama);
      pano.has_value()) {
    if (!WritePanoramaPng(args.out_dir + "/panorama.png", pano.value(), &error))
      spdlog::warn("{}", error);
  }
  if (!WriteJson(args.out_dir + "/summary.json", summary)) {
    spdlog::error("{}/summary.json: cannot write", args.out_dir);
    result.exit_code = 1;
  }
  if (!args.quiet) {
    std::cout << exec::FormatStatsTable(executive.table(), executive.task_stats(),
                                        executive.frame_stats());
    std::cout << "goals " << result.goals_reached << "/" << result.goals_total << ", collisions "
              << result.collisions << "\n";
    std::cout << "run_hash " << result.run_hash << "\n";
    std::cout << "wrote " << args.out_dir << "/summary.json, " << args.out_dir << "/run.png"
              << (recorder ? ", " + bag_path : std::string()) << "\n";
  }
  return result;
}

SessionResult RunReplay(const ReplayArgs& args) {
  SessionResult result;
  std::ostream null_stream(nullptr);
  std::ostream& out = args.quiet ? null_stream : std::cout;
  exec::ReplaySource source;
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
      if (!w.is_array() || w.size() != 3 || !w[0].is_number() || !w[1].is_number() ||
          !w[2].is_number()) {
        std::cerr << args.log_path << ": meta record has a malformed waypoint\n";
        result.exit_code = 2;
        return result;
      }
      waypoints.push_back({w[0].get<double>(), w[1].get<double>(), w[2].get<double>()});
    }
  }
  DevicePorts ports{source.Stream("base"), nullptr, nullptr};
  if (config.devices.lasers_enabled) {
    ports.laser_front = source.Stream("laser_front");
    ports.laser_rear = source.Stream("laser_rear");
  }
  if (config.devices.camera_enabled) ports.camera = source.Stream("camera");
  RobotStack stack;
  if (exec::Status s = stack.Build(config, ports, waypoints, &executive); !s.ok()) {
    std::cerr << s.message() << "\n";
    result.exit_code = 2;
    return result;
  }
  if (exec::Status s = executive.Start(); !s.ok()) {
    std::cerr << s.message() << "\n";
    result.exit_code = 2;
    return result;
  }
  exec::ReplayVerifier verifier(&source, &executive.bus());
  executive.AddObserver(&verifier);
  const exec::Duration t0 = exec::MonotonicNow();
  int64_t shown = 0;
  while (source.LoadNextFrame()) {
    executive.RunFrame();
    if (args.verify && !verifier.first_difference().empty()) break;
    if (++shown % 500 == 0) Progress("replay", source.progress());
  }
  Progress("replay", 1.0);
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
  std::unique_ptr<exec::Recorder> recorder;
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    recorder = exec::Recorder::Open(args.out_dir + "/run.bag", config.record.chunk_kb, &s);
    if (!recorder) {
      spdlog::error("{}", s.message());
      result.exit_code = 2;
      return result;
    }
    ports.base = recorder->Tap("base", ports.base, kMaxBaseBytesPerFrame);
    if (ports.laser_front != nullptr) {
      ports.laser_front = recorder->Tap("laser_front", ports.laser_front, kMaxBaseBytesPerFrame);
      ports.laser_rear = recorder->Tap("laser_rear", ports.laser_rear, kMaxBaseBytesPerFrame);
    }
    if (ports.camera != nullptr) {
      ports.camera = recorder->Tap("camera", ports.camera, kMaxCameraBytesPerFrame);
    }
  }
  RobotStack stack;
  if (exec::Status s = stack.Build(config, ports, {}, &executive); !s.ok()) {
    spdlog::error("{}", s.message());
    result.exit_code = 2;
    return result;
  }
  if (exec::Status s = executive.Start(); !s.ok()) {
    spdlog::error("{}: {}", config.source, s.message());
    result.exit_code = 2;
    return result;
  }
  Telemetry telemetry(executive.bus(), recorder.get(), nullptr, {}, 5, 1 << 16);
  executive.AddObserver(&telemetry);
  if (recorder) {
    executive.AddObserver(recorder.get());
    recorder->WriteMeta(MetaJson(config, "robot", executive).dump());
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::cout << exec::FormatTaskTable(executive.table()) << "\n";
  const int64_t frames =
      args.duration_s > 0
          ? static_cast<int64_t>(args.duration_s * 1000.0 / config.executive.frame_ms)
          : INT64_MAX;
  const exec::Duration t0 = exec::MonotonicNow();
  clock.Restart();  // frame 0 is now, not when the clock was built before start-up
  executive.Run(frames, &g_stop);
  // Safe stop: whatever ended the run, the base gets a zero velocity.
  stack.base()->SendVelocity(0.0, 0.0);
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  nlohmann::json summary = SummaryJson(executive, "robot", result.wall_s);
  summary["duration_s"] = static_cast<double>(result.frames) * config.executive.frame_ms * 1e-3;
  summary["realtime_refused"] = refused;
  if (recorder)
    recorder->Close(summary.dump(), exec::Milliseconds(result.frames * config.executive.frame_ms));
  WriteJson(args.out_dir + "/summary.json", summary);
  PictureInput picture;
  picture.title = "toponav run: " + std::to_string(result.frames) + " frames";
  picture.track = &telemetry.track();
  picture.laser_points = &telemetry.laser_points();
  WriteRunPng(args.out_dir + "/run.png", picture, &error);
  std::cout << exec::FormatStatsTable(executive.table(), executive.task_stats(),
                                      executive.frame_stats());
  return result;
}

}  // namespace toponav::app
