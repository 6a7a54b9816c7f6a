#include "exec/app/session/session.h"
#include "exec/app/session/session_internal.h"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/topomap/hierarchy_check.h"
#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/mission_map.h"
#include "exec/app/session/output_folder.h"
#include "exec/app/session/reference_map_json.h"
#include "exec/app/session/ros_messages.h"
#include "exec/app/session/telemetry.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/atomic_file.h"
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
namespace internal {

hal::sim::SimKobukiParams SimParamsFrom(const Config& c) {
  hal::sim::SimKobukiParams p;
  p.max_speed_mps = c.governor.max_speed_mps;
  p.max_yaw_rate_radps = c.governor.max_yaw_rate_radps;
  p.max_accel_mps2 = c.governor.max_accel_mps2;
  p.max_yaw_accel_radps2 = c.governor.max_yaw_accel_radps2;
  p.wheel_base_m = c.odometry.wheel_base_m;
  p.wheel_radius_m = c.robot.wheel_radius_m;
  p.ticks_per_rev = c.robot.ticks_per_rev;
  p.wheel_slip_stddev = c.sim.wheel_slip_stddev;
  p.gyro_noise_stddev_dps = c.sim.gyro_noise_stddev_dps;
  p.gyro_bias_dps = c.sim.gyro_bias_dps;
  p.frame_s = c.executive.frame_ms * 1e-3;
  return p;
}

exec::Status LoadMissionMap(const MissionArgs& args, const Config& config, LoadedMap* loaded) {
  const bool wants_map = !args.goals_path.empty() || args.has_route_to || args.has_map_start;
  if (!args.save_map_path.empty() && args.mission != "explore") {
    return exec::Status::Error("--save-map " + args.save_map_path +
                               ": a map is saved by --mission explore");
  }
  if (args.mission == "explore") {
    if (!args.map_path.empty() || wants_map) {
      return exec::Status::Error("--mission explore builds a map: no --map, --goals or --route-to");
    }
    if (!config.devices.lasers_enabled || config.nav.controller == NavControllerKind::kScripted) {
      return exec::Status::Error(config.source +
                                 ": --mission explore needs the lasers and nav.controller reactive "
                                 "or astar-dwa");
    }
    return exec::Status::Ok();
  }
  if (args.map_path.empty()) {
    if (wants_map) return exec::Status::Error("--goals, --route-to and --map-start need --map M");
    return exec::Status::Ok();
  }
  const std::string& path = args.map_path;
  if (!config.localization.enabled || !config.devices.lasers_enabled) {
    return exec::Status::Error("--map " + path + ": needs localization.enabled and the lasers (" +
                               config.source + ")");
  }
  if (!args.goals_path.empty()) {
    if (exec::Status s = hal::sim::LoadGoalList(args.goals_path, &loaded->tour); !s.ok()) return s;
  }
  if (!loaded->tour.empty() && args.has_route_to) {
    return exec::Status::Error("--map " + path +
                               ": give either --goals G.yaml or --route-to X,Y,YAW (map frame)");
  }
  if (loaded->tour.empty() && !args.has_route_to && !args.operator_goals) {
    return exec::Status::Error("--map " + path +
                               ": give --goals G.yaml or --route-to X,Y,YAW (map frame), or --ros "
                               "to take goals from RViz");
  }
  if (args.has_route_to) loaded->tour = {args.route_to};
  if (exec::Status s = mapfile::ReadMapFile(path, &loaded->topo); !s.ok()) return s;
  if (loaded->topo.nodes.empty()) return exec::Status::Error(path + ": the map has no nodes");
  loaded->reference = mapfile::ReferenceMapFrom(loaded->topo);
  loaded->map_start = args.has_map_start ? args.map_start : algorithms::Pose2d{};
  loaded->global_start = !args.has_map_start;
  for (const algorithms::TopoNode& n : loaded->topo.nodes) loaded->places.push_back(n.place);
  for (const algorithms::TopoEdge& e : loaded->topo.edges) {
    loaded->edges.push_back({static_cast<int32_t>(e.from), static_cast<int32_t>(e.to)});
  }
  return exec::Status::Ok();
}

nlohmann::json SavedMapJson(const std::string& path, const algorithms::TopoMap& map,
                            const std::string& error) {
  // The routes the hierarchy gives on this map against a flat Dijkstra (hierarchy_check.h).
  const algorithms::HierarchyCheck h =
      algorithms::CheckHierarchyRoutes(map, algorithms::LevelCriterion::kThird);
  nlohmann::json routes = nullptr;
  if (h.ran) {
    routes = {{"pairs", h.pairs},
              {"overlay_levels", h.levels},
              {"exact_gap_max", h.exact_gap_max},
              {"optimistic_gap_mean", h.optimistic_gap_mean},
              {"optimistic_gap_max", h.optimistic_gap_max},
              {"optimistic_within_1pct", h.optimistic_within_1pct}};
  }
  return {{"path", path},
          {"nodes", map.nodes.size()},
          {"edges", map.edges.size()},
          {"places", map.places.size()},
          {"levels", map.levels.size()},
          {"hierarchy_routes", routes},
          {"error", error}};
}

std::string SavedMapLine(const std::string& path, const algorithms::TopoMap& map) {
  return "map " + path + ": " + std::to_string(map.nodes.size()) + " nodes, " +
         std::to_string(map.places.size()) + " places, " + std::to_string(map.levels.size()) +
         " levels";
}

void AddRouteMeta(const algorithms::ReferenceMap& map, const algorithms::Pose2d& map_start,
                  const std::vector<algorithms::Pose2d>& tour,
                  const std::vector<std::pair<int32_t, int32_t>>& edges, nlohmann::json* meta) {
  nlohmann::json& m = *meta;
  m["reference_map"] = ReferenceMapJson(map);
  m["map_start"] = {map_start.x_m, map_start.y_m, map_start.yaw_rad};
  if (!tour.empty()) {
    nlohmann::json t = nlohmann::json::array();
    for (const algorithms::Pose2d& p : tour) t.push_back({p.x_m, p.y_m, p.yaw_rad});
    m["route_tour"] = t;
  }
  if (!edges.empty()) {
    nlohmann::json e = nlohmann::json::array();
    for (const auto& [a, b] : edges) e.push_back({a, b});
    m["route_edges"] = e;
  }
}

nlohmann::json MetaJson(const Config& config, const std::string& mode,
                        const exec::Executive& executive) {
  nlohmann::json channels = nlohmann::json::array();
  for (const exec::ChannelBase* c : executive.bus().channels()) {
    channels.push_back(
        {{"name", c->name()}, {"producer", executive.bus().endpoints(c->name()).producer}});
  }
  return {{"toponav_version", TOPONAV_VERSION},
          {"mode", mode},
          {"config_source", config.source},
          {"config_yaml", config.text},
          {"seed", config.executive.seed},
          {"frame_ms", config.executive.frame_ms},
          {"channels", channels},
          {"task_table", exec::StatsToJson(executive.table(), executive.task_stats())}};
}

exec::Status WriteJson(const std::string& path, const nlohmann::json& j, const std::string& what) {
  return exec::WriteFileAtomically(path, j.dump(2) + "\n", what);
}

int WriteSummary(const std::string& out_dir, const RunOutcome& outcome, bool final,
                 nlohmann::json* summary) {
  outcome.AddTo(summary);
  (*summary)["final"] = final;
  const exec::Status s = WriteJson(out_dir + "/summary.json", *summary, "summary");
  if (s.ok()) return outcome.exit_code();
  // Nothing on the disk says how the run ended: stderr and the exit code must.
  spdlog::error("{}; {}", s.message(), outcome.Line(kExitOutputsLost));
  return kExitOutputsLost;
}

std::string ClosingLines(const std::string& out_dir, const RunOutcome& outcome, int exit_code) {
  std::string wrote;
  for (const std::string& name : RunOutputs()) {
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::path(out_dir) / name, ec)) continue;
    wrote += (wrote.empty() ? "wrote " : ", ") + out_dir + "/" + name;
  }
  if (wrote.empty()) wrote = "wrote nothing into " + out_dir;
  return wrote + "\n" + outcome.Line(exit_code) + "\n";
}

