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

#include "exec/app/datasets/floor_labels.h"
#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/mission_map.h"
#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/ros_messages.h"
#include "exec/app/session/sim_run.h"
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

using internal::SimRun;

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

// With --map: the saved map as localization's reference map, the goals (or route_to) from the
// map frame, and the simulated robot placed where the map says it starts. The map frame's place
// in the simulated world is the map's world origin (the exploring run's simulator wrote it), or,
// when --start is given, what makes --start and --map-start the same place; it is used to place
// the simulated robot and to measure, never by the stack.
exec::Status PrepareOnMap(const SimArgs& args, SimRun* run) {
  const std::string& path = args.map_path;
  internal::LoadedMap loaded;
  if (exec::Status s = internal::LoadMissionMap(args, run->config, &loaded); !s.ok()) return s;
  if (path.empty()) return exec::Status::Ok();
  run->on_map = true;
  run->topo = std::move(loaded.topo);
  run->map = std::move(loaded.reference);
  run->map_start = loaded.map_start;
  run->route_tour_map = std::move(loaded.tour);
  run->route_edges = std::move(loaded.edges);
  run->route_places = std::move(loaded.places);
  hal::sim::Scenario& sc = run->scenario;
  run->global_start = loaded.global_start;
  if (args.has_start && run->global_start && run->topo.has_world_origin) {
    // The robot stands at --start in the world and finds itself on the map (global start).
    run->map_in_world = run->topo.world_origin;
  } else if (args.has_start) {
    run->map_in_world = algorithms::Compose(sc.start, algorithms::Between(run->map_start, {}));
  } else if (run->topo.has_world_origin) {
    run->map_in_world = run->topo.world_origin;
    sc.start = algorithms::Compose(run->map_in_world, run->map_start);
  } else {
    return exec::Status::Error("--map " + path +
                               ": the map has no world origin (not from a simulated run): give "
                               "--start X,Y,YAW in the world");
  }
  sc.source = (args.goals_path.empty() ? std::string("--route-to") : args.goals_path) +
              " (map frame, placed in the world by the map's origin)";
  sc.goals.clear();  // routed, not driven directly: every goal in turn, route_to a tour of one
  sc.has_route_to = !run->route_tour_map.empty();  // none: the goals come from ROS
  if (sc.has_route_to) {
    run->route_to_map = run->route_tour_map.back();
    sc.route_to = algorithms::Compose(run->map_in_world, run->route_to_map);
  } else {
    sc.source = "goals from ROS (/move_base_simple/goal, map frame)";
  }
  for (const algorithms::Pose2d& g : run->route_tour_map) {
    run->tour_world.push_back(algorithms::Compose(run->map_in_world, g));
  }
  return hal::sim::CheckScenarioAgainstWorld(sc, run->world, run->config.robot.radius_m);
}

