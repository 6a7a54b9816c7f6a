#include "algorithms/topomap/place_overlay.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

PlaceOverlay::PlaceOverlay(const Graph& graph, std::vector<int32_t> place_of, int32_t num_places,
                           size_t table_bytes)
    : g_(graph),
      place_of_(std::move(place_of)),
      num_places_(num_places),
      transition_(static_cast<size_t>(num_places)),
      local_index_(static_cast<size_t>(graph.num_nodes()), -1),
      clique_(static_cast<size_t>(num_places)),
      intervals_(static_cast<size_t>(num_places)),
      place_arcs_(static_cast<size_t>(num_places)),
      search_(graph),
      allowed_(static_cast<size_t>(num_places), 0),
      transition_offset_(static_cast<size_t>(num_places) + 1, 0) {
  // Transition nodes: a tail or a head of an arc between places (one-way arcs count at both
  // ends, so a search entering a place always lands on a node of its clique).
  std::vector<uint8_t> crosses(static_cast<size_t>(g_.num_nodes()), 0);
  for (int32_t u = 0; u < g_.num_nodes(); ++u) {
    const int32_t pu = place_of_[static_cast<size_t>(u)];
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      const int32_t pv = place_of_[static_cast<size_t>(v)];
      if (pv == pu) continue;
      crosses[static_cast<size_t>(u)] = crosses[static_cast<size_t>(v)] = 1;
      auto& arcs = place_arcs_[static_cast<size_t>(pu)];
      auto it =
          std::find_if(arcs.begin(), arcs.end(), [&](const auto& e) { return e.first == pv; });
      if (it == arcs.end())
        arcs.emplace_back(pv, g_.cost(a));
      else
        it->second = std::min(it->second, g_.cost(a));
    }
  }
  for (int32_t u = 0; u < g_.num_nodes(); ++u) {
    if (crosses[static_cast<size_t>(u)] == 0) continue;
    const int32_t pu = place_of_[static_cast<size_t>(u)];
    local_index_[static_cast<size_t>(u)] =
        static_cast<int32_t>(transition_[static_cast<size_t>(pu)].size());
    transition_[static_cast<size_t>(pu)].push_back(u);
  }
  // Arcs between places per transition node (for the refinement's steps between places).
  for (int32_t p = 0; p < num_places_; ++p) {
    transition_offset_[static_cast<size_t>(p) + 1] =
        transition_offset_[static_cast<size_t>(p)] +
        static_cast<int32_t>(transition_[static_cast<size_t>(p)].size());
  }
  cut_begin_.assign(static_cast<size_t>(transition_offset_.back()) + 1, 0);
  for (int32_t p = 0; p < num_places_; ++p) {
    for (int32_t u : transition_[static_cast<size_t>(p)]) {
      for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
        const int32_t v = g_.head(a);
        const int32_t pv = place_of_[static_cast<size_t>(v)];
        if (pv == p) continue;
        cut_head_.push_back(local_index_[static_cast<size_t>(v)]);
        cut_head_place_.push_back(pv);
        cut_cost_.push_back(g_.cost(a));
      }
      cut_begin_[static_cast<size_t>(transition_offset_[static_cast<size_t>(p)] +
                                     local_index_[static_cast<size_t>(u)]) +
                 1] = static_cast<int64_t>(cut_head_.size());
    }
  }
  members_.assign(static_cast<size_t>(num_places_), {});
  index_in_place_.assign(static_cast<size_t>(g_.num_nodes()), -1);
  for (int32_t v = 0; v < g_.num_nodes(); ++v) {
    auto& m = members_[static_cast<size_t>(place_of_[static_cast<size_t>(v)])];
    index_in_place_[static_cast<size_t>(v)] = static_cast<int32_t>(m.size());
    m.push_back(v);
  }
  size_t entries = 0;
  border_offset_.assign(static_cast<size_t>(num_places_), 0);
  for (int32_t p = 0; p < num_places_; ++p) {
    border_offset_[static_cast<size_t>(p)] = entries;
    entries += members_[static_cast<size_t>(p)].size() * transition_[static_cast<size_t>(p)].size();
  }
  // Single precision is exact when every arc cost is an integer and no path inside a place can
  // sum past 2^24 (bounded by the sum of the place's arcs).
  bool single = true;
  std::vector<double> place_arc_sum(static_cast<size_t>(num_places_), 0.0);
  for (int32_t u = 0; u < g_.num_nodes() && single; ++u) {
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const double c = g_.cost(a);
      if (c != std::floor(c)) single = false;
      if (place_of_[static_cast<size_t>(g_.head(a))] == place_of_[static_cast<size_t>(u)])
        place_arc_sum[static_cast<size_t>(place_of_[static_cast<size_t>(u)])] += c;
    }
  }
  for (double sum : place_arc_sum) single = single && sum < 16'777'216.0;
  tables_ = 2 * entries * (single ? sizeof(float) : sizeof(double)) <= table_bytes;
  if (tables_) {
    to_border_.Reset(entries, single);
    from_border_.Reset(entries, single);
  }
  for (int32_t p = 0; p < num_places_; ++p) RebuildPlace(p);
}

