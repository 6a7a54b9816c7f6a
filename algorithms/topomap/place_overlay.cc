#include "algorithms/topomap/place_overlay.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

PlaceOverlay::PlaceOverlay(const Graph& graph, std::vector<int32_t> place_of, int32_t num_places,
                           size_t table_bytes, int32_t num_active)
    : g_(graph),
      place_of_(std::move(place_of)),
      num_places_(num_places),
      num_active_(num_active < 0 ? num_places : std::min(num_active, num_places)),
      active_(static_cast<size_t>(num_places), 0),
      adjacent_(static_cast<size_t>(num_places)),
      cx_(static_cast<size_t>(num_places), 0.0),
      cy_(static_cast<size_t>(num_places), 0.0),
      transition_(static_cast<size_t>(num_places)),
      local_index_(static_cast<size_t>(graph.num_nodes()), -1),
      clique_(static_cast<size_t>(num_places)),
      intervals_(static_cast<size_t>(num_places)),
      place_arcs_(static_cast<size_t>(num_places)),
      search_(graph),
      allowed_(static_cast<size_t>(num_places), 0),
      members_(static_cast<size_t>(num_places)),
      to_border_(static_cast<size_t>(num_places)),
      from_border_(static_cast<size_t>(num_places)),
      cuts_(static_cast<size_t>(num_places)) {
  for (int32_t p = 0; p < num_active_; ++p) active_[static_cast<size_t>(p)] = 1;
  IndexMembers();
  const std::vector<uint8_t> crosses = ScanArcs();
  symmetric_ = HasEqualReverseArcs(g_);
  size_t entries = 0;
  for (int32_t p = 0; p < num_active_; ++p) {
    std::vector<int32_t> nodes;
    for (int32_t v : members_[static_cast<size_t>(p)]) {
      if (crosses[static_cast<size_t>(v)] != 0) nodes.push_back(v);
    }
    entries += members_[static_cast<size_t>(p)].size() * nodes.size();
    SetTransitions(p, std::move(nodes));
  }
  tables_ =
      table_bytes > 0 &&
      (symmetric_ ? 1 : 2) * entries * (single_ ? sizeof(float) : sizeof(double)) <= table_bytes;
  for (int32_t p = 0; p < num_active_; ++p) UpdatePlace(p, {}, {});
}

void PlaceOverlay::IndexMembers() {
  index_in_place_.assign(static_cast<size_t>(g_.num_nodes()), -1);
  for (int32_t v = 0; v < g_.num_nodes(); ++v) {
    auto& m = members_[Place(v)];
    index_in_place_[static_cast<size_t>(v)] = static_cast<int32_t>(m.size());
    m.push_back(v);
  }
  if (!g_.has_coordinates()) return;
  for (int32_t p = 0; p < num_places_; ++p) SetCentroid(p);
}

void PlaceOverlay::SetCentroid(int32_t place) {
  const auto& m = members_[static_cast<size_t>(place)];
  double x = 0.0, y = 0.0;
  for (int32_t v : m) {
    x += g_.x[static_cast<size_t>(v)] / static_cast<double>(m.size());
    y += g_.y[static_cast<size_t>(v)] / static_cast<double>(m.size());
  }
  cx_[static_cast<size_t>(place)] = x;
  cy_[static_cast<size_t>(place)] = y;
}

std::vector<uint8_t> PlaceOverlay::ScanArcs() {
  // One pass over the arcs: the places' adjacency, the transition nodes of the mapped places
  // (a tail or a head of an arc between two of them: one-way arcs count at both ends, so a
  // search entering a place always lands on a node of its clique), and whether single
  // precision tables are exact (every cost an integer, no place's arcs summing past 2^24).
  std::vector<uint8_t> crosses(static_cast<size_t>(g_.num_nodes()), 0);
  std::vector<double> place_arc_sum(static_cast<size_t>(num_places_), 0.0);
  single_ = true;
  for (int32_t u = 0; u < g_.num_nodes(); ++u) {
    const auto pu = static_cast<int32_t>(Place(u));
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      const auto pv = static_cast<int32_t>(Place(v));
      const double c = g_.cost(a);
      single_ = single_ && c == std::floor(c);
      if (pv == pu) {
        place_arc_sum[static_cast<size_t>(pu)] += c;
        continue;
      }
      adjacent_[static_cast<size_t>(pu)].push_back(pv);
      adjacent_[static_cast<size_t>(pv)].push_back(pu);
      if (Active(pu) && Active(pv))
        crosses[static_cast<size_t>(u)] = crosses[static_cast<size_t>(v)] = 1;
    }
  }
  for (double sum : place_arc_sum) single_ = single_ && sum < 16'777'216.0;
  for (auto& adj : adjacent_) {
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
  }
  return crosses;
}

