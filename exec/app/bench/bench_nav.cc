#include "exec/app/bench/bench_nav.h"
#include "exec/app/bench/sim_probe.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <queue>
#include <sstream>
#include <vector>

#include "exec/app/session/session.h"

namespace toponav::app::bench {

namespace {

// The BARN challenge's reference path length for world_<N>.world, from barn_path_lengths.csv
// beside the world's folder or one level up (as in the shared data); < 0 when unknown.
double BarnReferenceLength(const std::string& world_path) {
  const std::string stem = std::filesystem::path(world_path).stem().string();
  if (!stem.starts_with("world_")) return -1.0;
  const std::string index = stem.substr(6);
  for (const std::filesystem::path& csv :
       {std::filesystem::path(world_path).parent_path() / "barn_path_lengths.csv",
        std::filesystem::path(world_path).parent_path().parent_path() / "barn_path_lengths.csv"}) {
    std::ifstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string idx, cells, length;
      if (std::getline(ss, idx, ',') && std::getline(ss, cells, ',') &&
          std::getline(ss, length, ',') && idx == index) {
        char* end = nullptr;
        const double v = std::strtod(length.c_str(), &end);
        if (end != length.c_str()) return v;
      }
    }
  }
  return -1.0;
}

}  // namespace

namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// The cells whose centre keeps clearance_m from every wall, and the 8-connected moves over them
// that ShortestTourLength and ReachableGoals share.
struct FreeGrid {
  FreeGrid(const algorithms::OccupancyGrid& grid, double clearance_m)
      : world(grid), w(grid.width()), free(static_cast<size_t>(grid.width()) * grid.height(), 0) {
    const double res = grid.resolution_m();
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < w; ++x) {
        const double cx = grid.origin_x_m() + (x + 0.5) * res;
        const double cy = grid.origin_y_m() + (y + 0.5) * res;
        free[Index(x, y)] = grid.DiskOverlaps(cx, cy, clearance_m) ? 0 : 1;
      }
    }
  }
  size_t Index(int x, int y) const { return static_cast<size_t>(y) * w + x; }
  // Move k from (x, y): a diagonal may not cut a corner (both cells beside it free).
  bool NoCornerCut(int x, int y, int k) const {
    return k < 4 || (free[Index(x + kDx[k], y)] && free[Index(x, y + kDy[k])]);
  }
  const algorithms::OccupancyGrid& world;
  int w;
  std::vector<uint8_t> free;
};

std::vector<bool> ReachableOn(const FreeGrid& g, const algorithms::Pose2d& start,
                              const std::vector<algorithms::Pose2d>& goals) {
  std::vector<bool> out(goals.size(), false);
  const algorithms::OccupancyGrid& world = g.world;
  const int sx = world.CellX(start.x_m), sy = world.CellY(start.y_m);
  if (!world.InBounds(sx, sy)) return out;
  // The start's component over free cells by the legs' moves; the start cell itself may sit
  // within the clearance.
  std::vector<uint8_t> seen(g.free.size(), 0);
  std::vector<size_t> stack{g.Index(sx, sy)};
  seen[stack[0]] = 1;
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(i % g.w), y = static_cast<int>(i / g.w);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!world.InBounds(nx, ny)) continue;
      const size_t j = g.Index(nx, ny);
      if (!g.free[j] || seen[j] || !g.NoCornerCut(x, y, k)) continue;
      seen[j] = 1;
      stack.push_back(j);
    }
  }
  for (size_t k = 0; k < goals.size(); ++k) {
    const int gx = world.CellX(goals[k].x_m), gy = world.CellY(goals[k].y_m);
    if (!world.InBounds(gx, gy)) continue;
    const size_t gi = g.Index(gx, gy);
    if (seen[gi]) {
      out[k] = true;
      continue;
    }
    if (g.free[gi]) continue;  // a free cell outside the start's component
    // A goal within the clearance: reachable when a move from the component enters its cell
    // (the moves are symmetric, so the move from the goal's cell back is tested).
    for (int m = 0; m < 8 && !out[k]; ++m) {
      const int nx = gx + kDx[m], ny = gy + kDy[m];
      out[k] = world.InBounds(nx, ny) && seen[g.Index(nx, ny)] && g.NoCornerCut(gx, gy, m);
    }
  }
  return out;
}

