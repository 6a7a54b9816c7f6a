#include "exec/app/mapfile/mission_map.h"

#include "exec/app/stack/task_params.h"

namespace toponav::app::mapfile {

algorithms::TopoBuildParams TopoBuildParamsFrom(const Config& config) {
  const PlacesParams p = PlacesParamsFrom(config);
  algorithms::TopoBuildParams b;
  b.detect_features = p.detect_features;
  b.memory_features = p.memory_features;
  b.detector = p.detector;
  b.memory = p.memory;
  return b;
}

algorithms::TopoMap MissionMap(const algorithms::ExploredMap& explored, const Config& config,
                               const algorithms::Pose2d* world_origin) {
  algorithms::TopoMap map;
  map.frame = "odom at the mission's start";
  if (world_origin != nullptr) {
    map.has_world_origin = true;
    map.world_origin = *world_origin;
  }
  for (size_t i = 0; i < explored.nodes().size(); ++i) {
    algorithms::TopoNode n;
    n.pose = explored.nodes()[i].pose;
    n.xs.assign(explored.xs(i).begin(), explored.xs(i).end());
    n.ys.assign(explored.ys(i).begin(), explored.ys(i).end());
    map.nodes.push_back(std::move(n));
  }
  for (const algorithms::ExploredEdge& e : explored.edges()) {
    map.edges.push_back({e.from, e.to, e.relative, e.cost_m});
  }
  algorithms::BuildPlaces(TopoBuildParamsFrom(config), {}, &map);
  return map;
}

}  // namespace toponav::app::mapfile