void PlaceOverlay::SetTransitions(int32_t place, std::vector<int32_t> nodes) {
  for (int32_t v : transition_[static_cast<size_t>(place)])
    local_index_[static_cast<size_t>(v)] = -1;
  transition_[static_cast<size_t>(place)] = std::move(nodes);
  const auto& tr = transition_[static_cast<size_t>(place)];
  auto& arcs = place_arcs_[static_cast<size_t>(place)];
  PlaceCuts& cuts = cuts_[static_cast<size_t>(place)];
  arcs.clear();
  cuts = PlaceCuts{};
  cuts.begin.push_back(0);
  for (size_t i = 0; i < tr.size(); ++i) {
    const int32_t u = tr[i];
    local_index_[static_cast<size_t>(u)] = static_cast<int32_t>(i);
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      const auto pv = static_cast<int32_t>(Place(v));
      if (pv == place || !Active(pv)) continue;
      cuts.head.push_back(v);
      cuts.head_place.push_back(pv);
      cuts.cost.push_back(g_.cost(a));
      auto exit = std::find_if(cuts.exits.begin(), cuts.exits.end(),
                               [&](const auto& e) { return e.first == pv; });
      if (exit == cuts.exits.end()) {
        cuts.exits.emplace_back(pv, std::vector<int32_t>{});
        exit = cuts.exits.end() - 1;
      }
      if (exit->second.empty() || exit->second.back() != static_cast<int32_t>(i))
        exit->second.push_back(static_cast<int32_t>(i));
      auto it =
          std::find_if(arcs.begin(), arcs.end(), [&](const auto& e) { return e.first == pv; });
      if (it == arcs.end())
        arcs.emplace_back(pv, g_.cost(a));
      else
        it->second = std::min(it->second, g_.cost(a));
    }
    cuts.begin.push_back(static_cast<int32_t>(cuts.head.size()));
  }
}

std::vector<PlaceEdge> PlaceOverlay::AddPlace() {
  std::vector<PlaceEdge> edges;
  if (num_active_ >= num_places_) return edges;
  const int32_t p = num_active_++;
  active_[static_cast<size_t>(p)] = 1;
  // The arcs between p and its mapped neighbours make transition nodes at both ends.
  std::vector<uint8_t> mark_p(members_[static_cast<size_t>(p)].size(), 0);
  std::vector<std::pair<int32_t, std::vector<int32_t>>> gained;  // neighbour, its new nodes
  auto gain = [&](int32_t q, int32_t node) {
    auto it =
        std::find_if(gained.begin(), gained.end(), [&](const auto& e) { return e.first == q; });
    if (it == gained.end()) {
      gained.emplace_back(q, std::vector<int32_t>{});
      it = gained.end() - 1;
    }
    it->second.push_back(node);
  };
  for (int32_t u : members_[static_cast<size_t>(p)]) {
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      const auto q = static_cast<int32_t>(Place(v));
      if (q == p || !Active(q)) continue;
      mark_p[static_cast<size_t>(index_in_place_[static_cast<size_t>(u)])] = 1;
      gain(q, v);
    }
  }
  for (int32_t q : adjacent_[static_cast<size_t>(p)]) {
    if (!Active(q) || q == p) continue;
    for (int32_t u : members_[static_cast<size_t>(q)]) {
      for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
        const int32_t v = g_.head(a);
        if (static_cast<int32_t>(Place(v)) != p) continue;
        mark_p[static_cast<size_t>(index_in_place_[static_cast<size_t>(v)])] = 1;
        gain(q, u);
      }
    }
  }
  std::vector<int32_t> nodes;
  for (size_t i = 0; i < mark_p.size(); ++i) {
    if (mark_p[i] != 0) nodes.push_back(members_[static_cast<size_t>(p)][i]);
  }
  SetTransitions(p, std::move(nodes));
  UpdatePlace(p, {}, {});
  for (auto& [q, added] : gained) {
    std::vector<int32_t> kept = transition_[static_cast<size_t>(q)];
    std::vector<double> kept_clique = std::move(clique_[static_cast<size_t>(q)]);
    std::vector<int32_t> merged = kept;
    merged.insert(merged.end(), added.begin(), added.end());
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    SetTransitions(q, std::move(merged));
    UpdatePlace(q, kept, kept_clique);
  }
  for (int32_t q : adjacent_[static_cast<size_t>(p)]) {
    if (Active(q) && q != p) edges.push_back({q, p, PlaceDistance(p, q)});
  }
  return edges;
}

