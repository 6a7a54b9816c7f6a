// summary.json's sections, each built by a function of its own from what the run holds; the
// common ones in a table that CommonSummary walks (docs/outputs.md describes each). A kind adds
// its own in SessionKind::AddSections (sim: the truth's figures).
#include <spdlog/spdlog.h>

#include "exec/app/mapfile/map_tools.h"
#include "exec/app/session/session_core.h"
#include "exec/task_stats.h"

namespace toponav::app::internal {

nlohmann::json KeyframesJson(const RobotStack& stack) {
  const tasks::LaserLocTask* l = stack.laser_loc();
  if (l == nullptr || !l->keyframe_mode()) return nullptr;
  return {{"nodes", l->keyframes()},
          {"started_unmatched", l->keyframes_unmatched()},
          {"refused_full", l->keyframes_refused()},
          {"fixes", l->fixes()}};
}

nlohmann::json RouteHierarchyJson(const RobotStack& stack) {
  const algorithms::RoutePlanner* planner = stack.route_planner();
  if (planner == nullptr) return nullptr;
  const algorithms::HierarchicalRouteTable* table = stack.route_table();
  const auto& st = planner->hierarchy_stats();
  nlohmann::json j = {
      {"through_hierarchy", table != nullptr && table->ok()},
      {"routes", st.routes},
      {"gap_to_flat_mean", st.routes > 0 ? st.gap_sum / static_cast<double>(st.routes) : 0.0},
      {"gap_to_flat_max", st.gap_max}};
  if (table != nullptr) {
    j["places"] = table->places();
    j["overlay_levels"] = table->levels();
    if (!table->ok()) j["why_flat"] = table->why();
  }
  return j;
}

nlohmann::json DeviceHealthJson(const RobotStack& stack) {
  const hal::BaseHealth b = stack.base()->health();
  nlohmann::json devices = {{"base",
                             {{"connected", b.connected},
                              {"frames_ok", b.frames_ok},
                              {"checksum_errors", b.checksum_errors},
                              {"malformed", b.malformed},
                              {"timeouts", b.timeouts},
                              {"dropped_bytes", b.dropped_bytes}}}};
  const std::pair<const char*, const hal::urg::UrgLaser*> lasers[] = {
      {"laser_front", stack.laser_front()}, {"laser_rear", stack.laser_rear()}};
  for (const auto& [name, laser] : lasers) {
    if (laser == nullptr) continue;
    const hal::LaserHealth l = laser->health();
    devices[name] = {{"connected", l.connected},         {"scans_ok", l.scans_ok},
                     {"sum_errors", l.sum_errors},       {"echo_errors", l.echo_errors},
                     {"status_errors", l.status_errors}, {"timeouts", l.timeouts},
                     {"restarts", l.restarts},           {"dropped_bytes", l.dropped_bytes}};
  }
  return devices;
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

nlohmann::json RecordingJson(const exec::log::Recorder& recorder, const std::string& path,
                             RunOutcome* outcome) {
  const exec::Status& s = recorder.status();
  if (!s.ok()) {
    spdlog::error("{}: {} ({} messages, {} kB dropped after it; the log replays up to there)", path,
                  s.message(), recorder.dropped_messages(), recorder.dropped_bytes() / 1024);
    outcome->Add(Outcome::kLogFailed, path + ": " + s.message());
  }
  return {{"path", path},
          {"complete", s.ok()},
          {"error", s.ok() ? std::string() : s.message()},
          {"messages_written", recorder.written_messages()},
          {"messages_dropped", recorder.dropped_messages()},
          {"bytes_dropped", recorder.dropped_bytes()},
          {"stopped_at_frame", recorder.stopped_at_frame()}};
}

namespace {

nlohmann::json DevicesSection(const SessionCore& c) { return DeviceHealthJson(c.stack); }

nlohmann::json LocalizationSection(const SessionCore& c) {
  nlohmann::json k = KeyframesJson(c.stack);
  return k.is_null() ? nlohmann::json() : nlohmann::json{{"keyframes", std::move(k)}};
}

nlohmann::json RouteHierarchySection(const SessionCore& c) { return RouteHierarchyJson(c.stack); }

nlohmann::json GlobalStartSection(const SessionCore& c) {
  return c.global_watch ? c.global_watch->Json() : nlohmann::json();
}

nlohmann::json PacingSection(const SessionCore& c) {
  return c.pacer && c.pacer->on() ? c.pacer->Json() : nlohmann::json();
}

nlohmann::json DurationSection(const SessionCore& c) { return c.Seconds(c.frames_run()); }

// The free area the map's own node scans saw (5 cm cells): what the robot can say of its
// coverage without the truth.
double MapSeenAreaM2(const SessionCore& c) {
  const std::unique_ptr<algorithms::ScanGrid> grid =
      mapfile::MapScanGrid(c.explored, 0.05, c.config.explore.tau_max_m);
  size_t free = 0;
  const size_t cells = static_cast<size_t>(grid->width()) * static_cast<size_t>(grid->width());
  for (size_t i = 0; i < cells; ++i) free += grid->state(i) == algorithms::CellState::kFree;
  return static_cast<double>(free) * 0.05 * 0.05;
}

// An explore mission as the robot knows it, without the truth: how it ended and what its map
// holds (a simulated run adds the truth's figures to the same section).
nlohmann::json ExplorationSection(const SessionCore& c) {
  const tasks::ExploreTask* ex = c.stack.explore();
  if (ex == nullptr) return nullptr;
  const tasks::ExploreStatusMsg& st = ex->status();
  const bool vantage = ex->vantage() != nullptr;
  nlohmann::json j = {
      {"method", vantage ? "vantage" : "frontier"},
      {"finished", st.finished},
      {"end", algorithms::ExploreEndName(static_cast<algorithms::ExploreEnd>(st.end))},
      {"nodes", vantage ? ex->map().nodes().size() : ex->frontier()->goals().size()},
      {"base_points", st.bases},
      {"nodes_scan_matched", vantage ? ex->map().matched() : 0},
      {"loop_closures", vantage ? ex->map().loop_closures() : 0},
      {"pose_graph_optimizations", vantage ? ex->map().optimizations() : 0},
      {"unexplored_left", st.unexplored},
      {"fault_steps", st.fault_steps}};
  if (!vantage) j["blacklisted"] = ex->frontier()->blacklisted();
  if (vantage) j["map_seen_area_m2"] = MapSeenAreaM2(c);
  const exec::Executive& executive = *c.executive;
  for (size_t i = 0; i < executive.table().size(); ++i) {
    if (executive.table()[i].name != "explore") continue;
    const exec::Histogram& h = executive.task_stats()[i].cpu_ns;
    j["explore_us_p50"] = static_cast<double>(h.Percentile(0.5)) / 1000.0;
    j["explore_us_p99"] = static_cast<double>(h.Percentile(0.99)) / 1000.0;
    j["explore_budget_us"] = executive.table()[i].budget_us;
  }
  return j;
}

struct Section {
  const char* key;
  nlohmann::json (*build)(const SessionCore&);
};

// The sections every run with outputs may have; the map, ros, log and recording follow at the
// end of the run, once they are written (SessionKind::Finish).
constexpr Section kSections[] = {
    {"duration_s", DurationSection},       {"devices", DevicesSection},
    {"localization", LocalizationSection}, {"route_hierarchy", RouteHierarchySection},
    {"global_start", GlobalStartSection},  {"pacing", PacingSection},
    {"exploration", ExplorationSection},
};

}  // namespace

nlohmann::json CommonSummary(const SessionCore& core) {
  nlohmann::json summary = SummaryJson(*core.executive, core.mode, core.wall_s);
  for (const Section& s : kSections) {
    if (nlohmann::json j = s.build(core); !j.is_null()) summary[s.key] = std::move(j);
  }
  return summary;
}

}  // namespace toponav::app::internal
