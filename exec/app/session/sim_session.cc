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

}  // namespace

exec::Status PrepareSimWorld(const SimArgs& args, hal::sim::Scenario* scenario,
                             hal::sim::World* world) {
  if (!args.scenario_path.empty()) {
    if (exec::Status s = hal::sim::LoadScenario(args.scenario_path, scenario); !s.ok()) return s;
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
  return hal::sim::CheckScenarioAgainstWorld(*scenario, *world, args.config.robot.radius_m);
}

namespace {

// Goals are given in the world frame; the drive works in the odom frame, which starts at the
// start pose.
std::vector<algorithms::Pose2d> GoalsInOdom(const hal::sim::Scenario& s) {
  std::vector<algorithms::Pose2d> out;
  for (const algorithms::Pose2d& g : s.goals) out.push_back(algorithms::Between(s.start, g));
  return out;
}

nlohmann::json PosesJson(const std::vector<algorithms::Pose2d>& poses) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : poses) j.push_back({p.x_m, p.y_m, p.yaw_rad});
  return j;
}

hal::sim::SimEnvironmentParams EnvironmentParamsFrom(const Config& c) {
  hal::sim::SimEnvironmentParams p;
  p.base = internal::SimParamsFrom(c);
  p.laser.noise_stddev_m = c.sim.laser_noise_stddev_m;
  p.laser.scan_every_frames = exec::FramesIn(exec::Milliseconds(100), c.executive.frame_ms);
  p.robot_radius_m = c.robot.radius_m;
  p.front = {c.robot.laser_front_x_m, c.robot.laser_front_y_m, c.robot.laser_front_yaw_rad};
  p.rear = {c.robot.laser_rear_x_m, c.robot.laser_rear_y_m, c.robot.laser_rear_yaw_rad};
  return p;
}

// Watches the navigation from outside the stack, against ground truth: the path driven and each
// goal's end pose.
class NavMeter final : public exec::FrameObserver {
 public:
  NavMeter(const exec::ChannelBus& bus, const hal::sim::SimEnvironment* sim,
           const std::vector<algorithms::Pose2d>& goals_world,
           const std::vector<algorithms::Pose2d>& goals_odom)
      : nav_(bus.Peek<tasks::NavStatusMsg>(tasks::kChannelNav)),
        odom_(bus.Peek<tasks::OdometryMsg>(tasks::kChannelOdom)),
        sim_(sim),
        goals_(goals_world),
        goals_odom_(goals_odom) {
    results_.resize(goals_.size());
    last_x_ = sim->pose().x_m;
    last_y_ = sim->pose().y_m;
  }
  void OnFrameEnd(int64_t, exec::Duration now, const std::vector<uint64_t>&) override {
    const hal::sim::SimPose& p = sim_->pose();
    path_m_ += std::hypot(p.x_m - last_x_, p.y_m - last_y_);
    last_x_ = p.x_m;
    last_y_ = p.y_m;
    if (!nav_.has_value()) return;
    const tasks::NavStatusMsg& st = nav_.value();
    while (ended_ < st.goal_index && ended_ < goals_.size()) {
      const algorithms::Pose2d& g = goals_[ended_];
      results_[ended_].end_s = exec::ToSeconds(now);
      results_[ended_].heading_error_rad = std::abs(algorithms::WrapAngle(p.yaw_rad - g.yaw_rad));
      results_[ended_].position_error_m = std::hypot(p.x_m - g.x_m, p.y_m - g.y_m);
      if (odom_.has_value()) {
        results_[ended_].heading_error_odom_rad =
            std::abs(algorithms::WrapAngle(odom_.value().yaw_rad - goals_odom_[ended_].yaw_rad));
      }
      last_end_s_ = exec::ToSeconds(now);
      ++ended_;
    }
  }
  std::vector<SessionResult::Goal> results_;
  double path_m_ = 0.0;
  double last_end_s_ = 0.0;
  size_t ended_ = 0;

 private:
  exec::Reader<tasks::NavStatusMsg> nav_;
  exec::Reader<tasks::OdometryMsg> odom_;
  const hal::sim::SimEnvironment* sim_;
  std::vector<algorithms::Pose2d> goals_;
  std::vector<algorithms::Pose2d> goals_odom_;
  double last_x_ = 0.0, last_y_ = 0.0;
};