bool PlaceOverlay::Grow(std::span<const int32_t> new_node_places, int32_t num_places,
                        std::span<const Arc> new_arcs) {
  const size_t old_nodes = place_of_.size(), nodes = static_cast<size_t>(g_.num_nodes());
  if (tables_ || nodes != old_nodes + new_node_places.size() || num_places < num_places_)
    return false;
  for (int32_t p : new_node_places) {
    if (p < num_active_ || p >= num_places) return false;
  }
  for (const Arc& a : new_arcs) {
    if (a.from < 0 || a.to < 0 || static_cast<size_t>(std::max(a.from, a.to)) >= nodes ||
        static_cast<size_t>(std::max(a.from, a.to)) < old_nodes)
      return false;
  }
  const auto places = static_cast<size_t>(num_places);
  num_places_ = num_places;
  active_.resize(places, 0);
  adjacent_.resize(places);
  cx_.resize(places, 0.0);
  cy_.resize(places, 0.0);
  transition_.resize(places);
  clique_.resize(places);
  intervals_.resize(places);
  place_arcs_.resize(places);
  allowed_.resize(places, 0);
  members_.resize(places);
  to_border_.resize(places);
  from_border_.resize(places);
  cuts_.resize(places);
  place_of_.insert(place_of_.end(), new_node_places.begin(), new_node_places.end());
  local_index_.resize(nodes, -1);
  index_in_place_.resize(nodes, -1);
  std::vector<int32_t> grown;  // the places that gained nodes
  for (size_t v = old_nodes; v < nodes; ++v) {
    auto& m = members_[Place(static_cast<int32_t>(v))];
    index_in_place_[v] = static_cast<int32_t>(m.size());
    m.push_back(static_cast<int32_t>(v));
    grown.push_back(place_of_[v]);
  }
  std::sort(grown.begin(), grown.end());
  grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
  if (g_.has_coordinates()) {
    for (int32_t p : grown) SetCentroid(p);
  }
  // The new arcs join places, and keep the distances symmetric only when each has its reverse
  // of the same cost (which is new too: it has the same ends).
  std::vector<int32_t> touched;
  auto join = [&](int32_t u, int32_t v) {
    const auto pu = static_cast<int32_t>(Place(u)), pv = static_cast<int32_t>(Place(v));
    if (pu == pv) return;
    adjacent_[static_cast<size_t>(pu)].push_back(pv);
    adjacent_[static_cast<size_t>(pv)].push_back(pu);
    touched.push_back(pu);
    touched.push_back(pv);
  };
  for (const Arc& a : new_arcs) join(a.from, a.to);
  for (size_t i = 0; i < new_arcs.size() && symmetric_; ++i) {
    const Arc& a = new_arcs[i];
    bool reverse = false;
    for (int64_t b = g_.begin(a.to); b < g_.end(a.to) && !reverse; ++b)
      reverse = g_.head(b) == a.from && g_.cost(b) == a.cost;
    symmetric_ = reverse;
  }
  for (int32_t p : touched) {
    auto& adj = adjacent_[static_cast<size_t>(p)];
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
  }
  search_.Resize();
  return true;
}

double PlaceOverlay::PlaceDistance(int32_t p, int32_t q) const {
  if (g_.has_coordinates()) {
    return std::hypot(cx_[static_cast<size_t>(p)] - cx_[static_cast<size_t>(q)],
                      cy_[static_cast<size_t>(p)] - cy_[static_cast<size_t>(q)]);
  }
  double d = kInf;  // without coordinates: the cheapest arc between them, either way
  for (const auto& [r, c] : place_arcs_[static_cast<size_t>(p)]) {
    if (r == q) d = std::min(d, c);
  }
  for (const auto& [r, c] : place_arcs_[static_cast<size_t>(q)]) {
    if (r == p) d = std::min(d, c);
  }
  return d;
}

std::vector<PlaceEdge> PlaceOverlay::PlaceEdges() const {
  std::vector<PlaceEdge> edges;
  for (int32_t p = 0; p < num_places_; ++p) {
    if (!Active(p)) continue;
    for (int32_t q : adjacent_[static_cast<size_t>(p)]) {
      if (q > p && Active(q)) edges.push_back({p, q, PlaceDistance(p, q)});
    }
  }
  return edges;
}

size_t PlaceOverlay::memory_bytes() const {
  size_t bytes = (place_of_.size() + local_index_.size() + index_in_place_.size()) * 4 +
                 place_of_.size() * 4;  // members_
  for (int32_t p = 0; p < num_places_; ++p) {
    const auto i = static_cast<size_t>(p);
    bytes += clique_[i].size() * sizeof(double) + transition_[i].size() * 4 +
             place_arcs_[i].size() * 16 + adjacent_[i].size() * 4 +
             (cuts_[i].begin.size() + cuts_[i].head.size() * 4) * 4;
    bytes += to_border_[i].bytes() + from_border_[i].bytes();
  }
  return bytes;
}

}  // namespace toponav::algorithms
