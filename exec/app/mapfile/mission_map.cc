#include "exec/app/mapfile/mission_map.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "exec/app/mapfile/map_tools.h"
#include "exec/app/stack/task_params.h"

namespace toponav::app::mapfile {

algorithms::TopoBuildParams TopoBuildParamsFrom(const Config& config) {
  algorithms::TopoBuildParams b;
  static_cast<algorithms::PlaceLearnerParams&>(b) = PlacesParamsFrom(config);
  return b;
}

std::vector<float> DfcValues(const algorithms::Dfc& dfc) {
  std::vector<float> v;
  v.reserve(kDfcValues);
  for (const auto& row : dfc.coeff)
    for (const auto& k : row)
      for (double x : k) v.push_back(static_cast<float>(x));
  return v;
}

bool DfcFromValues(const std::vector<float>& values, algorithms::Dfc* dfc) {
  if (values.size() != kDfcValues) return false;
  size_t i = 0;
  for (auto& row : dfc->coeff)
    for (auto& k : row)
      for (double& x : k) x = values[i++];
  return true;
}

size_t AddVisibilityEdges(algorithms::TopoMap* map, double radius_m, double reach_m,
                          double max_range_m, double cell_m, double margin_m) {
  if (map->nodes.size() < 2) return 0;
  const std::unique_ptr<algorithms::ScanGrid> grid = MapScanGrid(*map, cell_m, max_range_m);
  const int w = grid->width();
  // Distance (cells) from each free cell to the nearest cell that is not free.
  cv::Mat free(w, w, CV_8UC1);
  for (int cy = 0; cy < w; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      free.at<uint8_t>(cy, cx) = grid->state(cx, cy) == algorithms::CellState::kFree ? 255 : 0;
    }
  }
  cv::Mat clearance;
  cv::distanceTransform(free, clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double need_cells = (radius_m + margin_m) / cell_m;
  auto clear = [&](const algorithms::Pose2d& a, const algorithms::Pose2d& b) {
    const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * cell_m))));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      const int cx = grid->CellX(a.x_m + t * (b.x_m - a.x_m));
      const int cy = grid->CellY(a.y_m + t * (b.y_m - a.y_m));
      if (!grid->InBounds(cx, cy) || clearance.at<float>(cy, cx) < need_cells) return false;
    }
    return true;
  };
  std::set<std::pair<uint32_t, uint32_t>> have;
  for (const algorithms::TopoEdge& e : map->edges) {
    have.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
  }
  size_t added = 0;
  const uint32_t n = static_cast<uint32_t>(map->nodes.size());
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j = i + 1; j < n; ++j) {
      const algorithms::Pose2d &a = map->nodes[i].pose, &b = map->nodes[j].pose;
      const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
      if (len > reach_m || have.count({i, j}) != 0 || !clear(a, b)) continue;
      map->edges.push_back({i, j, algorithms::Between(a, b), len});
      ++added;
    }
  }
  return added;
}

algorithms::ReferenceMap ReferenceMapFrom(const algorithms::TopoMap& map) {
  algorithms::ReferenceMap ref;
  for (const algorithms::TopoNode& n : map.nodes) {
    algorithms::ReferenceNode r;
    r.pose = n.pose;
    r.xs.assign(n.xs.begin(), n.xs.end());
    r.ys.assign(n.ys.begin(), n.ys.end());
    if (DfcFromValues(n.descriptor, &r.dfc)) r.descriptor = algorithms::Describe(r.dfc);
    ref.push_back(std::move(r));
  }
  return ref;
}

namespace {

// The appearance stream the explore task recorded, and the frame recorded at each of its map's
// complete nodes (-1: none).
algorithms::PlaceStream PlaceStreamOf(const tasks::ExploreTask& explore,
                                      std::vector<int32_t>* node_frame) {
  algorithms::PlaceStream stream;
  for (size_t i = 0; i < explore.place_frames(); ++i) {
    stream.cameras.push_back(explore.frame_descriptor(i));
    stream.depths.push_back(explore.frame_depths(i));
    stream.poses.push_back(explore.frame_pose(i));
  }
  node_frame->clear();
  for (size_t i = 0; i < explore.map().complete_nodes(); ++i)
    node_frame->push_back(explore.node_frame(i));
  return stream;
}

}  // namespace

algorithms::TopoMap MissionMap(const tasks::ExploreTask& explore, const Config& config,
                               const algorithms::Pose2d* world_origin, MapPlaces places) {
  const algorithms::ExploredMap& explored = explore.map();
  auto appearance = [&explore](size_t i) { return explore.appearance(i); };
  algorithms::TopoMap map;
  map.frame = "odom at the mission's start";
  if (world_origin != nullptr) {
    map.has_world_origin = true;
    map.world_origin = *world_origin;
  }
  for (size_t i = 0; i < explored.complete_nodes(); ++i) {  // not one being added
    algorithms::TopoNode n;
    n.pose = explored.nodes()[i].pose;
    n.xs.assign(explored.xs(i).begin(), explored.xs(i).end());
    n.ys.assign(explored.ys(i).begin(), explored.ys(i).end());
    if (const algorithms::Dfc* dfc = appearance(i); dfc != nullptr) n.descriptor = DfcValues(*dfc);
    map.nodes.push_back(std::move(n));
  }
  for (const algorithms::ExploredEdge& e : explored.edges()) {  // every edge's nodes are complete
    map.edges.push_back({e.from, e.to, e.relative, e.cost_m});
  }
  AddVisibilityEdges(&map, config.robot.radius_m, config.explore.tau_max_m,
                     config.explore.tau_max_m);
  if (const tasks::PlaceJob* online =
          places == MapPlaces::kLearnedOnline ? explore.finished_places() : nullptr;
      online != nullptr && online->learner().memory().size() > 0 &&
      online->node_entry().size() == map.nodes.size()) {
    // The places the robot learned as it explored (place_job.h).
    for (size_t i = 0; i < map.nodes.size(); ++i) map.nodes[i].place = online->node_entry()[i];
    algorithms::PlacesFromEntries(online->learner().memory(), TopoBuildParamsFrom(config).criterion,
                                  &map);
  } else if (explore.place_frames() > 0) {
    std::vector<int32_t> node_frame;
    const algorithms::PlaceStream stream = PlaceStreamOf(explore, &node_frame);
    algorithms::BuildPlaces(TopoBuildParamsFrom(config), stream, node_frame, &map);
  } else {
    algorithms::BuildPlaces(TopoBuildParamsFrom(config), {}, &map);
  }
  return map;
}

}  // namespace toponav::app::mapfile
