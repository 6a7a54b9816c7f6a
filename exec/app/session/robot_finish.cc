// The end of a run on the robot, once the base is stopped: a file write has no place between
// real-time frames. The order keeps the most on a failing disk: summary.json with the outcome
// first (small), then the map (atomically: a failed save leaves the previous map), the log's
// last records, summary.json again if they changed the outcome, and the picture last.
#include <spdlog/spdlog.h>

#include <iostream>

#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/map_tools.h"
#include "exec/app/mapfile/mission_map.h"
#include "exec/app/report/run_png.h"
#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/robot_run.h"
#include "exec/app/session/ros_messages.h"

namespace toponav::app::internal {
namespace {

// summary.json's devices with their losses; device_lost when one was lost and is not back.
void AddDevices(const RobotRun& run, nlohmann::json* summary, RunOutcome* outcome) {
  (*summary)["devices"] = DeviceHealthJson(run.stack);
  for (int i = 0; i < 3; ++i) {
    const char* name = DeviceWatch::kNames[i];
    if (!(*summary)["devices"].contains(name)) continue;
    (*summary)["devices"][name]["losses"] = run.watch->losses(i);
    if (run.watch->losses(i) == 0 && run.watch->connected(i)) continue;
    const std::string what = std::string(name) + ": lost " + std::to_string(run.watch->losses(i)) +
                             " time(s) during the run, " +
                             (run.watch->connected(i) ? "connected" : "not connected") +
                             " at its end";
    spdlog::warn("{}", what);
    if (!run.watch->connected(i)) outcome->Add(Outcome::kDeviceLost, what);
  }
}

nlohmann::json RobotSummary(const RunArgs& args, const RobotRun& run, const SessionResult& result,
                            RunOutcome* outcome) {
  nlohmann::json summary = SummaryJson(*run.executive, "robot", result.wall_s);
  AddDevices(run, &summary, outcome);
  if (nlohmann::json k = KeyframesJson(run.stack); !k.is_null()) {
    summary["localization"] = {{"keyframes", std::move(k)}};
  }
  if (run.stack.route_planner() != nullptr)
    summary["route_hierarchy"] = RouteHierarchyJson(run.stack);
  if (run.stack.global_loc() != nullptr) summary["global_start"] = run.global_watch->Json();
  summary["duration_s"] = static_cast<double>(result.frames) * run.frame_ms * 1e-3;
  summary["realtime_refused"] = run.realtime_refused;
  MissionEnd end;
  end.stack = &run.stack;
  end.bus = &run.executive->bus();
  end.on_map = run.mission.on_map;
  end.goals_from_operator = run.bridge != nullptr;
  end.localization = run.loc_watch.get();
  end.global_start_rejected = run.global_watch->rejected();
  end.global_start_message = run.global_watch->message();
  end.duration_s = summary["duration_s"].get<double>();
  end.stop = args.stop;
  end.stop_signal = args.stop_signal;
  AssessMission(end, outcome);
  return summary;
}

// The explored map, saved (--save-map) and as the log's last /map.
void SaveExploredMap(const RunArgs& args, RobotRun* run, const SessionResult& result,
                     nlohmann::json* summary, RunOutcome* outcome) {
  const bool save = !args.save_map_path.empty();
  if (run->stack.explore() == nullptr || (!save && !run->recorder)) return;
  run->stack.mutable_explore()->FinishPoseGraph();
  run->stack.mutable_explore()->FinishPlaces();
  const algorithms::TopoMap m = mapfile::MissionMap(*run->stack.explore(), args.config, nullptr);
  const exec::Duration end = exec::Milliseconds(result.frames * run->frame_ms);
  std::vector<uint8_t> grid;
  if (run->recorder && MapGridMessage(m, args.config, run->recorder->BagTimeNs(end), &grid)) {
    run->recorder->WriteFinal("/map", OccupancyGridType(), end, grid);
  }
  if (!save) return;
  const exec::Status s = mapfile::WriteMapFile(args.save_map_path, m);
  (*summary)["map"] = SavedMapJson(args.save_map_path, m, s.ok() ? "" : s.message());
  if (s.ok()) {
    std::cout << SavedMapLine(args.save_map_path, m) << "\n";
  } else {
    spdlog::error("{} (the previous map file, if any, is untouched)", s.message());
    outcome->Add(Outcome::kSaveFailed, s.message());
  }
}

// The known map's walls (a map run: the nodes' scans), the run's track placed on it from where it
// started on the map; laser points stay in the odom frame, so they are drawn without a map.
algorithms::OccupancyGrid MapWalls(const RobotRun& run, const Config& config) {
  mapfile::OccupancyCells cells;
  if (!mapfile::MapOccupancy(run.mission.loaded.topo, 0.05, config.explore.tau_max_m, &cells).ok())
    return algorithms::OccupancyGrid(0, 0, 0.05, 0.0, 0.0);
  algorithms::OccupancyGrid g(cells.width, cells.height, cells.cell_m, cells.origin_x_m,
                              cells.origin_y_m);
  for (int cy = 0; cy < cells.height; ++cy) {
    for (int cx = 0; cx < cells.width; ++cx) {
      g.Set(cx, cy, cells.cells[static_cast<size_t>(cy) * cells.width + cx] == 100);
    }
  }
  return g;
}

void DrawRun(const RunArgs& args, const RobotRun& run, const RunOutcome& outcome,
             const SessionResult& result) {
  report::PictureInput picture;
  picture.title = "toponav run: " + std::to_string(result.frames) + " frames, " +
                  OutcomeName(outcome.outcome());
  std::vector<TrackPoint> track = run.telemetry->track();
  algorithms::OccupancyGrid walls(0, 0, 0.05, 0.0, 0.0);
  if (run.mission.on_map) {
    // Where it started on the map: --map-start, or what the global start found.
    algorithms::Pose2d start = run.mission.loaded.map_start;
    if (const tasks::GlobalLocTask* g = run.stack.global_loc();
        g != nullptr && g->last().final && !run.global_watch->rejected()) {
      start = {g->last().x_m, g->last().y_m, g->last().yaw_rad};
    }
    for (TrackPoint& p : track) {
      const algorithms::Pose2d m = algorithms::Compose(start, {p.odom_x_m, p.odom_y_m, 0.0});
      p.odom_x_m = m.x_m;
      p.odom_y_m = m.y_m;
    }
    walls = MapWalls(run, args.config);
    picture.world = &walls;
    picture.title += " (map frame, over the map " + args.map_path + ")";
  } else {
    picture.title += " (odom frame)";
    picture.laser_points = &run.telemetry->laser_points();
  }
  picture.track = &track;
  std::string error;
  if (!report::WriteRunPng(args.out_dir + "/run.png", picture, &error)) spdlog::warn("{}", error);
}

}  // namespace

int FinishRobot(const RunArgs& args, RobotRun* run, SessionResult* result) {
  result->wall_s = run->wall_s;
  result->frames = run->executive->frame_stats().frames;
  RunOutcome outcome;
  nlohmann::json summary = RobotSummary(args, *run, *result, &outcome);
  if (run->bridge) {
    run->bridge->Stop();
    summary["ros"] = BridgeJson(*run->bridge);
  }
  const bool more = run->recorder || !args.save_map_path.empty();
  int exit_code = WriteSummary(args.out_dir, outcome, !more, &summary);
  SaveExploredMap(args, run, *result, &summary, &outcome);
  if (run->recorder) {
    run->recorder->Close(summary.dump(), exec::Milliseconds(result->frames * run->frame_ms));
    summary["log"] = run->bag_path;
    summary["recording"] = RecordingJson(*run->recorder, run->bag_path, &outcome);
  }
  if (more) exit_code = WriteSummary(args.out_dir, outcome, true, &summary);
  if (run->bridge) WriteBridgeTimings(*run->bridge, args.out_dir + "/ros_timing.csv");
  DrawRun(args, *run, outcome, *result);
  if (args.verbose) {
    std::cout << exec::FormatStatsTable(run->executive->table(), run->executive->task_stats(),
                                        run->executive->frame_stats());
  }
  std::cout << ClosingLines(args.out_dir, outcome, exit_code) << std::flush;
  return exit_code;
}

}  // namespace toponav::app::internal
