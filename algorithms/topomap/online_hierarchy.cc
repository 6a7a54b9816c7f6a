#include "algorithms/topomap/online_hierarchy.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/shortest_path.h"

namespace toponav::algorithms {

bool OnlineHierarchy::Valid(std::span<const int32_t> places, std::span<const Arc> arcs) const {
  int32_t next = places_;
  for (int32_t p : places) {
    if (p < 0 || p > next) return false;
    if (p == next) ++next;
  }
  const auto n = static_cast<int64_t>(place_of_.size() + places.size());
  for (const Arc& a : arcs) {
    if (a.from < 0 || a.to < 0 || a.from >= n || a.to >= n || !std::isfinite(a.cost) ||
        a.cost < 0.0)
      return false;
  }
  return true;
}

OnlineHierarchy::Grew OnlineHierarchy::Add(std::span<const Pose2d> positions,
                                           std::span<const int32_t> places,
                                           std::span<const Arc> arcs) {
  if (positions.size() != places.size() || !Valid(places, arcs)) return Grew::kRejected;
  if (positions.empty() && arcs.empty()) return Grew::kNothing;
  for (size_t i = 0; i < positions.size(); ++i) {
    graph_.x.push_back(positions[i].x_m);
    graph_.y.push_back(positions[i].y_m);
    place_of_.push_back(places[i]);
    places_ = std::max(places_, places[i] + 1);
  }
  arcs_.insert(arcs_.end(), arcs.begin(), arcs.end());
  graph_.Assign(static_cast<int32_t>(place_of_.size()), arcs_);
  // In place when PlaceOverlay::Grow accepts it: every new node in a new place, every new arc
  // at a new node.
  if (overlay_ != nullptr && GrowInPlace(places, arcs)) return Grew::kInPlace;
  Rebuild();
  return Grew::kRebuilt;
}

bool OnlineHierarchy::GrowInPlace(std::span<const int32_t> places, std::span<const Arc> arcs) {
  if (!overlay_->Grow(places, places_, arcs)) return false;
  while (overlay_->num_active() < places_) {
    const std::vector<PlaceEdge> edges = overlay_->AddPlace();
    exact_->Update(slink_->AddPlace(edges));
    ++added_in_place_;
  }
  return true;
}

void OnlineHierarchy::Rebuild() {
  exact_.reset();
  slink_.reset();
  overlay_ = std::make_unique<PlaceOverlay>(graph_, place_of_, places_);
  slink_ = std::make_unique<SlinkHierarchy>(places_, overlay_->PlaceEdges(), criterion_);
  overlay_->SetHierarchy(slink_.get());
  exact_ = std::make_unique<MultiLevelOverlay>(*overlay_, *slink_);
  ++rebuilds_;
}

double OnlineHierarchy::Cost(int32_t s, int32_t t) const {
  if (!exact_ || s < 0 || t < 0 || s >= nodes() || t >= nodes()) return kInfiniteCost;
  return exact_->Cost(s, t);
}

HierPath OnlineHierarchy::Path(int32_t s, int32_t t) const {
  if (!exact_ || s < 0 || t < 0 || s >= nodes() || t >= nodes()) return {};
  return exact_->Path(s, t);
}

double MaxGapToDijkstra(const OnlineHierarchy& hierarchy,
                        std::span<const std::pair<int32_t, int32_t>> pairs, int64_t* checked) {
  ShortestPathSearch flat(hierarchy.graph());
  double max_gap = 0.0;
  *checked = 0;
  for (const auto& [s, t] : pairs) {
    if (s < 0 || t < 0 || s >= hierarchy.nodes() || t >= hierarchy.nodes()) continue;
    const PathResult d = flat.Dijkstra(s, t);
    if (!d.found) continue;
    ++*checked;
    max_gap = std::max(max_gap, (hierarchy.Cost(s, t) - d.cost) / std::max(d.cost, 1e-9));
  }
  return max_gap;
}

}  // namespace toponav::algorithms
