#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>

#include "exec/app/mapfile/mission_map.h"
#include "exec/app/report/explore_png.h"
#include "exec/app/report/place_scores.h"
#include "exec/app/report/run_png.h"
#include "exec/app/report/sample_stats.h"
#include "exec/app/session/reference_map_json.h"
#include "exec/app/session/session_internal.h"
#include "exec/app/session/sim_run.h"
#include "exec/task_stats.h"

namespace toponav::app::internal {
namespace {

nlohmann::json RouteJson(const SimRun& run) {
  const tasks::NavTask* nt = run.stack.nav();
  const hal::sim::Scenario& sc = run.scenario;
  nlohmann::json outcomes = nlohmann::json::array();
  for (const tasks::GoalResult& g : nt->results()) outcomes.push_back(GoalOutcomeName(g.outcome));
  const auto& p = run.sim->pose();
  const algorithms::Pose2d& m = run.route_to_map;
  return {
      {"route_to", {sc.route_to.x_m, sc.route_to.y_m, sc.route_to.yaw_rad}},  // world frame
      {"route_to_map", run.on_map ? nlohmann::json{m.x_m, m.y_m, m.yaw_rad} : nullptr},
      {"goals_planned", nt->goals_total()},
      {"goals_arrived", nt->arrived()},
      {"outcomes", outcomes},
      {"final_position_error_m", std::hypot(p.x_m - sc.route_to.x_m, p.y_m - sc.route_to.y_m)},
      {"final_heading_error_rad", std::abs(algorithms::WrapAngle(p.yaw_rad - sc.route_to.yaw_rad))},
      {"path_length_m", run.nav_meter ? run.nav_meter->path_m() : 0.0}};
}

// summary.json's `navigation` and the result's per-goal outcomes and controller CPU.
nlohmann::json NavigationJson(const SimRun& run, SessionResult* result) {
  const tasks::NavTask* nav = run.stack.nav();
  result->goals = run.nav_meter->results();
  for (size_t i = 0; i < result->goals.size(); ++i) {
    result->goals[i].outcome = tasks::GoalOutcomeName(nav->results()[i].outcome);
  }
  result->nav_time_s = run.nav_meter->goals_ended() == run.waypoints.size()
                           ? run.nav_meter->last_end_s()
                           : run.Seconds(result->frames);
  const exec::Executive& executive = *run.executive;
  for (size_t i = 0; i < executive.table().size(); ++i) {
    if (executive.table()[i].name != "drive") continue;
    const exec::Histogram& h = executive.task_stats()[i].cpu_ns;
    result->drive_cpu_us_p50 = static_cast<double>(h.Percentile(0.5)) / 1000.0;
    result->drive_cpu_us_p99 = static_cast<double>(h.Percentile(0.99)) / 1000.0;
  }
  nlohmann::json goals = nlohmann::json::array();
  for (const SessionResult::Goal& g : result->goals) {
    goals.push_back({{"outcome", g.outcome},
                     {"end_s", g.end_s},
                     {"heading_error_rad", g.heading_error_rad},
                     {"heading_error_odom_rad", g.heading_error_odom_rad},
                     {"position_error_m", g.position_error_m}});
  }
  return {{"controller", result->controller},
          {"time_s", result->nav_time_s},
          {"path_length_m", result->path_length_m},
          {"goals", goals}};
}

// summary.json's `exploration.online_places`: the places learned as the robot explored and the
// hierarchy grown over them (tasks/explore/place_job.h). Its routes are checked against a flat
// Dijkstra on the same graph (up to 8 targets per node), its places against those the recorded
// stream gives after the mission (the same detector and memory over the same frames; only the
// nodes between places may differ, by the rule that places them).
nlohmann::json OnlinePlacesJson(const SimRun& run, const tasks::PlaceJob* job) {
  const algorithms::OnlineHierarchy& h = job->hierarchy();
  nlohmann::json j = {{"places", h.places()},
                      {"levels", h.levels()},
                      {"nodes_placed", h.nodes()},
                      {"places_detected", job->detected()},
                      {"places_recognized", job->recognized()},
                      {"learned", job->learner().memory().size()},
                      {"detect_us_p99", Quantile(job->detect_us(), 0.99)},
                      {"added_in_place", h.places_added_in_place()},
                      {"rebuilds", h.rebuilds()},
                      {"add_place_us_p50", Quantile(job->in_place_us(), 0.5)},
                      {"add_place_us_p99", Quantile(job->in_place_us(), 0.99)},
                      {"rebuild_us_p50", Quantile(job->rebuild_us(), 0.5)},
                      {"rebuild_us_p99", Quantile(job->rebuild_us(), 0.99)}};
  std::vector<std::pair<int32_t, int32_t>> pairs;  // up to 8 targets per node
  const int32_t n = h.nodes();
  for (int32_t s = 0; s < n; ++s) {
    for (int32_t k = 1; k <= 8 && k < n; ++k) {
      const int32_t t = (s + k * 7919) % n;
      if (t != s) pairs.push_back({s, t});
    }
  }
  int64_t checked = 0;
  j["route_max_gap_to_dijkstra"] = algorithms::MaxGapToDijkstra(h, pairs, &checked);
  j["route_pairs_checked"] = checked;
  // The map as the after-mission build would save it (its rule for the nodes between places).
  const algorithms::TopoMap after = mapfile::MissionMap(*run.stack.explore(), run.config, nullptr,
                                                        mapfile::MapPlaces::kAfterMission);
  int64_t same = 0;
  const std::vector<int32_t>& online = job->node_entry();
  for (size_t i = 0; i < after.nodes.size() && i < online.size(); ++i) {
    const int32_t p = after.nodes[i].place;
    same += p >= 0 && after.places[static_cast<size_t>(p)].memory == online[i];
  }
  j["nodes_placed_as_after_mission"] = same;
  // With --labels: the places against the floor's rooms, frame by frame (report/place_scores.h),
  // each frame's room where the robot truly was when it was recorded.
  if (run.rooms && run.explore_meter) {
    const std::vector<algorithms::Pose2d>& truth_pose = run.explore_meter->frame_truth();
    std::vector<std::pair<double, double>> xy;
    for (size_t f = 0; f < truth_pose.size() && f < job->frames_done(); ++f)
      xy.push_back({truth_pose[f].x_m, truth_pose[f].y_m});
    const std::vector<int32_t> truth = report::TrueRooms(*run.rooms, xy, {});
    nlohmann::json rooms =
        report::PlaceScoresJson(truth, report::RecordPlaces(truth, job->taken()));
    rooms["frames"] = xy.size();
    j["against_rooms"] = rooms;
  }
  return j;
}

// summary.json's `exploration`: the explorer's own account (`own`, the common section) and the
// meter's figures against the truth.
nlohmann::json ExplorationJson(const SimRun& run, const nlohmann::json& own,
                               SessionResult* result) {
  const tasks::ExploreTask& ex = *run.stack.explore();
  nlohmann::json j = run.explore_meter->Finish(ex.vantage() != nullptr ? &ex.map() : nullptr);
  j.update(own);
  const algorithms::Pose2d& s = run.scenario.start;
  j["start"] = {s.x_m, s.y_m, s.yaw_rad};
  j["collisions"] = run.sim->collisions();
  if (const tasks::PlaceJob* job = ex.finished_places(); job != nullptr)
    j["online_places"] = OnlinePlacesJson(run, job);
  result->exploration = j;
  return j;
}

}  // namespace

nlohmann::json ExploredMapJson(const SimRun& run) {
  const algorithms::ExploredMap& m = run.stack.explore()->map();
  algorithms::ReferenceMap ref;
  for (size_t i = 0; i < m.nodes().size(); ++i) {
    algorithms::ReferenceNode n;
    n.pose = m.nodes()[i].pose;
    n.xs.assign(m.xs(i).begin(), m.xs(i).end());
    n.ys.assign(m.ys(i).begin(), m.ys(i).end());
    ref.push_back(std::move(n));
  }
  nlohmann::json edges = nlohmann::json::array();
  for (const algorithms::ExploredEdge& e : m.edges()) {
    edges.push_back({{"from", e.from},
                     {"to", e.to},
                     {"relative", {e.relative.x_m, e.relative.y_m, e.relative.yaw_rad}},
                     {"cost_m", e.cost_m}});
  }
  // The pose graph's constraints (explored_map.h): what the laser matched, or odometry.
  nlohmann::json constraints = nlohmann::json::array();
  for (const algorithms::PoseConstraint& c : m.constraints()) {
    constraints.push_back({{"from", c.from},
                           {"to", c.to},
                           {"relative", {c.relative.x_m, c.relative.y_m, c.relative.yaw_rad}},
                           {"sqrt_info",
                            {c.sqrt_info(0, 0), c.sqrt_info(0, 1), c.sqrt_info(0, 2),
                             c.sqrt_info(1, 0), c.sqrt_info(1, 1), c.sqrt_info(1, 2),
                             c.sqrt_info(2, 0), c.sqrt_info(2, 1), c.sqrt_info(2, 2)}},
                           {"loop", c.robust}});
  }
  const algorithms::Pose2d& s = run.scenario.start;
  return {{"format", "toponav explored map"},  {"version", 1},
          {"frame", "odom at the start pose"}, {"start_in_world", {s.x_m, s.y_m, s.yaw_rad}},
          {"nodes", ReferenceMapJson(ref)},    {"edges", edges},
          {"constraints", constraints}};
}

namespace {

// summary.json's `coordinate_frames`: where the run's frames sit in the simulated world. Goals
// given on a map are in the map's frame; the truth, run.png and the world's picture are in the
// world's.
nlohmann::json FramesJson(const SimRun& run) {
  const algorithms::Pose2d& s = run.scenario.start;
  nlohmann::json j = {{"world", run.world.source},
                      {"start_in_world", {s.x_m, s.y_m, s.yaw_rad}},
                      {"odom", "starts at start_in_world"}};
  if (run.on_map) {
    const algorithms::Pose2d& m = run.map_in_world;
    j["map_in_world"] = {m.x_m, m.y_m, m.yaw_rad};
    j["start_in_map"] = {run.loaded.map_start.x_m, run.loaded.map_start.y_m,
                         run.loaded.map_start.yaw_rad};
    j["goals"] = "map frame (as given); tour.goals[].goal is the same goal in the world";
  }
  return j;
}

std::string PoseText(const algorithms::Pose2d& p) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.3f m, %.3f m, %.3f rad)", p.x_m, p.y_m, p.yaw_rad);
  return buf;
}