double ShortestTourOn(const FreeGrid& g, const algorithms::Pose2d& start,
                      const std::vector<algorithms::Pose2d>& goals) {
  const algorithms::OccupancyGrid& world = g.world;
  const int w = g.w;
  const double res = world.resolution_m();
  const std::vector<uint8_t>& free = g.free;
  const auto leg = [&](const algorithms::Pose2d& a, const algorithms::Pose2d& b) {
    const int ax = world.CellX(a.x_m), ay = world.CellY(a.y_m);
    const int bx = world.CellX(b.x_m), by = world.CellY(b.y_m);
    if (!world.InBounds(ax, ay) || !world.InBounds(bx, by)) return -1.0;
    std::vector<double> dist(free.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> q;
    const int src = ay * w + ax, dst = by * w + bx;
    dist[src] = 0.0;
    q.emplace(0.0, src);
    while (!q.empty()) {
      const auto [d, i] = q.top();
      q.pop();
      if (d > dist[i]) continue;
      if (i == dst) return d;
      const int x = i % w, y = i / w;
      for (int k = 0; k < 8; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (!world.InBounds(nx, ny)) continue;
        const int j = ny * w + nx;
        // The end cells may sit within the clearance (a goal near a wall); the rest may not.
        if (!free[j] && j != dst) continue;
        if (!g.NoCornerCut(x, y, k)) continue;
        const double nd = d + (k < 4 ? res : res * M_SQRT2);
        if (nd < dist[j]) {
          dist[j] = nd;
          q.emplace(nd, j);
        }
      }
    }
    return -1.0;
  };
  double total = 0.0;
  algorithms::Pose2d from = start;
  for (const algorithms::Pose2d& goal : goals) {
    const double l = leg(from, goal);
    if (l < 0.0) return -1.0;
    total += l;
    from = goal;
  }
  return total;
}

}  // namespace

std::vector<bool> ReachableGoals(const algorithms::OccupancyGrid& world,
                                 const algorithms::Pose2d& start,
                                 const std::vector<algorithms::Pose2d>& goals, double clearance_m) {
  return ReachableOn(FreeGrid(world, clearance_m), start, goals);
}

double ShortestTourLength(const algorithms::OccupancyGrid& world, const algorithms::Pose2d& start,
                          const std::vector<algorithms::Pose2d>& goals, double clearance_m) {
  return ShortestTourOn(FreeGrid(world, clearance_m), start, goals);
}

namespace {

// One controller's run as bench nav reports it: goals, collisions, time, path against the
// shortest, arrival headings (by ground truth and by odometry), controller CPU.
nlohmann::json RunJson(const std::string& planner, const SessionResult& r, double shortest,
                       const std::string& out_dir) {
  size_t arrived = 0;
  nlohmann::json headings = nlohmann::json::array();
  nlohmann::json headings_odom = nlohmann::json::array();
  nlohmann::json outcomes = nlohmann::json::array();
  for (const SessionResult::Goal& g : r.goals) {
    arrived += g.outcome == "arrived" ? 1 : 0;
    headings.push_back(g.heading_error_rad);
    headings_odom.push_back(g.heading_error_odom_rad);
    outcomes.push_back(g.outcome);
  }
  // Means over the goals arrived at: by ground truth (what the thesis measured externally) and
  // by the robot's odometry (the controller's own error, without odometry drift).
  double mean_heading = 0.0, mean_heading_odom = 0.0;
  for (const SessionResult::Goal& g : r.goals) {
    if (g.outcome != "arrived") continue;
    mean_heading += g.heading_error_rad / static_cast<double>(arrived);
    mean_heading_odom += g.heading_error_odom_rad / static_cast<double>(arrived);
  }
  return {
      {"planner", planner},
      {"success", arrived == r.goals.size() && r.collisions == 0},
      {"goals_arrived", arrived},
      {"goals_total", r.goals.size()},
      {"goal_outcomes", outcomes},
      {"collisions", r.collisions},
      {"time_s", r.nav_time_s},
      {"path_length_m", r.path_length_m},
      {"shortest_path_m", shortest},
      {"normalized_path_length", shortest > 0.0 ? r.path_length_m / shortest : 0.0},
      {"heading_error_rad", headings},
      {"heading_error_rad_mean", mean_heading},
      {"heading_error_odom_rad", headings_odom},
      {"heading_error_odom_rad_mean", mean_heading_odom},
      {"controller_us_p50", r.drive_cpu_us_p50},
      {"controller_us_p99", r.drive_cpu_us_p99},
      {"run_hash", r.run_hash},
      {"out", out_dir},
  };
}

// The BARN challenge's rule: within 1 m of the goal, no collision, under 100 s; score =
// success * T_opt / clip(t, 2 T_opt, 8 T_opt) with T_opt = reference length / 2 m/s (the 2026
// rule, at most 0.5); `score_2022` clips at 4 T_opt (the 2022-2025 rule, at most 0.25).
nlohmann::json BarnJson(const SessionResult& r, const std::string& world_path, double shortest) {
  const SessionResult::Goal& g = r.goals.back();
  const bool success =
      r.collisions == 0 && g.position_error_m <= 1.0 && g.end_s > 0.0 && g.end_s < 100.0;
  double reference = BarnReferenceLength(world_path);
  const bool reference_known = reference > 0.0;
  if (!reference_known) reference = shortest;
  const double t_opt = reference / 2.0;
  const auto score = [&](double clip_low) {
    const double t = std::clamp(g.end_s, clip_low * t_opt, 8.0 * t_opt);
    return success && t > 0.0 ? t_opt / t : 0.0;
  };
  return {{"success", success},
          {"score", score(2.0)},
          {"score_2022", score(4.0)},
          {"t_opt_s", t_opt},
          {"reference", reference_known ? "barn_path_lengths.csv" : "own shortest path"},
          {"kobuki_time_s", g.end_s}};
}

}  // namespace