namespace {

// One place's arcs in local indices (forward or reversed), so that searches inside the place
// use small dense arrays instead of the whole graph's.
struct LocalPlace {
  std::vector<int32_t> offsets, heads;
  std::vector<double> costs;
};

void BuildLocalPlace(const Graph& g, const std::vector<int32_t>& members,
                     const std::vector<int32_t>& place_of,
                     const std::vector<int32_t>& index_in_place, bool reversed, LocalPlace* lp) {
  const size_t m = members.size();
  lp->offsets.assign(m + 1, 0);
  lp->heads.clear();
  lp->costs.clear();
  const int32_t place = place_of[static_cast<size_t>(members.front())];
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (size_t i = 0; i < m; ++i) lp->offsets[i + 1] += lp->offsets[i];
      lp->heads.resize(static_cast<size_t>(lp->offsets[m]));
      lp->costs.resize(lp->heads.size());
    }
    std::vector<int32_t> fill(lp->offsets.begin(), lp->offsets.end() - 1);
    for (size_t i = 0; i < m; ++i) {
      const int32_t u = members[i];
      for (int64_t a = g.begin(u); a < g.end(u); ++a) {
        const int32_t v = g.head(a);
        if (place_of[static_cast<size_t>(v)] != place) continue;
        const auto li = static_cast<int32_t>(i), lj = index_in_place[static_cast<size_t>(v)];
        const int32_t tail = reversed ? lj : li, head = reversed ? li : lj;
        if (pass == 0) {
          ++lp->offsets[static_cast<size_t>(tail) + 1];
        } else {
          const auto slot = static_cast<size_t>(fill[static_cast<size_t>(tail)]++);
          lp->heads[slot] = head;
          lp->costs[slot] = g.cost(a);
        }
      }
    }
  }
}

void LocalDistances(const LocalPlace& lp, int32_t source, std::vector<double>* dist,
                    MinHeap* heap) {
  dist->assign(lp.offsets.size() - 1, kInf);
  (*dist)[static_cast<size_t>(source)] = 0.0;
  heap->push({0.0, source});
  while (!heap->empty()) {
    const auto [d, u] = heap->top();
    heap->pop();
    if (d > (*dist)[static_cast<size_t>(u)]) continue;
    for (int32_t a = lp.offsets[static_cast<size_t>(u)]; a < lp.offsets[static_cast<size_t>(u) + 1];
         ++a) {
      const double nd = d + lp.costs[static_cast<size_t>(a)];
      auto& dv = (*dist)[static_cast<size_t>(lp.heads[static_cast<size_t>(a)])];
      if (nd < dv) {
        dv = nd;
        heap->push({nd, lp.heads[static_cast<size_t>(a)]});
      }
    }
  }
}

}  // namespace

void PlaceOverlay::RebuildPlace(int32_t place) {
  const auto& t = transition_[static_cast<size_t>(place)];
  const auto& m = members_[static_cast<size_t>(place)];
  const size_t k = t.size();
  auto& c = clique_[static_cast<size_t>(place)];
  c.assign(k * k, kInf);
  PlaceInterval iv{kInf, 0.0};
  if (k > 0) {
    LocalPlace lp;
    std::vector<double> dist;
    MinHeap heap;
    const size_t block = border_offset_[static_cast<size_t>(place)];
    for (int pass = 0; pass < (tables_ ? 2 : 1); ++pass) {
      // Pass 0 forward: the clique and d(transition -> node); pass 1 reversed: d(node -> it).
      BuildLocalPlace(g_, m, place_of_, index_in_place_, pass == 1, &lp);
      for (size_t i = 0; i < k; ++i) {
        LocalDistances(lp, index_in_place_[static_cast<size_t>(t[i])], &dist, &heap);
        if (pass == 0) {
          for (size_t j = 0; j < k; ++j) {
            c[i * k + j] = dist[static_cast<size_t>(index_in_place_[static_cast<size_t>(t[j])])];
            if (i != j && std::isfinite(c[i * k + j])) {
              iv.min = std::min(iv.min, c[i * k + j]);
              iv.max = std::max(iv.max, c[i * k + j]);
            }
          }
        }
        if (!tables_) continue;
        auto& table = pass == 0 ? from_border_ : to_border_;
        for (size_t v = 0; v < m.size(); ++v) table.Set(block + v * k + i, dist[v]);
      }
    }
  }
  if (!std::isfinite(iv.min)) iv = {0.0, 0.0};
  intervals_[static_cast<size_t>(place)] = iv;
}