// The run's scalars against the truth, and the result's figures.
void AddTruthScalars(const SimRun& run, SessionResult* result, nlohmann::json* summary) {
  const hal::sim::SimEnvironment& sim = *run.sim;
  nlohmann::json& s = *summary;
  result->collisions = sim.collisions();
  result->goals_total = run.waypoints.size();
  result->goals_reached = run.stack.waypoints_reached();
  s["seed"] = run.config.executive.seed;
  s["config"] = run.config.source;
  s["world"] = run.world.source;
  s["scenario"] = run.scenario.source;
  s["collisions"] = result->collisions;
  s["goals_total"] = result->goals_total;
  s["goals_reached"] = result->goals_reached;
  s["obstacles_appeared"] = sim.obstacles_appeared();
  const auto& track = run.telemetry->track();
  if (!track.empty()) {
    s["odom_final"] = {{"x_m", track.back().odom_x_m}, {"y_m", track.back().odom_y_m}};
    s["truth_final"] = {
        {"x_m", sim.pose().x_m}, {"y_m", sim.pose().y_m}, {"yaw_rad", sim.pose().yaw_rad}};
  }
  s["safety_stop_frames"] = run.telemetry->stop_frames();
}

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

// A routed run's `route` and, on a tour, `tour`: its goals, not the last route's.
void AddRouteSections(const SimRun& run, SessionResult* result, nlohmann::json* summary) {
  const tasks::NavTask* nav = run.stack.nav();
  if (nav == nullptr || !nav->routed() || run.stack.explore() != nullptr) return;
  (*summary)["route"] = RouteJson(run);
  result->goals_total = nav->goals_total();
  result->goals_reached = nav->arrived();
  if (!run.tour_meter) return;
  const nlohmann::json tour = run.tour_meter->Json();
  (*summary)["tour"] = tour;
  result->goals_total = tour["goals_total"].get<size_t>();
  result->goals_reached = tour["goals_arrived"].get<size_t>();
}

}  // namespace