// The map-frame estimate against ground truth, every frame once the EKF publishes.
class LocMeter final : public exec::FrameObserver {
 public:
  LocMeter(const exec::ChannelBus& bus, const hal::sim::SimEnvironment* sim)
      : pose_(bus.Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose)), sim_(sim) {}
  void OnFrameEnd(int64_t, exec::Duration, const std::vector<uint64_t>&) override {
    if (!pose_.has_value()) return;
    const tasks::MapPoseMsg& m = pose_.value();
    const hal::sim::SimPose& p = sim_->pose();
    error_m_.Add(std::hypot(m.x_m - p.x_m, m.y_m - p.y_m));
    error_rad_.Add(std::abs(algorithms::WrapAngle(m.yaw_rad - p.yaw_rad)));
    last_ = m;
  }
  struct Series {
    double sum = 0.0, max = 0.0;
    int64_t n = 0;
    void Add(double v) {
      sum += v;
      max = std::max(max, v);
      ++n;
    }
    double Mean() const { return n > 0 ? sum / static_cast<double>(n) : 0.0; }
  };
  nlohmann::json Json() const {
    return {{"error_m_mean", error_m_.Mean()},
            {"error_m_max", error_m_.max},
            {"error_rad_mean", error_rad_.Mean()},
            {"error_rad_max", error_rad_.max},
            {"fused", last_.fused},
            {"gated", last_.gated},
            {"invalid", last_.invalid},
            {"degraded_at_end", last_.degraded}};
  }
  Series error_m_, error_rad_;

 private:
  exec::Reader<tasks::MapPoseMsg> pose_;
  const hal::sim::SimEnvironment* sim_;
  tasks::MapPoseMsg last_;
};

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
  if (exec::Status s = PrepareSimWorld(args, &scenario, &world); !s.ok()) {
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

  std::unique_ptr<exec::log::Recorder> recorder;
  DevicePorts ports{sim.base_port(), sim.front_laser_port(), sim.rear_laser_port(),
                    sim.camera_port()};
  const std::string bag_path = args.out_dir + "/run.bag";
  if (!config.devices.lasers_enabled) ports.laser_front = ports.laser_rear = nullptr;
  if (!config.devices.camera_enabled) ports.camera = nullptr;
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    recorder = internal::OpenRecording(bag_path, config, &ports, &s);
    if (!recorder) {
      spdlog::error("{}", s.message());
      result.exit_code = 2;
      return result;
    }
  }
  const std::vector<algorithms::Pose2d> waypoints = GoalsInOdom(scenario);
  RobotStack stack;
  // Localization's reference nodes: a survey along the tour (the map frame is the world's).
  algorithms::ReferenceMap map;
  if (config.localization.enabled && !scenario.goals.empty()) {
    map = SurveyReferenceMap(world.grid, scenario, config.localization.node_spacing_m,
                             config.robot.radius_m, config.executive.seed);
    stack.SetLocalization(&map, scenario.start);
    if (scenario.has_route_to) stack.SetRoute(scenario.route_to);
  }
  if (exec::Status s = internal::BuildAndStart(config, ports, waypoints, &stack, &executive);
      !s.ok()) {
    spdlog::error("{}", s.message());
    result.exit_code = 2;
    return result;
  }
  const double duration_s = args.duration_s > 0           ? args.duration_s
                            : !args.scenario_path.empty() ? scenario.time_limit_s
                                                          : config.sim.duration_s;
  const int frame_ms = config.executive.frame_ms;
  const auto frames = static_cast<int64_t>(std::llround(duration_s * 1000.0 / frame_ms));
  const int every = exec::FramesIn(exec::Milliseconds(100), frame_ms);  // 10 Hz telemetry
  Telemetry telemetry(executive.bus(), recorder.get(), &sim, scenario.start, every,
                      static_cast<size_t>(frames / every + 2));
  executive.AddObserver(&telemetry);
  std::unique_ptr<LocMeter> loc_meter;
  if (!map.empty()) {
    loc_meter = std::make_unique<LocMeter>(executive.bus(), &sim);
    executive.AddObserver(loc_meter.get());
  }
  std::unique_ptr<NavMeter> nav_meter;
  if (stack.nav() != nullptr) {
    // A routed run's goals come from the planner at run time; its outcome is summarised apart.
    const bool routed = stack.nav()->routed();
    nav_meter = std::make_unique<NavMeter>(
        executive.bus(), &sim, routed ? std::vector<algorithms::Pose2d>{} : scenario.goals,
        routed ? std::vector<algorithms::Pose2d>{} : waypoints);
    executive.AddObserver(nav_meter.get());
  }
  if (recorder) {
    executive.AddObserver(recorder.get());
    nlohmann::json meta = internal::MetaJson(config, "sim", executive);
    meta["waypoints_odom"] = PosesJson(waypoints);
    if (!map.empty()) {
      meta["reference_map"] = ReferenceMapJson(map);
      meta["map_start"] = {scenario.start.x_m, scenario.start.y_m, scenario.start.yaw_rad};
      if (scenario.has_route_to) {
        meta["route_to"] = {scenario.route_to.x_m, scenario.route_to.y_m,
                            scenario.route_to.yaw_rad};
      }
    }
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
  while (done < frames && (args.stop == nullptr || !args.stop->load())) {
    const int64_t n = std::min(step, frames - done);
    for (int64_t i = 0; i < n && settle != 0; ++i) {
      executive.RunFrame();
      if (settle > 0) --settle;
      const tasks::NavTask* nt = stack.nav();
      const size_t total = nt == nullptr ? 0 : nt->routed() ? nt->goals_total() : waypoints.size();
      const bool all_ended = nt != nullptr ? total > 0 && nt->arrived() + nt->failed() == total
                                           : stack.waypoints_reached() == waypoints.size();
      if (settle < 0 && !waypoints.empty() && all_ended) {
        settle = exec::FramesIn(exec::Seconds(1.0), frame_ms);
      }
    }
    done += n;
    if (!args.quiet)
      internal::Progress("sim", static_cast<double>(done) / static_cast<double>(frames));
    if (settle == 0) break;
  }
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.frames = executive.frame_stats().frames;
  result.run_hash = HashHex(executive.run_hash());
  result.collisions = sim.collisions();
  result.goals_total = waypoints.size();
  result.goals_reached = stack.waypoints_reached();

  nlohmann::json summary = internal::SummaryJson(executive, "sim", result.wall_s);
  summary["devices"] = internal::DeviceHealthJson(stack);
  summary["duration_s"] = static_cast<double>(result.frames) * frame_ms * 1e-3;
  summary["seed"] = config.executive.seed;
  summary["config"] = config.source;
  summary["world"] = world.source;
  summary["scenario"] = scenario.source;
  summary["collisions"] = result.collisions;
  summary["goals_total"] = result.goals_total;
  summary["goals_reached"] = result.goals_reached;
  summary["obstacles_appeared"] = sim.obstacles_appeared();
  if (loc_meter) {
    summary["localization"] = loc_meter->Json();
    result.loc_error_m_mean = loc_meter->error_m_.Mean();
    result.loc_error_rad_mean = loc_meter->error_rad_.Mean();
  }
  if (stack.nav() != nullptr && stack.nav()->routed()) {
    const tasks::NavTask* nt = stack.nav();
    nlohmann::json outcomes = nlohmann::json::array();
    for (const tasks::GoalResult& g : nt->results())
      outcomes.push_back(tasks::GoalOutcomeName(g.outcome));
    const auto& p = sim.pose();
    summary["route"] = {
        {"route_to", {scenario.route_to.x_m, scenario.route_to.y_m, scenario.route_to.yaw_rad}},
        {"goals_planned", nt->goals_total()},
        {"goals_arrived", nt->arrived()},
        {"outcomes", outcomes},
        {"final_position_error_m",
         std::hypot(p.x_m - scenario.route_to.x_m, p.y_m - scenario.route_to.y_m)},
        {"final_heading_error_rad",
         std::abs(algorithms::WrapAngle(p.yaw_rad - scenario.route_to.yaw_rad))},
        {"path_length_m", nav_meter ? nav_meter->path_m_ : 0.0}};
    result.goals_total = nt->goals_total();
    result.goals_reached = nt->arrived();
  }
  result.controller = ToString(config.nav.controller);
  result.path_length_m = nav_meter ? nav_meter->path_m_ : 0.0;
  if (stack.nav() != nullptr) {
    result.goals = nav_meter->results_;
    for (size_t i = 0; i < result.goals.size(); ++i) {
      result.goals[i].outcome = tasks::GoalOutcomeName(stack.nav()->results()[i].outcome);
    }
    result.nav_time_s = nav_meter->ended_ == waypoints.size()
                            ? nav_meter->last_end_s_
                            : static_cast<double>(result.frames) * frame_ms * 1e-3;
    for (size_t i = 0; i < executive.table().size(); ++i) {
      if (executive.table()[i].name != "drive") continue;
      const exec::Histogram& h = executive.task_stats()[i].cpu_ns;
      result.drive_cpu_us_p50 = static_cast<double>(h.Percentile(0.5)) / 1000.0;
      result.drive_cpu_us_p99 = static_cast<double>(h.Percentile(0.99)) / 1000.0;
    }
    nlohmann::json goals = nlohmann::json::array();
    for (const SessionResult::Goal& g : result.goals) {
      goals.push_back({{"outcome", g.outcome},
                       {"end_s", g.end_s},
                       {"heading_error_rad", g.heading_error_rad},
                       {"heading_error_odom_rad", g.heading_error_odom_rad},
                       {"position_error_m", g.position_error_m}});
    }
    summary["navigation"] = {{"controller", result.controller},
                             {"time_s", result.nav_time_s},
                             {"path_length_m", result.path_length_m},
                             {"goals", goals}};
  }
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
  report::PictureInput picture;
  picture.title = "toponav sim: " + world.source + ", " + std::to_string(result.frames) +
                  " frames, " + std::to_string(result.goals_reached) + "/" +
                  std::to_string(result.goals_total) + " goals, " +
                  std::to_string(result.collisions) + " collisions";
  picture.world = &sim.world();
  picture.track = &track;
  picture.laser_points = &telemetry.laser_points();
  picture.goals = scenario.goals;
  picture.has_truth = true;
  for (const hal::sim::SimObstacle& o : scenario.obstacles) {
    if (o.appear_s > static_cast<double>(result.frames) * frame_ms * 1e-3) continue;
    if (o.circle) {
      picture.appeared.push_back({o.x_m, o.y_m, o.r_m});
    } else if (!o.polygon.empty()) {
      double cx = 0.0, cy = 0.0, r = 0.0;
      for (const auto& v : o.polygon) cx += v.x_m, cy += v.y_m;
      cx /= static_cast<double>(o.polygon.size());
      cy /= static_cast<double>(o.polygon.size());
      for (const auto& v : o.polygon) r = std::max(r, std::hypot(v.x_m - cx, v.y_m - cy));
      picture.appeared.push_back({cx, cy, r});
    }
  }
  if (const tasks::NavTask* nav = stack.nav(); nav != nullptr) {
    // The controller's frame -> world: through the start pose from odom; the map frame is the
    // world's.
    const algorithms::Pose2d origin = nav->use_map_pose() ? algorithms::Pose2d{} : scenario.start;
    if (nav->reactive() != nullptr) {
      for (const algorithms::Disk& d : nav->reactive()->obstacles()) {
        const algorithms::Pose2d w = algorithms::Compose(origin, {d.x_m, d.y_m, 0.0});
        picture.disks.push_back({w.x_m, w.y_m, d.r_m});
      }
    }
    if (nav->astar_dwa() != nullptr) {
      for (const algorithms::Pose2d& q : nav->astar_dwa()->path()) {
        picture.path.push_back(algorithms::Compose(origin, {q.x_m, q.y_m, 0.0}));
      }
    }
  }
  std::string error;
  if (!report::WriteRunPng(args.out_dir + "/run.png", picture, &error)) spdlog::warn("{}", error);
  if (auto pano = executive.bus().Peek<tasks::PanoramaMsg>(tasks::kChannelPanorama);
      pano.has_value()) {
    if (!report::WritePanoramaPng(args.out_dir + "/panorama.png", pano.value(), &error))
      spdlog::warn("{}", error);
  }
  if (!internal::WriteJson(args.out_dir + "/summary.json", summary)) {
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

}  // namespace toponav::app
