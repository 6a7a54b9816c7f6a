#include "algorithms/topomap/topo_map_build.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace toponav::algorithms {
namespace {

// Detection and memory features of node i.
void NodeFeatures(const TopoBuildParams& p, std::span<const AppearanceDescriptor> cameras,
                  const TopoNode& node, size_t i, std::vector<float>* detect,
                  std::vector<float>* memory) {
  std::array<float, kBubbleBins> depths{}, scratch{};
  ScanDepths(node.xs, node.ys, p.detect_features.max_range_m, depths);
  const AppearanceDescriptor none{};
  const AppearanceDescriptor& camera = cameras.empty() ? none : cameras[i];
  detect->resize(static_cast<size_t>(PlaceFeatureDims(p.detect_features)));
  memory->resize(static_cast<size_t>(PlaceFeatureDims(p.memory_features)));
  PlaceFeatures(p.detect_features, camera, depths, scratch, *detect);
  PlaceFeatures(p.memory_features, camera, depths, scratch, *memory);
}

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

void ScanDepths(std::span<const float> xs, std::span<const float> ys, double max_range_m,
                std::span<float> depths_m) {
  const double max_m = std::max(0.1, max_range_m);
  std::fill(depths_m.begin(), depths_m.end(), static_cast<float>(max_m));
  const size_t bins = depths_m.size();
  if (bins == 0) return;
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    const double r = std::hypot(xs[i], ys[i]);
    const double a = std::atan2(ys[i], xs[i]) + M_PI;  // [0, 2 pi]
    size_t b = static_cast<size_t>(a / (2.0 * M_PI) * static_cast<double>(bins));
    if (b >= bins) b = bins - 1;
    depths_m[b] = static_cast<float>(std::clamp(std::min<double>(depths_m[b], r), 0.1, max_m));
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
  TopoBuildParams p = params;
  p.detector.dims = PlaceFeatureDims(p.detect_features);
  p.memory.dims = PlaceFeatureDims(p.memory_features);
  p.detector.payload_dims = p.memory.dims;
  PlaceDetector detector(p.detector);
  PlaceMemory memory(p.memory);
  for (TopoNode& n : map->nodes) n.place = -1;

  // Detected place -> memory entry; its nodes take the entry as their place.
  auto take = [&](const DetectedPlace& d) {
    const Recognition r = memory.Recognize(d.payload_mean);
    int32_t entry = r.place;
    if (entry >= 0) {
      memory.Update(entry, d.payload_mean, d.frames);
    } else {
      entry = memory.Learn(d.payload_mean, d.frames);
    }
    if (entry < 0) return;  // the memory is full: these nodes are placed by their neighbours
    for (uint32_t i = d.first; i <= d.last && i < map->nodes.size(); ++i) {
      map->nodes[i].place = entry;
    }
  };
  std::vector<float> detect, payload;
  DetectedPlace place;
  for (size_t i = 0; i < map->nodes.size(); ++i) {
    NodeFeatures(p, cameras, map->nodes[i], i, &detect, &payload);
    PlaceFrame frame;
    frame.features = detect;
    frame.payload = payload;
    frame.index = static_cast<uint32_t>(i);
    if (detector.Add(frame, &place)) take(place);
  }
  if (detector.Flush(&place)) take(place);
  if (memory.size() == 0 && !map->nodes.empty()) {
    // Not one place reached plenitude: the whole map is one place.
    NodeFeatures(p, cameras, map->nodes[0], 0, &detect, &payload);
    memory.Learn(payload, static_cast<int>(map->nodes.size()));
    map->nodes[0].place = 0;
  }
  FillUnplaced(map);

  // Places: one per memory entry, in entry order.
  const size_t n = memory.size();
  map->places.assign(n, TopoPlace{});
  for (size_t k = 0; k < n; ++k) map->places[k].memory = static_cast<int32_t>(k);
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
  tm.dims = static_cast<uint32_t>(p.memory.dims);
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
  if (n == 0) return;
  const SlinkHierarchy slink(static_cast<int32_t>(n), edges, p.criterion);
  for (int i = 0; i < slink.num_levels(); ++i) {
    TopoLevel level;
    level.height_m = slink.level_height(i);
    level.size = static_cast<uint32_t>(slink.level_size(i));
    level.cluster = slink.levels()[static_cast<size_t>(i)];
    map->levels.push_back(std::move(level));
  }
}

}  // namespace toponav::algorithms