// After PrepareSimWorld (run->scenario and run->world are loaded).
exec::Status PrepareSimRun(const SimArgs& args, SimRun* run) {
  run->config = args.config;
  if (exec::Status s = PrepareOnMap(args, run); !s.ok()) return s;
  Config& config = run->config;
  if (run->scenario.has_seed) config.executive.seed = run->scenario.seed;
  run->executive =
      std::make_unique<exec::Executive>(ExecutiveOptionsFrom(config), &run->clock, &run->meter);
  run->sim = std::make_unique<hal::sim::SimEnvironment>(
      EnvironmentParamsFrom(config), run->world.grid, run->scenario, config.executive.seed);
  run->executive->SetEnvironment(run->sim.get());
  if (exec::Status s = internal::PaintRooms(args, run); !s.ok()) return s;
  hal::sim::SimEnvironment& sim = *run->sim;
  DevicePorts ports{sim.base_port(), sim.front_laser_port(), sim.rear_laser_port(),
                    sim.camera_port()};
  run->bag_path = args.out_dir + "/run.bag";
  if (!config.devices.lasers_enabled) ports.laser_front = ports.laser_rear = nullptr;
  if (!config.devices.camera_enabled) ports.camera = nullptr;
  if (args.ros) {
    exec::Status s = exec::Status::Ok();
    run->bridge = internal::StartBridge(config, run->on_map, /*clock=*/true, &s);
    if (!run->bridge) return s;
    ports.operator_in = run->bridge->operator_stream();
    run->stack.SetOperatorInput(true);
  }
  run->pacer = std::make_unique<internal::Pacer>(args.PacedSpeed(), config.executive.frame_ms);
  if (run->pacer->on() && config.executive.sched_fifo) {
    // Paced to the wall clock, the frames ask for SCHED_FIFO as on the robot (after the bridge's
    // threads started, which stay ordinary); refused without the privilege, said once.
    const std::string refused =
        exec::RequestRealtime(config.executive.priority, config.executive.mlockall);
    if (!refused.empty()) spdlog::warn("paced without real-time guarantees: {}", refused);
  }
  const bool explore = args.mission == "explore";  // the options were checked by PrepareOnMap
  const bool limited =
      !explore && (!args.scenario_path.empty() || internal::IsBarnRun(args, run->scenario));
  const double duration_s = args.duration_s > 0 ? args.duration_s
                            : limited           ? run->scenario.time_limit_s
                            : explore           ? config.explore.sim_duration_s
                                                : config.sim.duration_s;
  run->frame_ms = config.executive.frame_ms;
  run->frames = static_cast<int64_t>(std::llround(duration_s * 1000.0 / run->frame_ms));
  if (args.record) {
    exec::Status s = exec::Status::Ok();
    run->recorder = internal::OpenRecording(run->bag_path, config,
                                            {duration_s, args.record_if_space}, &ports, &s);
    if (!s.ok()) return s;
  }
  if (explore) {
    // Explore from nothing: no goals, no map, nothing from ground truth.
    run->scenario.goals.clear();
    run->scenario.has_route_to = false;
    run->stack.SetExplore(true);
  }
  run->waypoints = GoalsInOdom(run->scenario);
  if (run->on_map) {
    // The saved map: localize on it, route over the edges the exploring robot drove.
    run->stack.SetLocalization(&run->map, run->map_start);
    run->stack.SetGlobalStart(run->global_start);
    run->stack.SetRouteEdges(run->route_edges);
    run->stack.SetRoutePlaces(run->route_places);
    run->stack.SetRoute(run->route_tour_map);
  }
  if (exec::Status s =
          internal::BuildAndStart(config, ports, run->waypoints, &run->stack, run->executive.get());
      !s.ok()) {
    return s;
  }
  return exec::Status::Ok();
}

// The observers: telemetry (and the log), the meters, the recorder with its meta record.
void AttachObservers(SimRun* run) {
  exec::Executive& executive = *run->executive;
  const int every = exec::FramesIn(exec::Milliseconds(100), run->frame_ms);  // 10 Hz telemetry
  run->telemetry = std::make_unique<Telemetry>(executive.bus(), run->recorder.get(), run->sim.get(),
                                               run->scenario.start, every,
                                               static_cast<size_t>(run->frames / every + 2));
  run->telemetry->SetScanRange(0.02, run->config.explore.tau_max_m);
  run->telemetry->SetMounts(run->config);
  run->telemetry->SetExploring(run->stack.explore() != nullptr);
  executive.AddObserver(run->telemetry.get());
  if (run->bridge) {
    run->telemetry->SetBridge(run->bridge.get(), run->config, &executive, /*clock=*/true);
    const int64_t t0_ns = exec::log::Recorder::kFixedEpochNs;
    internal::PublishStaticFrames(run->bridge.get(), run->config, t0_ns);
    if (run->on_map) internal::PublishMap(run->bridge.get(), run->topo, run->config, t0_ns);
  }
  if (const tasks::PlannerTask* planner = run->stack.planner(); planner != nullptr && run->on_map) {
    run->tour_meter = std::make_unique<TourMeter>(planner, run->sim.get(), run->map_in_world);
    executive.AddObserver(run->tour_meter.get());
  }
  if (run->on_map) {
    run->loc_watch = std::make_unique<LocalizationWatch>(
        executive.bus(), run->config.localization.give_up_s, run->frame_ms);
    executive.AddObserver(run->loc_watch.get());
  }
  if (run->stack.global_loc() != nullptr) {
    run->global_watch = std::make_unique<internal::GlobalStartWatch>(&run->stack, run->frame_ms);
    executive.AddObserver(run->global_watch.get());
  }
  if (run->stack.laser_loc() != nullptr && run->stack.laser_loc()->keyframe_mode()) {
    // Keyframes: the map frame is the odom frame at the start, the start pose in the world.
    run->map_in_world = run->scenario.start;
  }
  if (!run->map.empty() || run->stack.laser_loc() != nullptr) {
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
  if (!run->recorder) return;
  executive.AddObserver(run->recorder.get());
  const hal::sim::Scenario& sc = run->scenario;
  nlohmann::json meta = internal::MetaJson(run->config, "sim", executive);
  meta["waypoints_odom"] = PosesJson(run->waypoints);
  if (!run->map.empty()) {
    internal::AddRouteMeta(run->map, run->map_start, run->route_tour_map, run->route_edges, &meta);
    if (run->global_start) meta["global_start"] = true;
    if (!run->route_places.empty()) meta["route_places"] = run->route_places;
    const algorithms::Pose2d& rt = run->route_to_map;
    if (sc.has_route_to) meta["route_to"] = {rt.x_m, rt.y_m, rt.yaw_rad};
  }
  if (run->stack.explore() != nullptr) meta["mission"] = "explore";
  if (run->bridge) meta["operator"] = true;  // the operator stream is in the log
  meta["scenario"] = sc.source;
  meta["world"] = run->world.source;
  run->recorder->WriteMeta(meta.dump());
  internal::WriteStaticFrames(run->recorder.get(), run->config);
  // The map the run localizes on, once, as an occupancy grid (frame 0's records).
  std::vector<uint8_t> grid;
  if (run->on_map &&
      internal::MapGridMessage(run->topo, run->config, exec::log::Recorder::kFixedEpochNs, &grid)) {
    run->recorder->WriteTelemetry("/map", OccupancyGridType(), exec::Duration{0}, grid);
  }
}

// Runs to the time limit, or 1 s past the last goal, or until *stop; progress on stderr.
void RunFrames(const SimArgs& args, SimRun* run) {
  const int64_t step = std::max<int64_t>(1, run->frames / 50);
  int64_t done = 0;
  int64_t settle = -1;
  size_t saved_nodes = 0;
  while (done < run->frames && (args.stop == nullptr || !args.stop->load())) {
    const int64_t n = std::min(step, run->frames - done);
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
    internal::SaveMap(args, run, &saved_nodes);  // a crash loses at most the last 2 % of the run
    if (!args.quiet) {
      internal::Progress("sim", static_cast<double>(done) / static_cast<double>(run->frames));
    }
    if (settle == 0) break;
  }
  // A pose graph job still in flight reaches the map: after the last frame, so the run is the same.
  // Then the place job's last run: every node gets its place.
  if (tasks::ExploreTask* ex = run->stack.mutable_explore(); ex != nullptr) {
    ex->FinishPoseGraph();
    ex->FinishPlaces();
  }
  // The last save (even with no node since the previous one) is FinishSim's, after the summary.
}

// summary.json's `route`: a routed run's goals and where it ended against route_to.
}  // namespace

