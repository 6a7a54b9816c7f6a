// MultiLevelOverlay's queries (multilevel_overlay.h): the bidirectional search over the levels'
// cliques, its bounded variant, and the unpacking of a path into graph nodes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "algorithms/topomap/multilevel_overlay.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

int MultiLevelOverlay::QueryLevel(int32_t place) const {
  if (place == query_ps_ || place == query_pt_) return 0;
  const size_t levels = cells_.size();
  const int32_t* cells = ancestors_.data() + static_cast<size_t>(place) * levels;
  for (size_t l = levels; l >= 2; --l) {
    if (cells[l - 1] != query_cells_s_[l - 1] && cells[l - 1] != query_cells_t_[l - 1])
      return static_cast<int>(l);
  }
  return 1;
}

int32_t MultiLevelOverlay::SearchId(int32_t node) const {
  const int32_t t = tid_[static_cast<size_t>(node)];
  if (t >= 0) return t;
  const auto k = static_cast<int32_t>(tid_node_.size());
  const int32_t i = places_.index_in_place(node);
  if (places_.place_of()[static_cast<size_t>(node)] == query_ps_) return k + i;
  return k + static_cast<int32_t>(places_.members(query_ps_).size()) + i;
}

int32_t MultiLevelOverlay::NodeOf(int32_t id) const {
  const auto k = static_cast<int32_t>(tid_node_.size());
  if (id < k) return tid_node_[static_cast<size_t>(id)];
  const auto& ms = places_.members(query_ps_);
  if (id - k < static_cast<int32_t>(ms.size())) return ms[static_cast<size_t>(id - k)];
  return places_.members(query_pt_)[static_cast<size_t>(id - k) - ms.size()];
}

void MultiLevelOverlay::Relax(int32_t from, int32_t to, double nd, int8_t via) {
  if (nd >= dist_[static_cast<size_t>(to)]) return;
  if (!std::isfinite(dist_[static_cast<size_t>(to)])) touched_.push_back(to);
  dist_[static_cast<size_t>(to)] = nd;
  double key = nd;
  if (bound_ != nullptr) {  // A*: the potential, computed once per node and query
    double& pi = potential_[static_cast<size_t>(to)];
    if (std::isnan(pi)) pi = (*bound_)(NodeOf(to), bound_target_);
    key += pi;
  }
  key_[static_cast<size_t>(to)] = key;
  parent_[static_cast<size_t>(to)] = from;
  via_[static_cast<size_t>(to)] = via;
  heap_.Update(to);
}

void MultiLevelOverlay::StartQuery(int32_t s, int32_t t) {
  for (int32_t v : touched_) {
    dist_[static_cast<size_t>(v)] = kInf;
    key_[static_cast<size_t>(v)] = kInf;
    potential_[static_cast<size_t>(v)] = std::numeric_limits<double>::quiet_NaN();
    parent_[static_cast<size_t>(v)] = -1;
  }
  heap_.Forget(touched_);
  touched_.clear();
  const std::vector<int32_t>& place_of = places_.place_of();
  query_ps_ = place_of[static_cast<size_t>(s)];
  query_pt_ = place_of[static_cast<size_t>(t)];
  for (int l = 1; l <= num_levels(); ++l) {
    query_cells_s_[static_cast<size_t>(l - 1)] = CellOfPlace(l, query_ps_);
    query_cells_t_[static_cast<size_t>(l - 1)] = CellOfPlace(l, query_pt_);
  }
}

double MultiLevelOverlay::Seed(int32_t s, int32_t t, int32_t* close) {
  double best = kInf;
  *close = -1;
  if (!places_.has_tables()) {
    Relax(-1, SearchId(s), 0.0, 0);
    return best;
  }
  // Start from the start place's transition nodes at d_in(s, a); a path inside the shared
  // place closes at once.
  if (query_ps_ == query_pt_) {
    const PathResult inside = places_.PathInside({{s, 0.0}}, t);
    if (inside.found) {
      best = inside.cost;
      *close = -2;
    }
  }
  const auto& tr = places_.transition_nodes(query_ps_);
  for (size_t i = 0; i < tr.size(); ++i) {
    const double d = places_.to_border(s, i);
    if (std::isfinite(d)) Relax(-1, tid_[static_cast<size_t>(tr[i])], d, -1);
  }
  return best;
}

void MultiLevelOverlay::Expand(int32_t u, double d, int level, int32_t pu) {
  if (level == 0) {
    const int32_t node = NodeOf(u);
    for (int64_t a = g_.begin(node); a < g_.end(node); ++a)
      Relax(u, SearchId(g_.head(a)), d + g_.cost(a), 0);
    return;
  }
  // The clique of u's cell, unless u was reached by a clique step in that same cell or is a
  // seed (d_in(s, .) already holds the start place's inside distances): the triangle
  // inequality makes a second step no shorter.
  const int32_t cu = CellOfPlace(level, pu);
  const int32_t bi = TransitionIndex(level, u);
  if (bi >= 0 && via_[static_cast<size_t>(u)] == 0) {
    const auto& b = cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cu)].transition;
    const double* row = CliqueRow(level, cu, bi);
    for (size_t j = 0; j < b.size(); ++j) {
      if (std::isfinite(row[j]) && b[j] != u)
        Relax(u, b[j], d + row[j], static_cast<int8_t>(level));
    }
  }
  for (int64_t a = cut_begin_[static_cast<size_t>(u)]; a < cut_begin_[static_cast<size_t>(u) + 1];
       ++a) {
    if (cut_level_[static_cast<size_t>(a)] < level) break;  // sorted, highest level first
    Relax(u, cut_head_[static_cast<size_t>(a)], d + cut_cost_[static_cast<size_t>(a)], 0);
  }
}

