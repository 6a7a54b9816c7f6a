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

algorithms::TopoMap MissionMap(const algorithms::ExploredMap& explored,
                               const std::function<const algorithms::Dfc*(size_t)>& appearance,
                               const Config& config, const algorithms::Pose2d* world_origin) {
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
    if (const algorithms::Dfc* dfc = appearance(i); dfc != nullptr) n.descriptor = DfcValues(*dfc);
    map.nodes.push_back(std::move(n));
  }
  for (const algorithms::ExploredEdge& e : explored.edges()) {
    map.edges.push_back({e.from, e.to, e.relative, e.cost_m});
  }
  // The camera part of the places' features when every node has its appearance.
  std::vector<algorithms::AppearanceDescriptor> cameras;
  for (size_t i = 0; i < map.nodes.size(); ++i) {
    const algorithms::Dfc* dfc = appearance(i);
    if (dfc == nullptr) {
      cameras.clear();
      break;
    }
    cameras.push_back(algorithms::Describe(*dfc));
  }
  algorithms::BuildPlaces(TopoBuildParamsFrom(config), cameras, &map);
  return map;
}

}  // namespace toponav::app::mapfile