void Progress(const char* what, double fraction) {
  if (isatty(STDERR_FILENO) == 0) return;
  std::fprintf(stderr, "\r%s %5.1f %%", what, 100.0 * fraction);
  if (fraction >= 1.0) std::fprintf(stderr, "\n");
}

uint64_t RecordingBytesNeeded(const Config& config, const RecordingPlan& plan) {
  const double s = plan.duration_s > 0 ? plan.duration_s : config.record.open_ended_s;
  return static_cast<uint64_t>(config.record.log_kb_per_s * 1024.0 * s) +
         static_cast<uint64_t>(config.record.keep_free_mb) * 1024U * 1024U;
}

uint64_t FreeBytes(const std::string& path) {
  struct statvfs fs {};
  if (::statvfs(path.c_str(), &fs) != 0) return 0;
  return static_cast<uint64_t>(fs.f_bavail) * static_cast<uint64_t>(fs.f_frsize);
}

std::unique_ptr<exec::log::Recorder> OpenRecording(const std::string& path, const Config& config,
                                                   const RecordingPlan& plan, DevicePorts* ports,
                                                   exec::Status* status) {
  *status = exec::Status::Ok();
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  const uint64_t needed = RecordingBytesNeeded(config, plan), free = FreeBytes(folder);
  if (free < needed) {
    const std::string why =
        folder + ": " + std::to_string(free / (1024 * 1024)) + " MB free, the log needs about " +
        std::to_string(needed / (1024 * 1024)) +
        " MB (record.log_kb_per_s x the duration + record.keep_free_mb in " + config.source + ")";
    if (!plan.if_space) {
      *status = exec::Status::Error("cannot record: " + why +
                                    "; free some space, shorten --duration-s, or give "
                                    "--record-if-space to run without recording");
      return nullptr;
    }
    spdlog::warn("not recording (--record-if-space): {}", why);
    return nullptr;
  }
  std::unique_ptr<exec::log::Recorder> recorder =
      exec::log::Recorder::Open(path, config.record.chunk_kb, status);
  if (!recorder) return nullptr;
  const int every = exec::FramesIn(exec::Milliseconds(1000), config.executive.frame_ms);
  recorder->WatchSpace([folder] { return FreeBytes(folder); },
                       static_cast<uint64_t>(config.record.keep_free_mb) * 1024U * 1024U, every);
  auto tap = [&](const char* name, exec::ByteStream** port, size_t bytes) {
    if (*port != nullptr) *port = recorder->Tap(name, *port, bytes);
  };
  tap("base", &ports->base, kMaxBaseBytesPerFrame);
  tap("laser_front", &ports->laser_front, kMaxBaseBytesPerFrame);
  tap("laser_rear", &ports->laser_rear, kMaxBaseBytesPerFrame);
  tap("camera", &ports->camera, kMaxCameraBytesPerFrame);
  tap("operator", &ports->operator_in, kMaxOperatorBytesPerFrame);
  return recorder;
}

exec::Status BuildAndStart(const Config& config, const DevicePorts& ports,
                           const std::vector<algorithms::Pose2d>& waypoints, RobotStack* stack,
                           exec::Executive* executive) {
  if (exec::Status s = stack->Build(config, ports, waypoints, executive); !s.ok()) return s;
  if (exec::Status s = executive->Start(); !s.ok()) {
    return exec::Status::Error(config.source + ": " + s.message() +
                               UnschedulableHint(config, s.message()));
  }
  return exec::Status::Ok();
}

}  // namespace internal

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

}  // namespace toponav::app