double PlaceOverlay::Clique(int32_t place, int32_t i, int32_t j) const {
  const auto& c = clique_[static_cast<size_t>(place)];
  const size_t k = transition_[static_cast<size_t>(place)].size();
  return c[static_cast<size_t>(i) * k + static_cast<size_t>(j)];
}

std::vector<PlaceEdge> PlaceOverlay::PlaceEdges() const {
  const auto n = static_cast<size_t>(num_places_);
  std::vector<double> cx(n, 0.0), cy(n, 0.0), count(n, 0.0);
  if (g_.has_coordinates()) {
    for (int32_t v = 0; v < g_.num_nodes(); ++v) {
      const auto p = static_cast<size_t>(place_of_[static_cast<size_t>(v)]);
      cx[p] += g_.x[static_cast<size_t>(v)];
      cy[p] += g_.y[static_cast<size_t>(v)];
      count[p] += 1.0;
    }
  }
  std::vector<PlaceEdge> edges;
  for (int32_t p = 0; p < num_places_; ++p) {
    for (const auto& [q, c] : place_arcs_[static_cast<size_t>(p)]) {
      if (q < p) continue;  // one edge per pair
      double d = c;
      const auto a = static_cast<size_t>(p), b = static_cast<size_t>(q);
      if (g_.has_coordinates() && count[a] > 0 && count[b] > 0) {
        d = std::hypot(cx[a] / count[a] - cx[b] / count[b], cy[a] / count[a] - cy[b] / count[b]);
      }
      edges.push_back({p, q, d});
    }
  }
  return edges;
}

std::vector<int32_t> PlaceOverlay::PlaceRoute(int32_t s, int32_t t) const {
  return PlaceRouteIn(s, t, true);
}

std::vector<int32_t> OptimisticRoute(const ClusterArcs& arcs,
                                     const std::vector<PlaceInterval>& intervals, int32_t a,
                                     int32_t b, const std::vector<uint8_t>* allowed) {
  std::vector<double> dist(arcs.size(), kInf);
  std::vector<int32_t> pred(arcs.size(), -1);
  MinHeap heap;
  dist[static_cast<size_t>(a)] = 0.0;
  heap.push({0.0, a});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[static_cast<size_t>(u)]) continue;
    if (u == b) break;
    const double through = u == a ? 0.0 : intervals[static_cast<size_t>(u)].min;
    for (const auto& [v, c] : arcs[static_cast<size_t>(u)]) {
      if (allowed != nullptr && (*allowed)[static_cast<size_t>(v)] == 0) continue;
      const double nd = d + through + c;
      if (nd < dist[static_cast<size_t>(v)]) {
        dist[static_cast<size_t>(v)] = nd;
        pred[static_cast<size_t>(v)] = u;
        heap.push({nd, v});
      }
    }
  }
  std::vector<int32_t> route;
  if (!std::isfinite(dist[static_cast<size_t>(b)])) return route;
  for (int32_t v = b; v != -1; v = pred[static_cast<size_t>(v)]) route.push_back(v);
  std::reverse(route.begin(), route.end());
  return route;
}

std::vector<int32_t> PlaceOverlay::PlaceRouteIn(int32_t s, int32_t t, bool use_hierarchy) const {
  const int32_t ps = place_of_[static_cast<size_t>(s)], pt = place_of_[static_cast<size_t>(t)];
  // The first common ancestor bounds the search (section 5.6): only its places are entered.
  if (use_hierarchy && hierarchy_ != nullptr && hierarchy_->num_places() == num_places_) {
    const int l = hierarchy_->CommonAncestorLevel(ps, pt);
    if (l >= 0) {
      const std::vector<int32_t>& level = hierarchy_->levels()[static_cast<size_t>(l)];
      std::vector<uint8_t> allowed(static_cast<size_t>(num_places_), 0);
      for (size_t p = 0; p < allowed.size(); ++p) {
        allowed[p] = level[p] == level[static_cast<size_t>(ps)] ? 1 : 0;
      }
      std::vector<int32_t> route = OptimisticRoute(place_arcs_, intervals_, ps, pt, &allowed);
      // A cluster of a directed graph need not be strongly connected: then plan over all places.
      if (!route.empty()) return route;
    }
  }
  return OptimisticRoute(place_arcs_, intervals_, ps, pt, nullptr);
}

