// The end of a simulated run, in the order that keeps the most on a failing disk: the summary
// and the outcome first (small), then the log's last records, then the pictures.
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>

#include "exec/app/mapfile/mission_map.h"
#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/ros_messages.h"
#include "exec/app/session/sim_run.h"

namespace toponav::app::internal {
namespace {

// summary.json's `global_start`, against the truth: where the simulated robot started, in the
// map's frame.
nlohmann::json GlobalStartJson(const SimRun& run) {
  nlohmann::json g = run.global_watch->Json();
  const algorithms::Pose2d truth = algorithms::Between(run.map_in_world, run.scenario.start);
  g["truth"] = {truth.x_m, truth.y_m, truth.yaw_rad};
  if (g["state"] == "located") {
    const auto& p = g["pose"];
    g["error_m"] = std::hypot(p[0].get<double>() - truth.x_m, p[1].get<double>() - truth.y_m);
    g["error_rad"] = std::abs(std::remainder(p[2].get<double>() - truth.yaw_rad, 2.0 * M_PI));
  }
  return g;
}

// The explored grid as the log's last /map, then the closing record (the summary, and the
// explored map, so that the log alone carries it); the recording's state into the summary.
void CloseRecording(SimRun* run, const SessionResult& result, nlohmann::json* summary,
                    RunOutcome* outcome) {
  const exec::Duration end = exec::Milliseconds(result.frames * run->frame_ms);
  const tasks::ExploreTask* ex = run->stack.explore();
  if (ex != nullptr && ex->vantage() != nullptr) {
    const algorithms::TopoMap explored =
        run->saved_map.nodes.empty() ? mapfile::MissionMap(*ex, run->config, &run->scenario.start)
                                     : run->saved_map;
    std::vector<uint8_t> grid;
    if (MapGridMessage(explored, run->config, run->recorder->BagTimeNs(end), &grid)) {
      run->recorder->WriteFinal("/map", OccupancyGridType(), end, grid);
    }
  }
  nlohmann::json closing = *summary;
  if (ex != nullptr) closing["explored_map"] = ExploredMapJson(*run);
  run->recorder->Close(closing.dump(), end);
  (*summary)["log"] = run->bag_path;
  (*summary)["recording"] = RecordingJson(*run->recorder, run->bag_path, outcome);
}

}  // namespace

void FinishSim(const SimArgs& args, SimRun* run, SessionResult* result) {
  nlohmann::json summary = Summarize(*run, result);
  if (run->stack.route_planner() != nullptr) {
    summary["route_hierarchy"] = RouteHierarchyJson(run->stack);
  }
  if (run->global_watch) summary["global_start"] = GlobalStartJson(*run);
  RunOutcome outcome;
  MissionEnd end;
  end.stack = &run->stack;
  end.bus = &run->executive->bus();
  end.scripted_waypoints = run->waypoints.size();
  end.on_map = run->on_map;
  end.goals_from_operator = run->bridge != nullptr;
  end.localization = run->loc_watch.get();
  end.global_start_rejected = run->global_watch && run->global_watch->rejected();
  if (run->global_watch) end.global_start_message = run->global_watch->message();
  end.duration_s = run->Seconds(result->frames);
  end.stop = args.stop;
  end.stop_signal = args.stop_signal;
  AssessMission(end, &outcome);
  if (run->pacer->on()) summary["pacing"] = run->pacer->Json();
  // The outcome on the disk first; again once the map is saved and the log closed.
  const bool more = run->recorder || run->bridge || run->stack.explore() != nullptr;
  result->exit_code = WriteSummary(args.out_dir, outcome, !more, &summary);
  if (run->stack.explore() != nullptr) {
    size_t saved_nodes = static_cast<size_t>(-1);  // the last save, even with no new node
    SaveMap(args, run, &saved_nodes);
  }
  if (!args.save_map_path.empty()) {
    summary["map"] = SavedMapJson(args.save_map_path, run->saved_map, run->map_error);
    if (!run->map_error.empty()) outcome.Add(Outcome::kSaveFailed, run->map_error);
  }
  if (run->bridge) {
    run->bridge->Stop();  // every message sent (the last /map included) is published or counted
    summary["ros"] = BridgeJson(*run->bridge);
  }
  if (run->recorder) CloseRecording(run, *result, &summary, &outcome);
  if (more) result->exit_code = WriteSummary(args.out_dir, outcome, true, &summary);
  if (run->bridge) WriteBridgeTimings(*run->bridge, args.out_dir + "/ros_timing.csv");
  Draw(args, *run, *result);
  if (!args.quiet) {
    PrintResult(args, *run, *result);
    std::cout << ClosingLines(args.out_dir, outcome, result->exit_code) << std::flush;
  }
}

}  // namespace toponav::app::internal
