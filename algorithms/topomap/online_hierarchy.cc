#include "algorithms/topomap/online_hierarchy.h"

#include <cmath>

namespace toponav::algorithms {

bool OnlineHierarchy::Valid(std::span<const int32_t> places,
                            std::span<const OnlineEdge> edges) const {
  int32_t next = places_;
  for (int32_t p : places) {
    if (p < 0 || p > next) return false;
    if (p == next) ++next;
  }
  const auto n = static_cast<int64_t>(place_of_.size() + places.size());
  for (const OnlineEdge& e : edges) {
    if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n || !std::isfinite(e.cost) || e.cost < 0.0)
      return false;
  }
  return true;
}

OnlineHierarchy::Grew OnlineHierarchy::Add(std::span<const Pose2d> positions,
                                           std::span<const int32_t> places,
                                           std::span<const OnlineEdge> edges) {
  if (positions.size() != places.size() || !Valid(places, edges)) return Grew::kRejected;
  if (positions.empty() && edges.empty()) return Grew::kNothing;
  const auto old_nodes = static_cast<int32_t>(place_of_.size());
  const int32_t old_places = places_;
  for (size_t i = 0; i < positions.size(); ++i) {
    x_.push_back(positions[i].x_m);
    y_.push_back(positions[i].y_m);
    place_of_.push_back(places[i]);
    places_ = std::max(places_, places[i] + 1);
  }
  for (const OnlineEdge& e : edges) {
    if (e.a == e.b) continue;
    arcs_.push_back({e.a, e.b, e.cost});
    arcs_.push_back({e.b, e.a, e.cost});
  }
  // In place: an overlay to grow, every new node in a new place, every new edge at a new node.
  bool in_place = overlay_ != nullptr;
  for (int32_t p : places) in_place = in_place && p >= old_places;
  for (const OnlineEdge& e : edges) in_place = in_place && std::max(e.a, e.b) >= old_nodes;
  RebuildGraph();
  if (in_place && GrowInPlace(places)) return Grew::kInPlace;
  Rebuild();
  return Grew::kRebuilt;
}

void OnlineHierarchy::RebuildGraph() {
  graph_ = Graph(static_cast<int32_t>(place_of_.size()), arcs_);
  graph_.x = x_;
  graph_.y = y_;
}

bool OnlineHierarchy::GrowInPlace(std::span<const int32_t> places) {
  if (!overlay_->Grow(places, places_)) return false;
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

}  // namespace toponav::algorithms
