#include "algorithms/topomap/multilevel_overlay.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

MultiLevelOverlay::MultiLevelOverlay(const PlaceOverlay& places, const SlinkHierarchy& hierarchy,
                                     int threads)
    : places_(places),
      h_(hierarchy),
      g_(places.graph()),
      tid_(static_cast<size_t>(places.graph().num_nodes()), -1),
      dist_(static_cast<size_t>(places.graph().num_nodes()), kInf),
      parent_(static_cast<size_t>(places.graph().num_nodes()), -1),
      via_(static_cast<size_t>(places.graph().num_nodes()), 0),
      ground_(places.graph()),
      allowed_(static_cast<size_t>(places.num_places()), 0) {
  const int levels = h_.num_levels();
  const std::vector<int32_t>& place_of = places_.place_of();
  // Transition ids, place by place.
  for (int32_t p = 0; p < places_.num_places(); ++p) {
    for (int32_t v : places_.transition_nodes(p)) {
      tid_[static_cast<size_t>(v)] = static_cast<int32_t>(tid_node_.size());
      tid_node_.push_back(v);
    }
  }
  const size_t k = tid_node_.size();
  // Arcs between places with their crossing level; a node's boundary level is the highest
  // crossing level of the arcs into or out of it.
  std::vector<int8_t> boundary_level(k, 0);
  cut_begin_.assign(k + 1, 0);
  struct Cut {
    int32_t head;
    double cost;
    int8_t level;
  };
  std::vector<Cut> cuts;
  for (size_t i = 0; i < k; ++i) {
    const int32_t u = tid_node_[i];
    const size_t first = cuts.size();
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      if (place_of[static_cast<size_t>(v)] == place_of[static_cast<size_t>(u)]) continue;
      int level = 1;
      while (level < levels && CellOf(level + 1, u) != CellOf(level + 1, v)) ++level;
      cuts.push_back({v, g_.cost(a), static_cast<int8_t>(level)});
      const auto l8 = static_cast<int8_t>(level);
      boundary_level[i] = std::max(boundary_level[i], l8);
      auto& bv = boundary_level[static_cast<size_t>(tid_[static_cast<size_t>(v)])];
      bv = std::max(bv, l8);
    }
    std::stable_sort(cuts.begin() + static_cast<ptrdiff_t>(first), cuts.end(),
                     [](const Cut& x, const Cut& y) { return x.level > y.level; });
    cut_begin_[i + 1] = static_cast<int64_t>(cuts.size());
  }
  for (const Cut& c : cuts) {
    cut_head_.push_back(c.head);
    cut_cost_.push_back(c.cost);
    cut_level_.push_back(c.level);
  }
  // Cells and their boundaries per level.
  cells_.resize(static_cast<size_t>(levels));
  boundary_index_.assign(static_cast<size_t>(levels), std::vector<int32_t>(k, -1));
  for (int l = 2; l <= levels; ++l) {
    auto& cells = cells_[static_cast<size_t>(l - 1)];
    cells.resize(static_cast<size_t>(h_.level_size(l - 1)));
    auto& index = boundary_index_[static_cast<size_t>(l - 1)];
    for (size_t i = 0; i < k; ++i) {
      if (boundary_level[i] < l) continue;
      auto& b = cells[static_cast<size_t>(CellOf(l, tid_node_[i]))].boundary;
      index[i] = static_cast<int32_t>(b.size());
      b.push_back(tid_node_[i]);
    }
  }
  // Level 1: the places, with PlaceOverlay's cliques (the same node order).
  cells_[0].resize(static_cast<size_t>(places_.num_places()));
  for (int32_t p = 0; p < places_.num_places(); ++p) {
    cells_[0][static_cast<size_t>(p)].boundary = places_.transition_nodes(p);
    cells_[0][static_cast<size_t>(p)].interval = places_.interval(p);
    for (int32_t v : places_.transition_nodes(p)) {
      boundary_index_[0][static_cast<size_t>(tid_[static_cast<size_t>(v)])] =
          places_.local_index(v);
    }
  }
  // Customization, bottom-up; the cells of one level are independent.
  const int workers = std::max(1, threads);
  for (int l = 2; l <= levels; ++l) {
    const auto n_cells = static_cast<int32_t>(cells_[static_cast<size_t>(l - 1)].size());
    auto run = [&](int worker) {
      CellSearch ws;
      for (int32_t c = worker; c < n_cells; c += workers) Customize(l, c, &ws);
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(run, w);
    run(0);
    for (std::thread& t : pool) t.join();
  }
  query_cells_s_.resize(static_cast<size_t>(levels));
  query_cells_t_.resize(static_cast<size_t>(levels));
}

