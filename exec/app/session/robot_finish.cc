// The end of a run on the robot, once the base is stopped: what only the robot adds to the
// skeleton's end (SessionKind::Finish, which keeps the order that saves the most on a failing
// disk): the devices' losses, the explored map saved, the picture over the map.
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>

#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/map_tools.h"
#include "exec/app/report/run_png.h"
#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/robot_run.h"
#include "exec/app/session/ros_messages.h"

namespace toponav::app::internal {

void RobotSession::AddSections(SessionResult* result, nlohmann::json* summary) {
  (*summary)["realtime_refused"] = run_.realtime_refused;
  if (summary->contains("exploration")) result->exploration = (*summary)["exploration"];
  for (int i = 0; i < 3; ++i) {
    const char* name = DeviceWatch::kNames[i];
    if ((*summary)["devices"].contains(name))
      (*summary)["devices"][name]["losses"] = run_.watch->losses(i);
  }
}

// device_lost when a device was lost and is not back.
void RobotSession::AddOutcome(nlohmann::json* summary, RunOutcome* outcome) {
  for (int i = 0; i < 3; ++i) {
    const char* name = DeviceWatch::kNames[i];
    if (!(*summary)["devices"].contains(name)) continue;
    if (run_.watch->losses(i) == 0 && run_.watch->connected(i)) continue;
    const std::string what = std::string(name) + ": lost " + std::to_string(run_.watch->losses(i)) +
                             " time(s) during the run, " +
                             (run_.watch->connected(i) ? "connected" : "not connected") +
                             " at its end";
    spdlog::warn("{}", what);
    if (!run_.watch->connected(i)) outcome->Add(Outcome::kDeviceLost, what);
  }
}

// The explored map, saved (--save-map) and as the log's last /map.
void RobotSession::SaveMap(const SessionResult& result, nlohmann::json* summary,
                           RunOutcome* outcome) {
  const bool save = !args_.save_map_path.empty();
  if (run_.stack.explore() == nullptr || (!save && !run_.recorder)) return;
  const algorithms::TopoMap& m = run_.explored;
  const exec::Duration end = exec::Milliseconds(result.frames * run_.frame_ms);
  std::vector<uint8_t> grid;
  if (run_.recorder && MapGridMessage(m, run_.config, run_.recorder->BagTimeNs(end), &grid)) {
    run_.recorder->WriteFinal("/map", OccupancyGridType(), end, grid);
  }
  if (!save) return;
  const exec::Status s = mapfile::WriteMapFile(args_.save_map_path, m);
  (*summary)["map"] = SavedMapJson(args_.save_map_path, m, s.ok() ? "" : s.message());
  if (s.ok()) {
    std::cout << SavedMapLine(args_.save_map_path, m) << "\n";
  } else {
    spdlog::error("{} (the previous map file, if any, is untouched)", s.message());
    outcome->Add(Outcome::kSaveFailed, s.message());
  }
}

namespace {

// The known map's walls (a map run: the nodes' scans), the run's track placed on it from where it
// started on the map; laser points stay in the odom frame, so they are drawn without a map.
algorithms::OccupancyGrid MapWalls(const RobotRun& run, const Config& config) {
  mapfile::OccupancyCells cells;
  if (!mapfile::MapOccupancy(run.loaded.topo, 0.05, config.explore.tau_max_m, &cells).ok())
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
  if (run.on_map) {
    // Where it started on the map: --map-start, or what the global start found.
    algorithms::Pose2d start = run.loaded.map_start;
    if (const tasks::GlobalLocTask* g = run.stack.global_loc();
        g != nullptr && g->last().final && !run.global_watch->rejected()) {
      start = {g->last().x_m, g->last().y_m, g->last().yaw_rad};
    }
    for (TrackPoint& p : track) {
      const algorithms::Pose2d m = algorithms::Compose(start, {p.odom_x_m, p.odom_y_m, 0.0});
      p.odom_x_m = m.x_m;
      p.odom_y_m = m.y_m;
    }
    walls = MapWalls(run, run.config);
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

// An explore mission's line: how it ended and what its own map saw (no truth on the robot).
void RobotSession::Print(const SessionResult& result) {
  const nlohmann::json& e = result.exploration;
  if (e.is_null()) return;
  std::cout << "exploration (" << e["method"].get<std::string>()
            << "): " << (e["finished"].get<bool>() ? "finished: " : "not finished: ")
            << e["end"].get<std::string>() << ", " << e["nodes"] << " nodes";
  if (e.contains("map_seen_area_m2")) {
    std::cout << ", its map's scans saw " << std::llround(e["map_seen_area_m2"].get<double>())
              << " m2";
  }
  std::cout << "\n";
}

void RobotSession::Draw(const SessionResult& result, const RunOutcome& outcome) {
  DrawRun(args_, run_, outcome, result);
}

}  // namespace toponav::app::internal