int BenchNav(const BenchNavArgs& args, nlohmann::json* out) {
  SimArgs probe;
  probe.config = args.config;
  probe.scenario_path = args.scenario;
  probe.world_path = args.world;
  hal::sim::Scenario scenario;
  hal::sim::World world;
  if (!ProbeSimWorld(probe, "no goals to navigate to", &scenario, &world)) return 2;
  const bool barn = scenario.world_path.ends_with(".world");
  // The reference for the normalized path length: the shortest path keeping the robot's radius
  // from the walls of the world as it is at the start (obstacles that appear later are not in it).
  // One free grid for both (a building's is millions of cells).
  const FreeGrid free(world.grid, args.config.robot.radius_m);
  const double shortest = ShortestTourOn(free, scenario.start, scenario.goals);
  const std::vector<bool> reachable = ReachableOn(free, scenario.start, scenario.goals);
  std::vector<std::string> planners;
  if (args.planner == "both" || args.planner == "reactive") planners.push_back("reactive");
  if (args.planner == "both" || args.planner == "astar-dwa") planners.push_back("astar-dwa");
  nlohmann::json runs = nlohmann::json::array();
  for (const std::string& planner : planners) {
    SimArgs sim = probe;
    sim.config.nav.controller = *ParseNavController(planner);
    sim.out_dir = args.out_dir + "/" + planner;
    sim.quiet = true;
    const SessionResult r = RunSim(sim);
    if (r.exit_code == 2) {
      // The scenario was checked above, so this is the stack refusing the config, for example
      // a task table that does not fit its frames (A* + DWA's budget with localization on).
      runs.push_back({{"planner", planner},
                      {"success", false},
                      {"error", "the stack refused this config (exit 2, reason on stderr)"}});
      continue;
    }
    nlohmann::json run = RunJson(planner, r, shortest, sim.out_dir);
    if (barn) run["barn"] = BarnJson(r, scenario.world_path, shortest);
    // Arrivals among the goals the true map lets the robot reach (odometry drift still moves
    // the goals it is given; see docs/benchmarks/navigation.md).
    size_t arrived_reachable = 0;
    for (size_t g = 0; g < r.goals.size() && g < reachable.size(); ++g) {
      arrived_reachable += reachable[g] && r.goals[g].outcome == "arrived" ? 1 : 0;
    }
    run["goals_arrived_reachable"] = arrived_reachable;
    runs.push_back(run);
  }
  *out = {{"scenario", scenario.source},
          {"world", world.source},
          {"goals", scenario.goals.size()},
          {"goals_reachable", std::count(reachable.begin(), reachable.end(), true)},
          {"goal_reachable", reachable},
          {"v_max_mps", args.config.nav.task.reactive.v_max_mps},
          {"peer", "astar-dwa (thesis section 2.5, appendix A)"},
          {"runs", runs}};
  return 0;
}

}  // namespace toponav::app::bench