int32_t MultiLevelOverlay::CellOf(int level, int32_t node) const {
  return h_.levels()[static_cast<size_t>(level - 1)]
                    [static_cast<size_t>(places_.place_of()[static_cast<size_t>(node)])];
}

int32_t MultiLevelOverlay::num_cells(int level) const {
  return static_cast<int32_t>(cells_[static_cast<size_t>(level - 1)].size());
}

const std::vector<int32_t>& MultiLevelOverlay::boundary(int level, int32_t cell) const {
  return cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)].boundary;
}

PlaceInterval MultiLevelOverlay::Interval(int level, int32_t cell) const {
  return cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)].interval;
}

int32_t MultiLevelOverlay::BoundaryIndex(int level, int32_t node) const {
  const int32_t t = tid_[static_cast<size_t>(node)];
  return t < 0 ? -1 : boundary_index_[static_cast<size_t>(level - 1)][static_cast<size_t>(t)];
}

double MultiLevelOverlay::CliqueEntry(int level, int32_t cell, int32_t i, int32_t j) const {
  const Cell& c = cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)];
  const size_t k = c.boundary.size();
  const std::vector<double>& clique = level == 1 ? places_.clique(cell) : c.clique;
  return clique[static_cast<size_t>(i) * k + static_cast<size_t>(j)];
}

void MultiLevelOverlay::SearchInCell(int level, int32_t source, int32_t target,
                                     CellSearch* ws) const {
  const size_t k = tid_node_.size();
  if (ws->dist.size() != k) {
    ws->dist.assign(k, kInf);
    ws->parent.assign(k, -1);
    ws->via.assign(k, 0);
  }
  for (int32_t t : ws->touched) {
    ws->dist[static_cast<size_t>(t)] = kInf;
    ws->parent[static_cast<size_t>(t)] = -1;
  }
  ws->touched.clear();
  ws->heap = MinHeap();
  const int child = level - 1;
  const int32_t src = tid_[static_cast<size_t>(source)];
  ws->dist[static_cast<size_t>(src)] = 0.0;
  ws->touched.push_back(src);
  ws->heap.push({0.0, src});
  const int32_t target_tid = target < 0 ? -1 : tid_[static_cast<size_t>(target)];
  auto relax = [&](int32_t from, int32_t to, double nd, int8_t via) {
    if (nd < ws->dist[static_cast<size_t>(to)]) {
      if (!std::isfinite(ws->dist[static_cast<size_t>(to)])) ws->touched.push_back(to);
      ws->dist[static_cast<size_t>(to)] = nd;
      ws->parent[static_cast<size_t>(to)] = from;
      ws->via[static_cast<size_t>(to)] = via;
      ws->heap.push({nd, to});
    }
  };
  while (!ws->heap.empty()) {
    const auto [d, ui] = ws->heap.top();
    ws->heap.pop();
    if (d > ws->dist[static_cast<size_t>(ui)]) continue;
    if (ui == target_tid) break;
    const int32_t u = tid_node_[static_cast<size_t>(ui)];
    // The child cell's clique ...
    const int32_t cu = CellOf(child, u);
    const int32_t bi = BoundaryIndex(child, u);
    if (bi >= 0) {
      const auto& b = cells_[static_cast<size_t>(child - 1)][static_cast<size_t>(cu)].boundary;
      for (size_t j = 0; j < b.size(); ++j) {
        const double c = CliqueEntry(child, cu, bi, static_cast<int32_t>(j));
        if (std::isfinite(c) && b[j] != u)
          relax(ui, tid_[static_cast<size_t>(b[j])], d + c, static_cast<int8_t>(child));
      }
    }
    // ... and the arcs to the other children of this cell.
    for (int64_t a = cut_begin_[static_cast<size_t>(ui)];
         a < cut_begin_[static_cast<size_t>(ui) + 1]; ++a) {
      if (cut_level_[static_cast<size_t>(a)] != child) continue;
      // Crossing level `child` exactly: between two children of this cell.
      const int32_t v = cut_head_[static_cast<size_t>(a)];
      relax(ui, tid_[static_cast<size_t>(v)], d + cut_cost_[static_cast<size_t>(a)], 0);
    }
  }
}

