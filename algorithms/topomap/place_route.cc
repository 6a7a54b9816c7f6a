// The optimistic place route (figure F.13 with the errata fixes): Dijkstra over places with
// cost = arc between places + the lower end of each intermediate place's interval.
#include "algorithms/topomap/place_overlay.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

std::vector<int32_t> PlaceOverlay::PlaceRoute(int32_t s, int32_t t) const {
  return PlaceRouteIn(s, t, true);
}

std::vector<int32_t> OptimisticRoute(const ClusterArcs& arcs,
                                     const std::vector<PlaceInterval>& intervals, int32_t a,
                                     int32_t b, const std::vector<uint8_t>* allowed,
                                     RouteWorkspace* ws) {
  if (ws->dist.size() != arcs.size()) {
    ws->dist.assign(arcs.size(), kInf);
    ws->pred.assign(arcs.size(), -1);
    ws->touched.clear();
  }
  for (int32_t c : ws->touched) {
    ws->dist[static_cast<size_t>(c)] = kInf;
    ws->pred[static_cast<size_t>(c)] = -1;
  }
  ws->touched.clear();
  MinHeap heap;
  ws->dist[static_cast<size_t>(a)] = 0.0;
  ws->touched.push_back(a);
  heap.push({0.0, a});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > ws->dist[static_cast<size_t>(u)]) continue;
    if (u == b) break;
    const double through = u == a ? 0.0 : intervals[static_cast<size_t>(u)].min;
    for (const auto& [v, c] : arcs[static_cast<size_t>(u)]) {
      if (allowed != nullptr && (*allowed)[static_cast<size_t>(v)] == 0) continue;
      const double nd = d + through + c;
      if (nd < ws->dist[static_cast<size_t>(v)]) {
        if (!std::isfinite(ws->dist[static_cast<size_t>(v)])) ws->touched.push_back(v);
        ws->dist[static_cast<size_t>(v)] = nd;
        ws->pred[static_cast<size_t>(v)] = u;
        heap.push({nd, v});
      }
    }
  }
  std::vector<int32_t> route;
  if (!std::isfinite(ws->dist[static_cast<size_t>(b)])) return route;
  for (int32_t v = b; v != -1; v = v == a ? -1 : ws->pred[static_cast<size_t>(v)])
    route.push_back(v);
  std::reverse(route.begin(), route.end());
  return route;
}

std::vector<int32_t> PlaceOverlay::PlaceRouteIn(int32_t s, int32_t t, bool use_hierarchy) const {
  const int32_t ps = place_of_[static_cast<size_t>(s)], pt = place_of_[static_cast<size_t>(t)];
  // The first common ancestor bounds the search (section 5.6): only its places are entered.
  if (use_hierarchy && hierarchy_ != nullptr && hierarchy_->num_places() == num_active_) {
    const int l = hierarchy_->CommonAncestorLevel(ps, pt);
    if (l >= 0) {
      const std::vector<int32_t>& level = hierarchy_->levels()[static_cast<size_t>(l)];
      std::vector<uint8_t> allowed(static_cast<size_t>(num_places_), 0);
      for (size_t p = 0; p < allowed.size(); ++p) {
        allowed[p] = level[p] == level[static_cast<size_t>(ps)] ? 1 : 0;
      }
      std::vector<int32_t> route =
          OptimisticRoute(place_arcs_, intervals_, ps, pt, &allowed, &route_ws_);
      // A cluster of a directed graph need not be strongly connected: then plan over all places.
      if (!route.empty()) return route;
    }
  }
  return OptimisticRoute(place_arcs_, intervals_, ps, pt, nullptr, &route_ws_);
}

double PlaceOverlay::PlaceLevelCost(int32_t s, int32_t t) {
  return RefineCost(s, t, PlaceRoute(s, t));
}

}  // namespace toponav::algorithms