void AddSimSections(const SimRun& run, SessionResult* result, nlohmann::json* summary) {
  nlohmann::json& s = *summary;
  AddTruthScalars(run, result, summary);
  if (run.loc_meter) {  // beside the common section's keyframes
    if (!s["localization"].is_object()) s["localization"] = nlohmann::json::object();
    s["localization"].update(run.loc_meter->Json());
    result->loc_error_m_mean = run.loc_meter->error_m_mean();
    result->loc_error_rad_mean = run.loc_meter->error_rad_mean();
  }
  if (run.global_watch) s["global_start"] = GlobalStartJson(run);
  s["coordinate_frames"] = FramesJson(run);
  AddRouteSections(run, result, summary);
  result->controller = ToString(run.config.nav.controller);
  result->path_length_m = run.nav_meter ? run.nav_meter->path_m() : 0.0;
  if (run.stack.nav() != nullptr) s["navigation"] = NavigationJson(run, result);
  if (run.explore_meter) s["exploration"] = ExplorationJson(run, s["exploration"], result);
  result->peak_rss_kb = PeakRssKb();
  s["peak_rss_kb"] = result->peak_rss_kb;
}

void PrintResult(const SimArgs& args, const SimRun& run, const SessionResult& result) {
  std::cout << "start " << PoseText(run.scenario.start) << " in the world (" << run.world.source
            << ")";
  if (run.on_map) {
    std::cout << "; the map's frame sits at " << PoseText(run.map_in_world)
              << " in the world, the start at " << PoseText(run.loaded.map_start)
              << " in the map; goals are in the map's frame";
  }
  std::cout << "\n";
  if (run.stack.explore() == nullptr) {
    std::cout << "goals " << result.goals_reached << "/" << result.goals_total << ", ";
  }
  std::cout << "collisions " << result.collisions << "\n";
  if (!result.exploration.is_null()) {
    const nlohmann::json& e = result.exploration;
    std::cout << "exploration (" << e["method"].get<std::string>() << "): coverage "
              << e["coverage"].get<double>() << ", overlap " << e["overlap"].get<double>()
              << ", nodes " << e["nodes"] << ", path " << e["path_length_m"].get<double>() << " m, "
              << (e["finished"].get<bool>() ? "finished: " : "not finished: ")
              << e["end"].get<std::string>() << "\n";
  }
  if (!args.save_map_path.empty() && run.map_error.empty()) {
    std::cout << internal::SavedMapLine(args.save_map_path, run.saved_map) << "\n";
  }
  std::cout << "run_hash " << result.run_hash << "\n";
}

}  // namespace toponav::app::internal