void MultiLevelOverlay::Customize(int level, int32_t cell, CellSearch* ws) {
  Cell& c = cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)];
  const size_t k = c.boundary.size();
  c.clique.assign(k * k, kInf);
  PlaceInterval iv{kInf, 0.0};
  for (size_t i = 0; i < k; ++i) {
    SearchInCell(level, c.boundary[i], -1, ws);
    for (size_t j = 0; j < k; ++j) {
      const double d = ws->dist[static_cast<size_t>(tid_[static_cast<size_t>(c.boundary[j])])];
      c.clique[i * k + j] = d;
      if (i != j && std::isfinite(d)) {
        iv.min = std::min(iv.min, d);
        iv.max = std::max(iv.max, d);
      }
    }
  }
  c.interval = std::isfinite(iv.min) ? iv : PlaceInterval{0.0, 0.0};
}

int MultiLevelOverlay::QueryLevel(int32_t v) const {
  const int32_t pv = places_.place_of()[static_cast<size_t>(v)];
  if (pv == query_ps_ || pv == query_pt_) return 0;
  for (int l = num_levels(); l >= 2; --l) {
    const int32_t c = h_.levels()[static_cast<size_t>(l - 1)][static_cast<size_t>(pv)];
    if (c != query_cells_s_[static_cast<size_t>(l - 1)] &&
        c != query_cells_t_[static_cast<size_t>(l - 1)])
      return l;
  }
  return 1;
}

double MultiLevelOverlay::Search(int32_t s, int32_t t, int32_t* close_node) {
  for (int32_t v : touched_) {
    dist_[static_cast<size_t>(v)] = kInf;
    parent_[static_cast<size_t>(v)] = -1;
  }
  touched_.clear();
  heap_ = MinHeap();
  const std::vector<int32_t>& place_of = places_.place_of();
  query_ps_ = place_of[static_cast<size_t>(s)];
  query_pt_ = place_of[static_cast<size_t>(t)];
  for (int l = 1; l <= num_levels(); ++l) {
    query_cells_s_[static_cast<size_t>(l - 1)] = CellOf(l, s);
    query_cells_t_[static_cast<size_t>(l - 1)] = CellOf(l, t);
  }
  auto relax = [&](int32_t from, int32_t to, double nd, int8_t via) {
    if (nd < dist_[static_cast<size_t>(to)]) {
      if (!std::isfinite(dist_[static_cast<size_t>(to)])) touched_.push_back(to);
      dist_[static_cast<size_t>(to)] = nd;
      parent_[static_cast<size_t>(to)] = from;
      via_[static_cast<size_t>(to)] = via;
      heap_.push({nd, to});
    }
  };
  const bool tables = places_.has_tables();
  double best = kInf;
  *close_node = -1;
  if (tables) {
    // Start from the start place's boundary at d_in(s, a); s itself closes when s and t share
    // a place.
    if (query_ps_ == query_pt_) {
      allowed_[static_cast<size_t>(query_ps_)] = 1;
      const PathResult inside =
          ground_.Dijkstra(s, t, SearchFilter{&places_.place_of(), &allowed_});
      allowed_[static_cast<size_t>(query_ps_)] = 0;
      if (inside.found) {
        best = inside.cost;
        *close_node = s;
      }
    }
    const auto& tr = places_.transition_nodes(query_ps_);
    const double* to = places_.to_border(s);
    for (size_t i = 0; i < tr.size(); ++i) {
      if (std::isfinite(to[i])) relax(s, tr[i], to[i], -1);
    }
  } else {
    relax(-1, s, 0.0, 0);
  }
  while (!heap_.empty()) {
    const auto [d, u] = heap_.top();
    heap_.pop();
    if (d > dist_[static_cast<size_t>(u)]) continue;
    if (d >= best) break;
    int level = QueryLevel(u);
    if (tables) {
      if (place_of[static_cast<size_t>(u)] == query_pt_) {
        const double c = d + places_.from_border(t)[static_cast<size_t>(places_.local_index(u))];
        if (c < best) {
          best = c;
          *close_node = u;
        }
      }
      level = std::max(level, 1);
    } else if (u == t) {
      best = d;
      *close_node = t;
      break;
    }
    if (level == 0) {
      for (int64_t a = g_.begin(u); a < g_.end(u); ++a) relax(u, g_.head(a), d + g_.cost(a), 0);
      continue;
    }
    const int32_t cu = CellOf(level, u);
    const int32_t bi = BoundaryIndex(level, u);
    if (bi >= 0) {
      const auto& b = cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cu)].boundary;
      for (size_t j = 0; j < b.size(); ++j) {
        const double c = CliqueEntry(level, cu, bi, static_cast<int32_t>(j));
        if (std::isfinite(c) && b[j] != u) relax(u, b[j], d + c, static_cast<int8_t>(level));
      }
    }
    const auto ui = static_cast<size_t>(tid_[static_cast<size_t>(u)]);
    for (int64_t a = cut_begin_[ui]; a < cut_begin_[ui + 1]; ++a) {
      if (cut_level_[static_cast<size_t>(a)] < level) break;  // sorted, highest level first
      relax(u, cut_head_[static_cast<size_t>(a)], d + cut_cost_[static_cast<size_t>(a)], 0);
    }
  }
  return best;
}