namespace internal {

// The explore mission's map file, when asked for and when nodes were added since the last save.
void SaveMap(const SimArgs& args, SimRun* run, size_t* saved_nodes) {
  const tasks::ExploreTask* ex = run->stack.explore();
  const bool save = !args.save_map_path.empty();
  if ((!save && !run->bridge) || ex == nullptr || ex->vantage() == nullptr) return;
  const size_t nodes = ex->map().complete_nodes();
  if (nodes == *saved_nodes) return;
  run->saved_map = mapfile::MissionMap(*ex, run->config, &run->scenario.start);
  if (run->bridge) {  // /map and /toponav/topomap grow as the robot explores
    internal::PublishMap(
        run->bridge.get(), run->saved_map, run->config,
        exec::log::Recorder::kFixedEpochNs +
            exec::Milliseconds(run->executive->frame_stats().frames * run->frame_ms).count());
  }
  if (save) {
    const exec::Status s = mapfile::WriteMapFile(args.save_map_path, run->saved_map);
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

// Prepare, run, summarize, draw.
namespace {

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

}  // namespace

SessionResult RunSim(const SimArgs& given) {
  SessionResult result;
  std::error_code ec;
  std::filesystem::create_directories(given.out_dir, ec);
  if (ec) {
    spdlog::error("{}: cannot create output folder: {}", given.out_dir, ec.message());
    result.exit_code = 2;
    return result;
  }
  SimRun run;
  exec::Status world = PrepareSimWorld(given, &run.scenario, &run.world);
  SimArgs args = WithScenarioMission(given, run.scenario.mission);
  args.operator_goals = args.ros;
  if (exec::Status s = world.ok() ? PrepareSimRun(args, &run) : world; !s.ok()) {
    spdlog::error("{}", s.message());
    result.exit_code = 2;
    return result;
  }
  AttachObservers(&run);
  if (args.verbose) std::cout << exec::FormatTaskTable(run.executive->table()) << "\n";
  const exec::Duration t0 = exec::MonotonicNow();
  RunFrames(args, &run);
  result.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  FinishSim(args, &run, &result);
  return result;
}

}  // namespace toponav::app