double MultiLevelOverlay::Search(int32_t s, int32_t t, int32_t* close, const CostLowerBound* bound,
                                 double upper, double factor, double* lower) {
  bound_ = bound;
  bound_target_ = t;
  StartQuery(s, t);
  const auto k = static_cast<int32_t>(tid_node_.size());
  const bool tables = places_.has_tables();
  const int32_t target = SearchId(t);
  double best = Seed(s, t, close);
  settled_ = 0;
  // Every path not found yet costs at least the least key in the queue (the potentials are
  // consistent lower bounds), so the optimum is at least min(best, least key).
  double least_key = kInf;
  while (!heap_.empty()) {
    least_key = key_[static_cast<size_t>(heap_.Top())];
    if (least_key >= best || factor * least_key >= std::min(best, upper)) break;
    const int32_t u = heap_.Pop();
    const double d = dist_[static_cast<size_t>(u)];
    ++settled_;
    const int32_t pu = u < k ? tid_place_[static_cast<size_t>(u)] : query_ps_;
    int level = u < k ? QueryLevel(pu) : 0;
    if (tables) {
      if (pu == query_pt_) {
        const int32_t b = places_.local_index(tid_node_[static_cast<size_t>(u)]);
        const double c = d + places_.from_border(t, static_cast<size_t>(b));
        if (c < best) {
          best = c;
          *close = u;
        }
      }
      level = std::max(level, 1);
    } else if (u == target) {
      best = d;
      *close = u;
      break;
    }
    Expand(u, d, level, pu);
    least_key = kInf;
  }
  if (lower != nullptr) *lower = std::min(best, least_key);
  bound_ = nullptr;
  return best;
}

MultiLevelOverlay::Bounded MultiLevelOverlay::BoundedCost(int32_t s, int32_t t,
                                                          const CostLowerBound& bound, double upper,
                                                          double factor) {
  int32_t close = -1;
  Bounded out;
  const double found = Search(s, t, &close, &bound, upper, factor, &out.lower_bound);
  out.cost = std::min(found, upper);
  return out;
}

double MultiLevelOverlay::Cost(int32_t s, int32_t t) {
  int32_t close = -1;
  return Search(s, t, &close);
}

void MultiLevelOverlay::UnpackInPlace(int32_t a, int32_t b, std::vector<int32_t>* out) {
  const PathResult piece = places_.PathInside({{a, 0.0}}, b);
  if (piece.nodes.size() > 1) out->insert(out->end(), piece.nodes.begin() + 1, piece.nodes.end());
}

void MultiLevelOverlay::UnpackClique(int level, int32_t a, int32_t b, std::vector<int32_t>* out) {
  if (level == 1) {
    UnpackInPlace(tid_node_[static_cast<size_t>(a)], tid_node_[static_cast<size_t>(b)], out);
    return;
  }
  SearchInCell(level, a, b, &unpack_ws_);
  // Copy the steps out before recursing (the workspace is reused).
  std::vector<std::pair<int32_t, int8_t>> steps;  // (tid, via) from b back to a
  for (int32_t v = b; v != -1 && v != a; v = unpack_ws_.parent[static_cast<size_t>(v)])
    steps.emplace_back(v, unpack_ws_.via[static_cast<size_t>(v)]);
  std::reverse(steps.begin(), steps.end());
  int32_t from = a;
  for (const auto& [v, via] : steps) {
    if (via == 0)
      out->push_back(tid_node_[static_cast<size_t>(v)]);
    else
      UnpackClique(via, from, v, out);
    from = v;
  }
}

HierPath MultiLevelOverlay::Path(int32_t s, int32_t t) {
  int32_t close = -1;
  HierPath r;
  r.cost = Search(s, t, &close);
  if (!std::isfinite(r.cost) || close == -1) return r;
  r.found = true;
  r.lower_bound = r.cost;
  r.nodes.push_back(s);
  if (close == -2) {  // inside the shared place
    UnpackInPlace(s, t, &r.nodes);
    return r;
  }
  std::vector<std::pair<int32_t, int8_t>> steps;  // (search id, via) from close back to start
  for (int32_t v = close; v != -1; v = parent_[static_cast<size_t>(v)])
    steps.emplace_back(v, via_[static_cast<size_t>(v)]);
  std::reverse(steps.begin(), steps.end());
  int32_t from = -1;
  for (const auto& [v, via] : steps) {
    const int32_t node = NodeOf(v);
    if (via == -1)
      UnpackInPlace(s, node, &r.nodes);  // a seed: inside the start place
    else if (via == 0 && from >= 0)
      r.nodes.push_back(node);
    else if (via > 0)
      UnpackClique(via, from, v, &r.nodes);
    from = v;
  }
  const int32_t last = NodeOf(close);
  if (last != t) UnpackInPlace(last, t, &r.nodes);
  return r;
}

}  // namespace toponav::algorithms