double MultiLevelOverlay::Cost(int32_t s, int32_t t) {
  int32_t close = -1;
  return Search(s, t, &close);
}

void MultiLevelOverlay::UnpackInPlace(int32_t a, int32_t b, std::vector<int32_t>* out) {
  const auto p = static_cast<size_t>(places_.place_of()[static_cast<size_t>(a)]);
  allowed_[p] = 1;
  const PathResult piece = ground_.Dijkstra(a, b, SearchFilter{&places_.place_of(), &allowed_});
  allowed_[p] = 0;
  if (piece.nodes.size() > 1) out->insert(out->end(), piece.nodes.begin() + 1, piece.nodes.end());
}

void MultiLevelOverlay::UnpackClique(int level, int32_t a, int32_t b, std::vector<int32_t>* out) {
  if (level == 1) {
    UnpackInPlace(a, b, out);
    return;
  }
  SearchInCell(level, a, b, &unpack_ws_);
  // Copy the steps out before recursing (the workspace is reused).
  std::vector<std::pair<int32_t, int8_t>> steps;  // (node, via) from b back to a
  for (int32_t v = tid_[static_cast<size_t>(b)]; v != -1 && tid_node_[static_cast<size_t>(v)] != a;
       v = unpack_ws_.parent[static_cast<size_t>(v)]) {
    steps.emplace_back(v, unpack_ws_.via[static_cast<size_t>(v)]);
  }
  std::reverse(steps.begin(), steps.end());
  int32_t from = a;
  for (const auto& [vt, via] : steps) {
    const int32_t v = tid_node_[static_cast<size_t>(vt)];
    if (via == 0)
      out->push_back(v);
    else
      UnpackClique(via, from, v, out);
    from = v;
  }
}

HierPath MultiLevelOverlay::Path(int32_t s, int32_t t) {
  int32_t close = -1;
  HierPath r;
  r.cost = Search(s, t, &close);
  if (!std::isfinite(r.cost) || close < 0) return r;
  r.found = true;
  r.lower_bound = r.cost;
  r.nodes.push_back(s);
  if (places_.has_tables() && close == s) {  // inside the shared place
    UnpackInPlace(s, t, &r.nodes);
    return r;
  }
  std::vector<std::pair<int32_t, int8_t>> steps;  // (node, via) from close back to the start
  for (int32_t v = close; v != -1 && !(v == s && via_[static_cast<size_t>(v)] == 0 &&
                                       parent_[static_cast<size_t>(v)] == -1);
       v = parent_[static_cast<size_t>(v)]) {
    steps.emplace_back(v, via_[static_cast<size_t>(v)]);
    if (via_[static_cast<size_t>(v)] == -1) break;  // a seed: its parent is s
  }
  std::reverse(steps.begin(), steps.end());
  int32_t from = s;
  for (const auto& [v, via] : steps) {
    if (via == -1)
      UnpackInPlace(s, v, &r.nodes);
    else if (via == 0)
      r.nodes.push_back(v);
    else
      UnpackClique(via, from, v, &r.nodes);
    from = v;
  }
  if (close != t) UnpackInPlace(close, t, &r.nodes);
  return r;
}

size_t MultiLevelOverlay::memory_bytes() const {
  size_t bytes = (tid_.size() + tid_node_.size() + cut_head_.size()) * 4 + cut_begin_.size() * 8 +
                 cut_cost_.size() * 8 + cut_level_.size() + dist_.size() * 13;
  for (const auto& level : cells_) {
    for (const Cell& c : level) bytes += c.boundary.size() * 4 + c.clique.size() * 8;
  }
  for (const auto& index : boundary_index_) bytes += index.size() * 4;
  return bytes;
}

}  // namespace toponav::algorithms
