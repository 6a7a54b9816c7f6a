// The pictures of a simulated run: run.png (the world, the track, laser points, goals, the
// controller's disks or A* path), the explore mission's map.png and explored_map.json, and the
// last panorama.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "exec/app/report/canvas.h"
#include "exec/app/report/explore_png.h"
#include "exec/app/report/run_png.h"
#include "exec/app/session/sim_run.h"

namespace toponav::app::internal {
namespace {

// The obstacles that appeared by the end, as circles (a polygon's bounding circle).
std::vector<std::array<double, 3>> AppearedObstacles(const SimRun& run, double end_s) {
  std::vector<std::array<double, 3>> out;
  for (const hal::sim::SimObstacle& o : run.scenario.obstacles) {
    if (o.appear_s > end_s) continue;
    if (o.circle) {
      out.push_back({o.x_m, o.y_m, o.r_m});
    } else if (!o.polygon.empty()) {
      double cx = 0.0, cy = 0.0, r = 0.0;
      for (const auto& v : o.polygon) cx += v.x_m, cy += v.y_m;
      cx /= static_cast<double>(o.polygon.size());
      cy /= static_cast<double>(o.polygon.size());
      for (const auto& v : o.polygon) r = std::max(r, std::hypot(v.x_m - cx, v.y_m - cy));
      out.push_back({cx, cy, r});
    }
  }
  return out;
}

// A map run's picture in the map's frame, as `map png` draws the map: every world point through
// the inverse of map_in_world, the world's walls resampled into a grid aligned with the map.
struct MapFramePicture {
  std::vector<report::TrackPoint> track;
  std::vector<std::pair<float, float>> points;
  algorithms::OccupancyGrid walls{0, 0, 0.05, 0.0, 0.0};
};

// The world's occupied cells, their centres in the map's frame, in a grid of the same cells.
algorithms::OccupancyGrid WallsInMapFrame(const algorithms::Pose2d& map_in_world,
                                          const algorithms::OccupancyGrid& world) {
  std::vector<std::pair<double, double>> occupied;
  report::Bounds box;
  const double r = world.resolution_m();
  for (int cy = 0; cy < world.height(); ++cy) {
    for (int cx = 0; cx < world.width(); ++cx) {
      if (!world.Occupied(cx, cy)) continue;
      const algorithms::Pose2d m = algorithms::Between(
          map_in_world,
          {world.origin_x_m() + (cx + 0.5) * r, world.origin_y_m() + (cy + 0.5) * r, 0.0});
      occupied.emplace_back(m.x_m, m.y_m);
      box.Grow(m.x_m, m.y_m);
    }
  }
  if (box.empty()) return algorithms::OccupancyGrid(0, 0, r, 0.0, 0.0);
  // The origin half a cell off the centres: a centre never falls on a cell's edge, where rounding
  // would drop one cell and double the next (the stripes of an unrotated map).
  algorithms::OccupancyGrid walls(static_cast<int>((box.max_x - box.min_x) / r) + 3,
                                  static_cast<int>((box.max_y - box.min_y) / r) + 3, r,
                                  box.min_x - 1.5 * r, box.min_y - 1.5 * r);
  for (const auto& [x, y] : occupied) {
    walls.Set(static_cast<int>((x - walls.origin_x_m()) / r),
              static_cast<int>((y - walls.origin_y_m()) / r), true);
  }
  return walls;
}

void ToMapFrame(const algorithms::Pose2d& map_in_world, const algorithms::OccupancyGrid& world,
                report::PictureInput* p, MapFramePicture* out) {
  auto to_map = [&](double x, double y) { return algorithms::Between(map_in_world, {x, y, 0.0}); };
  out->track = *p->track;
  for (report::TrackPoint& t : out->track) {
    const algorithms::Pose2d o = to_map(t.odom_x_m, t.odom_y_m);
    const algorithms::Pose2d g = to_map(t.truth_x_m, t.truth_y_m);
    t.odom_x_m = o.x_m, t.odom_y_m = o.y_m, t.truth_x_m = g.x_m, t.truth_y_m = g.y_m;
  }
  for (const auto& [x, y] : *p->laser_points) {
    const algorithms::Pose2d m = to_map(x, y);
    out->points.emplace_back(static_cast<float>(m.x_m), static_cast<float>(m.y_m));
  }
  for (algorithms::Pose2d& g : p->goals) g = algorithms::Between(map_in_world, g);
  for (algorithms::Pose2d& q : p->path) q = algorithms::Between(map_in_world, q);
  for (auto* circles : {&p->appeared, &p->disks}) {
    for (auto& c : *circles) {
      const algorithms::Pose2d m = to_map(c[0], c[1]);
      c[0] = m.x_m, c[1] = m.y_m;
    }
  }
  out->walls = WallsInMapFrame(map_in_world, world);
  p->world = &out->walls;
  p->track = &out->track;
  p->laser_points = &out->points;
}

// An explore mission's explored_map.json and map.png (coverage, nodes and edges, world frame).
void DrawExploration(const SimArgs& args, const SimRun& run, const tasks::ExploreTask& ex,
                     const SessionResult& result) {
  std::string error;
  if (ex.vantage() != nullptr) {
    const exec::Status s = internal::WriteJson(args.out_dir + "/explored_map.json",
                                               ExploredMapJson(run), "explored map");
    if (!s.ok()) spdlog::error("{}", s.message());
  }
  const ExploreMeter& m = *run.explore_meter;
  report::ExplorePicture map;
  const nlohmann::json& e = result.exploration;
  map.title = "toponav explore, world frame (" + e.value("method", std::string()) +
              "): " + run.world.source + ", " + std::to_string(e.value("nodes", 0)) +
              " nodes, coverage " + std::to_string(e.value("coverage", 0.0)).substr(0, 5) +
              ", overlap " + std::to_string(e.value("overlap", 0.0)).substr(0, 4);
  map.world = &run.sim->world();
  map.cover = &m.coverage_cells();
  map.overlap = &m.overlap_cells();
  map.width = m.cover_width();
  map.height = m.cover_height();
  map.cell_m = m.cover_cell_m();
  map.origin_x_m = m.cover_origin_x_m();
  map.origin_y_m = m.cover_origin_y_m();
  map.track = m.track();
  if (ex.vantage() != nullptr) {
    // The estimates live in the odom frame, which starts at the start pose.
    for (const algorithms::ExploredNode& n : ex.map().nodes()) {
      map.nodes.push_back(algorithms::Compose(run.scenario.start, n.pose));
    }
    for (const algorithms::ExploredEdge& ed : ex.map().edges())
      map.edges.push_back({ed.from, ed.to});
  } else {
    for (const algorithms::Pose2d& g : ex.frontier()->goals()) {
      map.nodes.push_back(algorithms::Compose(run.scenario.start, g));
    }
  }
  if (!report::WriteExplorePng(args.out_dir + "/map.png", map, &error)) spdlog::warn("{}", error);
}

}  // namespace

// run.png (map, track, laser points, goals, disks or the A* path) and panorama.png.
void Draw(const SimArgs& args, const SimRun& run, const SessionResult& result) {
  report::PictureInput picture;
  const std::string goals = run.stack.explore() != nullptr
                                ? std::string("exploration")
                                : std::to_string(result.goals_reached) + "/" +
                                      std::to_string(result.goals_total) + " goals";
  picture.title = "toponav sim (world frame): " + run.world.source + ", " +
                  std::to_string(result.frames) + " frames, " + goals + ", " +
                  std::to_string(result.collisions) + " collisions";
  picture.world = &run.sim->world();
  picture.track = &run.telemetry->track();
  picture.laser_points = &run.telemetry->laser_points();
  picture.goals = run.on_map ? run.tour_world : run.scenario.goals;
  picture.has_truth = true;
  picture.appeared = AppearedObstacles(run, run.Seconds(result.frames));
  if (const tasks::NavTask* nav = run.stack.nav(); nav != nullptr) {
    // The controller's frame -> world: through the start pose from odom; a saved map's frame
    // sits at its world origin.
    const algorithms::Pose2d origin = nav->use_map_pose() ? run.map_in_world : run.scenario.start;
    if (nav->reactive() != nullptr) {
      for (const algorithms::Disk& d : nav->reactive()->obstacles()) {
        const algorithms::Pose2d w = algorithms::Compose(origin, {d.x_m, d.y_m, 0.0});
        picture.disks.push_back({w.x_m, w.y_m, d.r_m});
      }
    }
    if (nav->astar_dwa() != nullptr) {
      for (const algorithms::Pose2d& q : nav->astar_dwa()->path()) {
        picture.path.push_back(algorithms::Compose(origin, {q.x_m, q.y_m, 0.0}));
      }
    }
  }
  MapFramePicture in_map;
  if (run.on_map) {  // drawn as the map is, so that run.png lines up with `map png`
    ToMapFrame(run.map_in_world, run.sim->world(), &picture, &in_map);
    const size_t at = picture.title.find("(world frame)");
    picture.title.replace(at, 13, "(the map's frame)");
  }
  std::string error;
  if (!report::WriteRunPng(args.out_dir + "/run.png", picture, &error)) spdlog::warn("{}", error);
  if (const tasks::ExploreTask* ex = run.stack.explore(); ex != nullptr) {
    DrawExploration(args, run, *ex, result);
  }
  if (auto pano = run.executive->bus().Peek<tasks::PanoramaMsg>(tasks::kChannelPanorama);
      pano.has_value()) {
    const hal::sim::SimPose& p = run.sim->pose();
    char caption[160];
    std::snprintf(caption, sizeof(caption),
                  "last panorama, t = %.1f s, robot at (%.2f m, %.2f m, %.2f rad) in the world",
                  run.Seconds(result.frames), p.x_m, p.y_m, p.yaw_rad);
    if (!report::WritePanoramaPng(args.out_dir + "/panorama.png", pano.value(), caption, &error))
      spdlog::warn("{}", error);
  }
}

}  // namespace toponav::app::internal