double PlaceOverlay::RhpsCost(int32_t s, int32_t t) { return RefineCost(s, t, PlaceRoute(s, t)); }

double PlaceOverlay::RefineCost(int32_t s, int32_t t, const std::vector<int32_t>& route) {
  if (route.empty()) return kInf;
  const int32_t ps = route.front();
  if (route.size() == 1) {
    allowed_[static_cast<size_t>(ps)] = 1;
    const PathResult r = search_.Dijkstra(s, t, SearchFilter{&place_of_, &allowed_});
    allowed_[static_cast<size_t>(ps)] = 0;
    return r.found ? r.cost : kInf;
  }
  // Labels at the transition nodes of the current place (indexed as transition_nodes()).
  std::vector<double>& label = refine_label_;
  label.assign(transition_[static_cast<size_t>(ps)].size(), kInf);
  if (has_tables()) {
    for (size_t i = 0; i < label.size(); ++i) label[i] = to_border(s, i);
  } else {
    allowed_[static_cast<size_t>(ps)] = 1;
    const std::vector<double>& d = search_.DistancesFrom(s, SearchFilter{&place_of_, &allowed_});
    allowed_[static_cast<size_t>(ps)] = 0;
    const auto& tr = transition_[static_cast<size_t>(ps)];
    for (size_t i = 0; i < tr.size(); ++i) label[i] = d[static_cast<size_t>(tr[i])];
  }
  std::vector<double>& through = refine_through_;
  std::vector<double>& next = refine_next_;
  for (size_t i = 0; i + 1 < route.size(); ++i) {
    const int32_t p = route[i], q = route[i + 1];
    const size_t kp = transition_[static_cast<size_t>(p)].size();
    // Inside an intermediate place, from the entries to every transition node by the clique.
    if (i > 0) {
      const double* c = clique_[static_cast<size_t>(p)].data();
      through.assign(kp, kInf);
      for (size_t e = 0; e < kp; ++e) {
        if (!std::isfinite(label[e])) continue;
        const double* row = c + e * kp;
        for (size_t a = 0; a < kp; ++a) through[a] = std::min(through[a], label[e] + row[a]);
      }
      label.swap(through);
    }
    // Across the arcs from p to q.
    next.assign(transition_[static_cast<size_t>(q)].size(), kInf);
    const int32_t base = transition_offset_[static_cast<size_t>(p)];
    for (size_t ai = 0; ai < kp; ++ai) {
      if (!std::isfinite(label[ai])) continue;
      const auto g = static_cast<size_t>(base) + ai;
      for (int64_t a = cut_begin_[g]; a < cut_begin_[g + 1]; ++a) {
        if (cut_head_place_[static_cast<size_t>(a)] != q) continue;
        auto& slot = next[static_cast<size_t>(cut_head_[static_cast<size_t>(a)])];
        slot = std::min(slot, label[ai] + cut_cost_[static_cast<size_t>(a)]);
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
  allowed_[static_cast<size_t>(pt)] = 1;
  const PathResult r = search_.DijkstraFrom(sources, t, SearchFilter{&place_of_, &allowed_});
  allowed_[static_cast<size_t>(pt)] = 0;
  return r.found ? r.cost : kInf;
}

HierPath PlaceOverlay::Rhps(int32_t s, int32_t t) {
  HierPath r;
  const int32_t ps = place_of_[static_cast<size_t>(s)], pt = place_of_[static_cast<size_t>(t)];
  const auto n = static_cast<size_t>(num_places_);
  r.places = PlaceRoute(s, t);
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

size_t PlaceOverlay::memory_bytes() const {
  size_t bytes = place_of_.size() * 4 + local_index_.size() * 4 + cut_head_.size() * 16 +
                 transition_offset_.size() * 4;
  for (const auto& c : clique_) bytes += c.size() * sizeof(double);
  for (const auto& t : transition_) bytes += t.size() * 4;
  for (const auto& a : place_arcs_) bytes += a.size() * 16;
  bytes += index_in_place_.size() * 4 + place_of_.size() * 4;  // members_ + index_in_place_
  bytes += to_border_.bytes() + from_border_.bytes();
  return bytes;
}

}  // namespace toponav::algorithms
