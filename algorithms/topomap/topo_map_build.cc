#include "algorithms/topomap/topo_map_build.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace toponav::algorithms {
namespace {

// Every node without a place takes the place of a neighbour that has one, nearest along the
// edges first (breadth-first from the placed nodes, in index order).
void FillUnplaced(TopoMap* map) {
  std::vector<std::vector<uint32_t>> adj(map->nodes.size());
  for (const TopoEdge& e : map->edges) {
    adj[e.from].push_back(e.to);
    adj[e.to].push_back(e.from);
  }
  std::vector<uint32_t> queue;
  for (uint32_t i = 0; i < map->nodes.size(); ++i) {
    if (map->nodes[i].place >= 0) queue.push_back(i);
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    for (uint32_t j : adj[queue[q]]) {
      if (map->nodes[j].place >= 0) continue;
      map->nodes[j].place = map->nodes[queue[q]].place;
      queue.push_back(j);
    }
  }
}

}  // namespace

void BubbleDepths(const LaserBubble& bubble, std::span<float> depths_m) {
  for (size_t i = 0; i < depths_m.size(); ++i) {
    depths_m[i] = static_cast<float>(bubble.range_m(static_cast<int>(i)));
  }
}

std::vector<PlaceEdge> PlaceEdges(const TopoMap& map) {
  std::map<std::pair<int32_t, int32_t>, double> joined;
  for (const TopoEdge& e : map.edges) {
    int32_t a = map.nodes[e.from].place, b = map.nodes[e.to].place;
    if (a < 0 || b < 0 || a == b) continue;
    if (a > b) std::swap(a, b);
    const TopoPlace& pa = map.places[static_cast<size_t>(a)];
    const TopoPlace& pb = map.places[static_cast<size_t>(b)];
    joined[{a, b}] =
        std::hypot(pa.centroid_x_m - pb.centroid_x_m, pa.centroid_y_m - pb.centroid_y_m);
  }
  std::vector<PlaceEdge> edges;
  for (const auto& [ab, d] : joined) edges.push_back({ab.first, ab.second, d});
  return edges;
}

void BuildPlaces(const TopoBuildParams& params, std::span<const AppearanceDescriptor> cameras,
                 TopoMap* map) {
  PlaceStream stream;
  stream.cameras.assign(cameras.begin(), cameras.end());
  std::vector<int32_t> node_frame(map->nodes.size());
  BubbleParams bubble_params;
  bubble_params.bins = kBubbleBins;
  bubble_params.max_range_m = params.detect_features.max_range_m;
  LaserBubble bubble(bubble_params);
  for (size_t i = 0; i < map->nodes.size(); ++i) {
    const TopoNode& n = map->nodes[i];
    std::array<float, kBubbleBins> depths{};
    bubble.Build(n.xs, n.ys);
    BubbleDepths(bubble, depths);
    stream.depths.push_back(depths);
    stream.poses.push_back(n.pose);
    node_frame[i] = static_cast<int32_t>(i);
  }
  BuildPlaces(params, stream, node_frame, map);
}

