// Refining a place route on the ground (figure F.14): the cheapest path that visits the
// route's places in order, by the cliques and tables (RefineCost) or by a search restricted to
// the route's places (RefinePath), with the certified lower bound.
#include "algorithms/topomap/place_overlay.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

double PlaceOverlay::RefineCost(int32_t s, int32_t t, const std::vector<int32_t>& route) {
  if (route.empty()) return kInf;
  const int32_t ps = route.front();
  if (route.size() == 1) {
    const PathResult r = PathInside({{s, 0.0}}, t);
    return r.found ? r.cost : kInf;
  }
  // Labels at the transition nodes of the current place (indexed as transition_nodes()).
  std::vector<double>& label = refine_label_;
  label.assign(transition_[static_cast<size_t>(ps)].size(), kInf);
  if (has_tables()) {
    for (size_t i = 0; i < label.size(); ++i) label[i] = to_border(s, i);
  } else {
    PathInside({{s, 0.0}}, -1);
    const std::vector<double>& d = search_.distances();
    const auto& tr = transition_[static_cast<size_t>(ps)];
    for (size_t i = 0; i < tr.size(); ++i) label[i] = d[static_cast<size_t>(tr[i])];
  }
  std::vector<double>& through = refine_through_;
  std::vector<double>& next = refine_next_;
  std::vector<int32_t> entries;
  for (size_t i = 0; i + 1 < route.size(); ++i) {
    const int32_t p = route[i], q = route[i + 1];
    const size_t kp = transition_[static_cast<size_t>(p)].size();
    const PlaceCuts& cuts = cuts_[static_cast<size_t>(p)];
    const std::vector<int32_t>* exits = cuts.ExitsTo(q);
    next.assign(transition_[static_cast<size_t>(q)].size(), kInf);
    if (exits == nullptr) return kInf;  // the route steps between places with no arc
    // Inside an intermediate place, from its entries to its exits towards q by the clique.
    if (i > 0) {
      entries.clear();
      for (size_t e = 0; e < kp; ++e) {
        if (std::isfinite(label[e])) entries.push_back(static_cast<int32_t>(e));
      }
      const double* c = clique_[static_cast<size_t>(p)].data();
      through.assign(kp, kInf);
      for (int32_t a : *exits) {
        double best = kInf;
        for (int32_t e : entries) {
          best = std::min(best, label[static_cast<size_t>(e)] +
                                    c[static_cast<size_t>(e) * kp + static_cast<size_t>(a)]);
        }
        through[static_cast<size_t>(a)] = best;
      }
      label.swap(through);
    }
    // Across the arcs from p to q.
    for (int32_t ai : *exits) {
      const double from = label[static_cast<size_t>(ai)];
      if (!std::isfinite(from)) continue;
      for (int32_t a = cuts.begin[static_cast<size_t>(ai)];
           a < cuts.begin[static_cast<size_t>(ai) + 1]; ++a) {
        if (cuts.head_place[static_cast<size_t>(a)] != q) continue;
        const int32_t b = local_index_[static_cast<size_t>(cuts.head[static_cast<size_t>(a)])];
        auto& slot = next[static_cast<size_t>(b)];
        slot = std::min(slot, from + cuts.cost[static_cast<size_t>(a)]);
      }
    }
    label.swap(next);
  }
  // Inside the goal's place, from its entries to t.
  const int32_t pt = route.back();
  const auto& tt = transition_[static_cast<size_t>(pt)];
  double best = kInf;
  if (has_tables()) {
    for (size_t e = 0; e < tt.size(); ++e) best = std::min(best, label[e] + from_border(t, e));
    return best;
  }
  std::vector<std::pair<int32_t, double>> sources;
  for (size_t e = 0; e < tt.size(); ++e) {
    if (std::isfinite(label[e])) sources.emplace_back(tt[e], label[e]);
  }
  if (sources.empty()) return kInf;
  const PathResult r = PathInside(sources, t);
  return r.found ? r.cost : kInf;
}

PathResult PlaceOverlay::PathInside(const std::vector<std::pair<int32_t, double>>& sources,
                                    int32_t t) {
  const size_t place = Place(sources.front().first);
  allowed_[place] = 1;
  PathResult r = search_.DijkstraFrom(sources, t, SearchFilter{&place_of_, &allowed_});
  allowed_[place] = 0;
  return r;
}

HierPath PlaceOverlay::RefinePath(int32_t s, int32_t t, std::vector<int32_t> places) {
  HierPath r;
  const int32_t ps = place_of_[static_cast<size_t>(s)], pt = place_of_[static_cast<size_t>(t)];
  const auto n = static_cast<size_t>(num_places_);
  r.places = std::move(places);
  if (r.places.empty()) return r;
  // Refinement on the ground, inside the places of the route.
  for (int32_t p : r.places) allowed_[static_cast<size_t>(p)] = 1;
  PathResult ground = search_.Dijkstra(s, t, SearchFilter{&place_of_, &allowed_});
  for (int32_t p : r.places) allowed_[static_cast<size_t>(p)] = 0;
  if (!ground.found) {
    // A place split inside (its nodes not all connected): fall back to the whole graph.
    ground = search_.Dijkstra(s, t);
    if (!ground.found) return r;
  }
  r.found = true;
  r.cost = ground.cost;
  r.nodes = std::move(ground.nodes);
  // Certified lower bound: the cheapest place walk counting only the arcs between places.
  std::vector<double> zero(n, kInf);
  MinHeap h2;
  zero[static_cast<size_t>(ps)] = 0.0;
  h2.push({0.0, ps});
  while (!h2.empty()) {
    const auto [d, p] = h2.top();
    h2.pop();
    if (d > zero[static_cast<size_t>(p)]) continue;
    for (const auto& [q, c] : place_arcs_[static_cast<size_t>(p)]) {
      if (d + c < zero[static_cast<size_t>(q)]) {
        zero[static_cast<size_t>(q)] = d + c;
        h2.push({d + c, q});
      }
    }
  }
  r.lower_bound = ps == pt ? 0.0 : zero[static_cast<size_t>(pt)];
  r.lower_bound = std::min(r.lower_bound, r.cost);
  return r;
}

}  // namespace toponav::algorithms
