// The phases of every run (session_core.h) and the parts of Attach and Finish that every kind
// shares.
#include "exec/app/session/session_core.h"

#include <spdlog/spdlog.h>

#include <iostream>

#include "exec/app/mapfile/mission_map.h"
#include "exec/app/session/ros_messages.h"

namespace toponav::app::internal {

SessionResult RunSession(SessionKind* kind) {
  SessionResult result;
  exec::Status s = kind->Open();
  if (s.ok()) s = kind->Build();
  if (s.ok()) s = kind->Attach();
  if (!s.ok()) {
    spdlog::error("{}", s.message());
    kind->Refused();
    result.exit_code = 2;
    return result;
  }
  SessionCore& core = kind->core();
  if (core.verbose) std::cout << exec::FormatTaskTable(core.executive->table()) << "\n";
  const exec::Duration t0 = exec::MonotonicNow();
  kind->Run();
  core.wall_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  result.wall_s = core.wall_s;
  result.exit_code = kind->Finish(&result);
  return result;
}

// The order keeps the most on a failing disk: summary.json with the outcome first (small, with
// "final": false while the map and the log are still to be written), then the map (atomically:
// a failed save leaves the previous one), the bridge's last messages, the log's last records,
// summary.json again (final, the outcome the map and the log may have changed), the pictures
// last. No file is written between real-time frames: the frames are over.
int SessionKind::Finish(SessionResult* result) {
  SessionCore& c = core();
  result->frames = c.frames_run();
  result->run_hash = HashHex(c.executive->run_hash());
  nlohmann::json summary = CommonSummary(c);
  AddSections(result, &summary);
  RunOutcome outcome;
  AssessCore(c, c.Seconds(result->frames), &outcome);
  AddOutcome(&summary, &outcome);
  const bool more = c.recorder || c.bridge || c.explore;
  int exit_code = WriteSummary(c.out_dir, outcome, !more, &summary);
  SaveMap(*result, &summary, &outcome);
  if (c.bridge) {
    c.bridge->Stop();  // every message sent (the last /map included) is published or counted
    summary["ros"] = BridgeJson(*c.bridge);
  }
  if (c.recorder) {
    nlohmann::json closing = summary;  // the log alone carries the run's summary
    EndLog(*result, &closing);
    c.recorder->Close(closing.dump(), exec::Milliseconds(result->frames * c.frame_ms));
    summary["log"] = c.bag_path;
    summary["recording"] = RecordingJson(*c.recorder, c.bag_path, &outcome);
  }
  if (more) exit_code = WriteSummary(c.out_dir, outcome, true, &summary);
  if (c.bridge) WriteBridgeTimings(*c.bridge, c.out_dir + "/ros_timing.csv");
  Draw(*result, outcome);
  if (!c.quiet) {
    if (c.verbose) {
      std::cout << exec::FormatStatsTable(c.executive->table(), c.executive->task_stats(),
                                          c.executive->frame_stats());
    }
    Print(*result);
    std::cout << ClosingLines(c.out_dir, outcome, exit_code) << std::flush;
  }
  return exit_code;
}

void FinishExploration(SessionCore* core) {
  tasks::ExploreTask* ex = core->stack.mutable_explore();
  if (ex == nullptr) return;
  ex->FinishPoseGraph();
  ex->FinishPlaces();
  core->explored = mapfile::MissionMap(*ex, core->config, nullptr);
}

void UseLoadedMap(SessionCore* core) {
  RobotStack& stack = core->stack;
  const LoadedMap& m = core->loaded;
  stack.SetLocalization(&m.reference, m.map_start);
  stack.SetGlobalStart(m.global_start);
  stack.SetRouteEdges(m.edges);
  stack.SetRoutePlaces(m.places);
  stack.SetRoute(m.tour);
}

void AttachCommon(SessionCore* core, const hal::sim::SimEnvironment* sim,
                  const algorithms::Pose2d& odom_origin, size_t expected_points) {
  exec::Executive& executive = *core->executive;
  const Config& config = core->config;
  const int every = exec::FramesIn(exec::Milliseconds(100), core->frame_ms);  // 10 Hz telemetry
  core->telemetry = std::make_unique<Telemetry>(executive.bus(), core->recorder.get(), sim,
                                                odom_origin, every, expected_points);
  Telemetry& telemetry = *core->telemetry;
  telemetry.SetScanRange(0.02, config.explore.tau_max_m);
  telemetry.SetMounts(config);
  telemetry.SetExploring(core->stack.explore() != nullptr);
  telemetry.SetEpochNs(core->epoch_ns);
  executive.AddObserver(&telemetry);
  if (core->bridge) {
    // A simulated run's time is not the wall clock: it publishes /clock; a robot's is.
    telemetry.SetBridge(core->bridge.get(), config, &executive, /*clock=*/sim != nullptr);
    PublishStaticFrames(core->bridge.get(), config, core->epoch_ns);
    if (core->on_map) PublishMap(core->bridge.get(), core->loaded.topo, config, core->epoch_ns);
  }
  if (core->on_map) {
    core->loc_watch = std::make_unique<LocalizationWatch>(
        executive.bus(), config.localization.give_up_s, core->frame_ms);
    executive.AddObserver(core->loc_watch.get());
  }
  if (core->stack.global_loc() != nullptr) {
    core->global_watch = std::make_unique<GlobalStartWatch>(&core->stack, core->frame_ms);
    executive.AddObserver(core->global_watch.get());
  }
}

void WriteRecordingHead(SessionCore* core, const nlohmann::json& extra) {
  exec::log::Recorder& recorder = *core->recorder;
  core->executive->AddObserver(&recorder);
  recorder.SetEpochNs(core->epoch_ns);
  nlohmann::json meta = MetaJson(core->config, core->mode, *core->executive);
  meta["waypoints_odom"] = nlohmann::json::array();
  for (const algorithms::Pose2d& p : core->waypoints)
    meta["waypoints_odom"].push_back({p.x_m, p.y_m, p.yaw_rad});
  if (core->on_map) {
    const LoadedMap& l = core->loaded;
    AddRouteMeta(l.reference, l.map_start, l.tour, l.edges, &meta);
    if (l.global_start) meta["global_start"] = true;
    if (!l.places.empty()) meta["route_places"] = l.places;
  }
  if (core->explore) meta["mission"] = "explore";
  if (core->bridge) meta["operator"] = true;  // the operator stream is in the log
  meta.update(extra);
  recorder.WriteMeta(meta.dump());
  WriteStaticFrames(&recorder, core->config);
  std::vector<uint8_t> grid;
  if (core->on_map && MapGridMessage(core->loaded.topo, core->config, core->epoch_ns, &grid)) {
    recorder.WriteTelemetry("/map", OccupancyGridType(), exec::Duration{0}, grid);
  }
}

void AssessCore(const SessionCore& core, double duration_s, RunOutcome* outcome) {
  MissionEnd end;
  end.stack = &core.stack;
  end.bus = &core.executive->bus();
  end.scripted_waypoints = core.waypoints.size();
  end.on_map = core.on_map;
  end.goals_from_operator = core.bridge != nullptr;
  end.localization = core.loc_watch.get();
  end.global_start_rejected = core.global_watch && core.global_watch->rejected();
  if (core.global_watch) end.global_start_message = core.global_watch->message();
  end.duration_s = duration_s;
  end.stop = core.stop;
  end.stop_signal = core.stop_signal;
  AssessMission(end, outcome);
}

}  // namespace toponav::app::internal
