// `toponav sim`: the simulated world's phases of the session skeleton (session_core.h). Its end
// (the truth's sections, pictures and table) is sim_finish.cc.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/mission_map.h"
#include "exec/app/session/ros_messages.h"
#include "exec/app/session/session.h"
#include "exec/app/session/sim_run.h"
#include "hal/sim/scenario_loader.h"
#include "hal/sim/sim_environment.h"

namespace toponav::app {
namespace internal {
namespace {

// Goals are given in the world frame; the drive works in the odom frame, which starts at the
// start pose.
std::vector<algorithms::Pose2d> GoalsInOdom(const hal::sim::Scenario& s) {
  std::vector<algorithms::Pose2d> out;
  for (const algorithms::Pose2d& g : s.goals) out.push_back(algorithms::Between(s.start, g));
  return out;
}

hal::sim::SimEnvironmentParams EnvironmentParamsFrom(const Config& c) {
  hal::sim::SimEnvironmentParams p;
  p.base = SimParamsFrom(c);
  p.laser.noise_stddev_m = c.sim.laser_noise_stddev_m;
  p.laser.scan_every_frames = exec::FramesIn(exec::Milliseconds(100), c.executive.frame_ms);
  p.robot_radius_m = c.robot.radius_m;
  p.front = {c.robot.laser_front_x_m, c.robot.laser_front_y_m, c.robot.laser_front_yaw_rad};
  p.rear = {c.robot.laser_rear_x_m, c.robot.laser_rear_y_m, c.robot.laser_rear_yaw_rad};
  return p;
}

// The scenario's `mission:` block, unless the command line gave a mission of its own.
SimArgs WithScenarioMission(const SimArgs& given, const hal::sim::ScenarioMission& m) {
  SimArgs args = given;
  const bool cli_mission = !given.mission.empty() || !given.map_path.empty() ||
                           !given.goals_path.empty() || given.has_route_to ||
                           !given.save_map_path.empty() || given.has_map_start;
  if (cli_mission || !m.present) return args;
  if (m.kind == "explore") {
    args.mission = "explore";
    if (!m.save_map.empty()) {
      const std::filesystem::path p(m.save_map);
      args.save_map_path = p.is_absolute() ? m.save_map : (given.out_dir / p).string();
    }
  } else {
    args.map_path = m.map;
    args.goals_path = m.goals;
    args.has_route_to = m.has_route_to;
    args.route_to = m.route_to;
    args.has_map_start = m.has_map_start;
    args.map_start = m.map_start;
  }
  return args;
}

// How long the run lasts: --duration-s, a scenario's (or BARN's) time limit, or the config's.
double DurationS(const SimArgs& args, const SimRun& run) {
  const bool limited =
      !run.explore && (!args.scenario_path.empty() || IsBarnRun(args, run.scenario));
  return args.duration_s > 0 ? args.duration_s
         : limited           ? run.scenario.time_limit_s
         : run.explore       ? run.config.explore.sim_duration_s
                             : run.config.sim.duration_s;
}

}  // namespace

// With --map: the saved map as localization's reference map, the goals (or route_to) from the
// map frame, and the simulated robot placed where the map says it starts. The map frame's place
// in the simulated world is the map's world origin (the exploring run's simulator wrote it), or,
// when --start is given, what makes --start and --map-start the same place; it is used to place
// the simulated robot and to measure, never by the stack.
exec::Status SimSession::PrepareOnMap() {
  SimRun* run = &run_;
  const std::string& path = args_.map_path;
  if (exec::Status s = LoadMissionMap(args_, run->config, &run->loaded); !s.ok()) return s;
  if (path.empty()) return exec::Status::Ok();
  run->on_map = true;
  const LoadedMap& m = run->loaded;
  hal::sim::Scenario& sc = run->scenario;
  if (args_.has_start && m.global_start && m.topo.has_world_origin) {
    // The robot stands at --start in the world and finds itself on the map (global start).
    run->map_in_world = m.topo.world_origin;
  } else if (args_.has_start) {
    run->map_in_world = algorithms::Compose(sc.start, algorithms::Between(m.map_start, {}));
  } else if (m.topo.has_world_origin) {
    run->map_in_world = m.topo.world_origin;
    sc.start = algorithms::Compose(run->map_in_world, m.map_start);
  } else {
    return exec::Status::Error("--map " + path +
                               ": the map has no world origin (not from a simulated run): give "
                               "--start X,Y,YAW in the world");
  }
  sc.source = (args_.goals_path.empty() ? std::string("--route-to") : args_.goals_path) +
              " (map frame, placed in the world by the map's origin)";
  sc.goals.clear();  // routed, not driven directly: every goal in turn, route_to a tour of one
  sc.has_route_to = !m.tour.empty();  // none: the goals come from ROS
  if (sc.has_route_to) {
    run->route_to_map = m.tour.back();
    sc.route_to = algorithms::Compose(run->map_in_world, run->route_to_map);
  } else {
    sc.source = "goals from ROS (/move_base_simple/goal, map frame)";
  }
  for (const algorithms::Pose2d& g : m.tour) {
    run->tour_world.push_back(algorithms::Compose(run->map_in_world, g));
  }
  return hal::sim::CheckScenarioAgainstWorld(sc, run->world, run->config.robot.radius_m);
}

// The simulated devices, the bridge (--ros: the operator's stream too), the pacing.
exec::Status SimSession::OpenPorts() {
  hal::sim::SimEnvironment& sim = *run_.sim;
  const Config& config = run_.config;
  ports_ = DevicePorts{sim.base_port(), sim.front_laser_port(), sim.rear_laser_port(),
                       sim.camera_port()};
  if (!config.devices.lasers_enabled) ports_.laser_front = ports_.laser_rear = nullptr;
  if (!config.devices.camera_enabled) ports_.camera = nullptr;
  if (args_.ros) {
    exec::Status s = exec::Status::Ok();
    run_.bridge = StartBridge(config, run_.on_map, /*clock=*/true, &s);
    if (!run_.bridge) return s;
    ports_.operator_in = run_.bridge->operator_stream();
    run_.stack.SetOperatorInput(true);
  }
  run_.pacer = std::make_unique<Pacer>(args_.PacedSpeed(), config.executive.frame_ms);
  if (run_.pacer->on() && config.executive.sched_fifo) {
    // Paced to the wall clock, the frames ask for SCHED_FIFO as on the robot (after the bridge's
    // threads started, which stay ordinary); refused without the privilege, said once.
    const std::string refused =
        exec::RequestRealtime(config.executive.priority, config.executive.mlockall);
    if (!refused.empty()) spdlog::warn("paced without real-time guarantees: {}", refused);
  }
  return exec::Status::Ok();
}

exec::Status SimSession::Open() {
  std::error_code ec;
  std::filesystem::create_directories(args_.out_dir, ec);
  if (ec)
    return exec::Status::Error(args_.out_dir + ": cannot create output folder: " + ec.message());
  exec::Status world = PrepareSimWorld(args_, &run_.scenario, &run_.world);
  args_ = WithScenarioMission(args_, run_.scenario.mission);
  args_.operator_goals = args_.ros;
  if (!world.ok()) return world;
  TakeCommonArgs(args_, &run_);
  run_.quiet = args_.quiet;
  if (exec::Status s = PrepareOnMap(); !s.ok()) return s;
  Config& config = run_.config;
  if (run_.scenario.has_seed) config.executive.seed = run_.scenario.seed;
  run_.executive = std::make_unique<exec::Executive>(ExecutiveOptionsFrom(config), &run_.clock,
                                                     run_.meter.get());
  run_.sim = std::make_unique<hal::sim::SimEnvironment>(
      EnvironmentParamsFrom(config), run_.world.grid, run_.scenario, config.executive.seed);
  run_.executive->SetEnvironment(run_.sim.get());
  if (exec::Status s = PaintRooms(args_, &run_); !s.ok()) return s;
  if (exec::Status s = OpenPorts(); !s.ok()) return s;
  run_.explore = args_.mission == "explore";  // the options were checked by PrepareOnMap
  const double duration_s = DurationS(args_, run_);
  run_.frame_ms = config.executive.frame_ms;
  run_.frame_limit = static_cast<int64_t>(std::llround(duration_s * 1000.0 / run_.frame_ms));
  if (!args_.record) return exec::Status::Ok();
  exec::Status s = exec::Status::Ok();
  run_.bag_path = args_.out_dir + "/run.bag";
  run_.recorder =
      OpenRecording(run_.bag_path, config, {duration_s, args_.record_if_space}, &ports_, &s);
  return s;
}

exec::Status SimSession::Build() {
  if (run_.explore) {
    // Explore from nothing: no goals, no map, nothing from ground truth.
    run_.scenario.goals.clear();
    run_.scenario.has_route_to = false;
    run_.stack.SetExplore(true);
  }
  run_.waypoints = GoalsInOdom(run_.scenario);
  // The saved map: localize on it, route over the edges the exploring robot drove.
  if (run_.on_map) UseLoadedMap(&run_);
  return BuildAndStart(run_.config, ports_, run_.waypoints, &run_.stack, run_.executive.get());
}

// The common observers (telemetry, the watches, the log's head) and the meters against the truth.
exec::Status SimSession::Attach() {
  SimRun* run = &run_;
  exec::Executive& executive = *run->executive;
  const int every = exec::FramesIn(exec::Milliseconds(100), run->frame_ms);
  AttachCommon(run, run->sim.get(), run->scenario.start,
               static_cast<size_t>(run->frame_limit / every + 2));
  if (const tasks::PlannerTask* planner = run->stack.planner(); planner != nullptr && run->on_map) {
    run->tour_meter = std::make_unique<TourMeter>(planner, run->sim.get(), run->map_in_world);
    executive.AddObserver(run->tour_meter.get());
  }
  if (run->stack.laser_loc() != nullptr && run->stack.laser_loc()->keyframe_mode()) {
    // Keyframes: the map frame is the odom frame at the start, the start pose in the world.
    run->map_in_world = run->scenario.start;
  }
  if (!run->loaded.reference.empty() || run->stack.laser_loc() != nullptr) {
    run->loc_meter = std::make_unique<LocMeter>(executive.bus(), run->sim.get(), run->map_in_world);
    executive.AddObserver(run->loc_meter.get());
  }
  if (const tasks::NavTask* nav = run->stack.nav(); nav != nullptr) {
    // A routed run's goals come from the planner at run time; its outcome is summarised apart.
    const bool routed = nav->routed();
    run->nav_meter =
        std::make_unique<NavMeter>(executive.bus(), run->sim.get(),
                                   routed ? std::vector<algorithms::Pose2d>{} : run->scenario.goals,
                                   routed ? std::vector<algorithms::Pose2d>{} : run->waypoints);
    executive.AddObserver(run->nav_meter.get());
  }
  if (run->stack.explore() != nullptr) {
    run->explore_meter = std::make_unique<ExploreMeter>(
        executive.bus(), run->sim.get(), run->world.grid, run->scenario.start,
        run->config.explore.tau_max_m, run->config.robot.radius_m, run->frame_ms);
    executive.AddObserver(run->explore_meter.get());
  }
  if (!run->recorder) return exec::Status::Ok();
  nlohmann::json extra = {{"scenario", run->scenario.source}, {"world", run->world.source}};
  const algorithms::Pose2d& rt = run->route_to_map;
  if (run->on_map && run->scenario.has_route_to) extra["route_to"] = {rt.x_m, rt.y_m, rt.yaw_rad};
  WriteRecordingHead(run, extra);
  return exec::Status::Ok();
}

// Runs to the time limit, or 1 s past the last goal, or until *stop; progress on stderr.
void SimSession::Run() {
  SimRun* run = &run_;
  const int64_t step = std::max<int64_t>(1, run->frame_limit / 50);
  int64_t done = 0;
  int64_t settle = -1;
  size_t saved_nodes = 0;
  while (done < run->frame_limit && (args_.stop == nullptr || !args_.stop->load())) {
    const int64_t n = std::min(step, run->frame_limit - done);
    for (int64_t i = 0; i < n && settle != 0; ++i) {
      run->pacer->WaitFor(done + i);
      run->executive->RunFrame();
      if (settle > 0) --settle;
      const bool ended = MissionEnded(run->stack, run->waypoints.size(), false);
      // A rejected global start: the robot will not move, the run ends now (with ROS an
      // operator may still give the pose).
      if (run->global_watch && run->global_watch->rejected() && !run->bridge) settle = 0;
      if (run->loc_watch && run->loc_watch->gave_up()) settle = 0;  // it would drive blind
      // With ROS the goals keep coming: the run ends at its time limit (or Ctrl-C).
      if (settle < 0 && ended && !run->bridge) {
        settle = exec::FramesIn(exec::Seconds(1.0), run->frame_ms);
      }
    }
    done += n;
    SaveMapIfGrown(&saved_nodes);  // a crash loses at most the last 2 % of the run
    if (!args_.quiet) {
      Progress("sim", static_cast<double>(done) / static_cast<double>(run->frame_limit));
    }
    if (settle == 0) break;
  }
  // A pose graph job still in flight reaches the map after the last frame, so the run is the
  // same; then every node gets its place.
  FinishExploration(run);
  // The last save (even with no node since the previous one) is Finish's, after the summary.
}

// The explore mission's map file (--save-map) and, with --ros, /map: when nodes were added since
// the save that counted *saved_nodes (static_cast<size_t>(-1): whatever was added), atomically; a
// failed save keeps the previous file and sets map_error.
void SimSession::SaveMapIfGrown(size_t* saved_nodes) {
  SimRun* run = &run_;
  const tasks::ExploreTask* ex = run->stack.explore();
  const bool save = !args_.save_map_path.empty();
  if ((!save && !run->bridge) || ex == nullptr || ex->vantage() == nullptr) return;
  const size_t nodes = ex->map().complete_nodes();
  if (nodes == *saved_nodes) return;
  // The last save (after the frames) is the mission's map, already built.
  if (*saved_nodes == static_cast<size_t>(-1) && !run->explored.nodes.empty()) {
    run->saved_map = run->explored;
    run->saved_map.has_world_origin = true;
    run->saved_map.world_origin = run->scenario.start;
  } else {
    run->saved_map = mapfile::MissionMap(*ex, run->config, &run->scenario.start);
  }
  if (run->bridge) {  // /map and /toponav/topomap grow as the robot explores
    PublishMap(run->bridge.get(), run->saved_map, run->config,
               run->epoch_ns + exec::Milliseconds(run->frames_run() * run->frame_ms).count());
  }
  if (save) {
    const exec::Status s = mapfile::WriteMapFile(args_.save_map_path, run->saved_map);
    if (!s.ok()) {  // said once; the previous map file stays as it was
      if (s.message() != run->map_error)
        spdlog::error("{} (the previous map is kept)", s.message());
      run->map_error = s.message();
      return;
    }
    run->map_error.clear();
  }
  *saved_nodes = nodes;
}

}  // namespace internal

SessionResult RunSim(const SimArgs& args) {
  internal::SimSession session(args);
  return internal::RunSession(&session);
}

}  // namespace toponav::app