void BuildPlaces(const TopoBuildParams& params, const PlaceStream& stream,
                 std::span<const int32_t> node_frame, TopoMap* map) {
  PlaceLearner learner(params);
  const size_t frames = stream.depths.size();
  std::vector<int32_t> frame_place(frames, -1);
  // A detected place's frames take the memory place that took it (none: the memory is full,
  // and these nodes are placed by their neighbours).
  auto take = [&](const LearnedPlace& l) {
    if (l.entry < 0) return;
    for (uint32_t i = l.first; i <= l.last && i < frames; ++i) frame_place[i] = l.entry;
  };
  const AppearanceDescriptor none{};
  auto camera = [&](size_t i) -> const AppearanceDescriptor& {
    return stream.cameras.empty() ? none : stream.cameras[i];
  };
  LearnedPlace place;
  for (size_t i = 0; i < frames; ++i) {
    const Pose2d pose = i < stream.poses.size() ? stream.poses[i] : Pose2d{};
    if (learner.Add(camera(i), stream.depths[i], BubbleFramePose(pose), static_cast<uint32_t>(i),
                    &place)) {
      take(place);
    }
  }
  while (learner.Flush(&place)) take(place);
  if (learner.memory().size() == 0 && frames > 0) {
    // Not one place reached plenitude: the whole map is one place.
    learner.LearnFrame(camera(0), stream.depths[0], static_cast<int>(frames));
    frame_place[0] = 0;
  }
  for (size_t i = 0; i < map->nodes.size(); ++i) {
    const int32_t f = i < node_frame.size() ? node_frame[i] : -1;
    map->nodes[i].place = f >= 0 && static_cast<size_t>(f) < frames ? frame_place[f] : -1;
  }
  PlacesFromEntries(learner.memory(), params.criterion, map);
}

void PlacesFromEntries(const PlaceMemory& memory, LevelCriterion criterion, TopoMap* map) {
  if (memory.size() > 0 && !map->nodes.empty() &&
      std::all_of(map->nodes.begin(), map->nodes.end(),
                  [](const TopoNode& n) { return n.place < 0; })) {
    map->nodes[0].place = 0;
  }
  FillUnplaced(map);

  // Places: one per memory entry that nodes belong to, in entry order (the memory also keeps
  // places seen only between nodes, for recognition).
  const size_t n = memory.size();
  std::vector<int32_t> place_of_entry(n, -1);
  map->places.clear();
  for (size_t k = 0; k < n; ++k) {
    for (const TopoNode& node : map->nodes) {
      if (node.place != static_cast<int32_t>(k)) continue;
      place_of_entry[k] = static_cast<int32_t>(map->places.size());
      TopoPlace pl;
      pl.memory = static_cast<int32_t>(k);
      map->places.push_back(pl);
      break;
    }
  }
  for (TopoNode& node : map->nodes) {
    if (node.place >= 0) node.place = place_of_entry[static_cast<size_t>(node.place)];
  }
  for (const TopoNode& node : map->nodes) {
    if (node.place < 0) continue;
    TopoPlace& pl = map->places[static_cast<size_t>(node.place)];
    pl.centroid_x_m += node.pose.x_m;
    pl.centroid_y_m += node.pose.y_m;
    ++pl.nodes;
  }
  for (TopoPlace& pl : map->places) {
    if (pl.nodes == 0) continue;
    pl.centroid_x_m /= pl.nodes;
    pl.centroid_y_m /= pl.nodes;
  }
  TopoMemory& tm = map->memory;
  tm = TopoMemory{};
  tm.dims = static_cast<uint32_t>(memory.dims());
  for (size_t k = 0; k < n; ++k) {
    const std::span<const float> m = memory.mean(static_cast<int32_t>(k));
    tm.means.emplace_back(m.begin(), m.end());
    tm.frames.push_back(static_cast<uint32_t>(memory.frames(static_cast<int32_t>(k))));
    tm.pi.push_back(memory.pi(static_cast<int32_t>(k)));
    tm.lambda.push_back(memory.lambda(static_cast<int32_t>(k)));
  }

  // The spatial hierarchy over the places.
  const std::vector<PlaceEdge> edges = PlaceEdges(*map);
  map->levels.clear();
  if (map->places.empty()) return;
  const SlinkHierarchy slink(static_cast<int32_t>(map->places.size()), edges, criterion);
  for (int i = 0; i < slink.num_levels(); ++i) {
    TopoLevel level;
    level.height_m = slink.level_height(i);
    level.size = static_cast<uint32_t>(slink.level_size(i));
    level.cluster = slink.levels()[static_cast<size_t>(i)];
    map->levels.push_back(std::move(level));
  }
}

}  // namespace toponav::algorithms
