#include "algorithms/topomap/multilevel_overlay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <thread>

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

MultiLevelOverlay::MultiLevelOverlay(PlaceOverlay& places, const SlinkHierarchy& hierarchy,
                                     int threads)
    : places_(places), h_(hierarchy), g_(places.graph()), threads_(std::max(1, threads)) {
  Rebuild(nullptr);
}

void MultiLevelOverlay::Update(const std::vector<std::vector<int32_t>>& changed) {
  Rebuild(&changed);
}

// The rebuild in steps: number the transition nodes, find the arcs between places and the
// level each crosses, lay out the cells, customize them bottom-up (keeping what an update left
// alone), size the query workspace.
void MultiLevelOverlay::Rebuild(const std::vector<std::vector<int32_t>>* changed) {
  // What an update may reuse: the previous cells, their places' cells and transition nodes.
  Previous old;
  std::swap(old.cells, cells_);
  old.ancestors = std::move(ancestors_);
  old.tid_node = std::move(tid_node_);
  old.levels = old.cells.size();
  customized_ = 0;
  const size_t largest_place = NumberTransitions(old.tid_node);
  const std::vector<int8_t> transition_level = BuildCuts();
  LayOutCells(transition_level);
  for (int l = 2; l <= h_.num_levels(); ++l) CustomizeLevel(l, changed, &old);
  const size_t ids = tid_node_.size() + 2 * largest_place;
  dist_.assign(ids, kInf);
  key_.assign(ids, kInf);
  potential_.assign(ids, std::numeric_limits<double>::quiet_NaN());
  parent_.assign(ids, -1);
  via_.assign(ids, 0);
  heap_.Reset(ids, key_.data());
  query_cells_s_.resize(cells_.size());
  query_cells_t_.resize(cells_.size());
}

size_t MultiLevelOverlay::NumberTransitions(const std::vector<int32_t>& previous) {
  // Only the previous transition nodes are reset (not the whole node array).
  if (tid_.size() != static_cast<size_t>(g_.num_nodes())) {
    tid_.assign(static_cast<size_t>(g_.num_nodes()), -1);
  } else {
    for (int32_t v : previous) tid_[static_cast<size_t>(v)] = -1;
  }
  tid_node_.clear();
  tid_place_.clear();
  touched_.clear();
  const auto levels = static_cast<size_t>(h_.num_levels());
  const int32_t num_places = h_.num_places();  // the mapped places (PlaceOverlay::num_active)
  cells_.resize(levels);
  // Each place's cells at levels 1..L in one row, so a query reads one cache line per node.
  ancestors_.assign(static_cast<size_t>(places_.num_places()) * levels, -1);
  for (int32_t p = 0; p < num_places; ++p) {
    for (size_t l = 0; l < levels; ++l)
      ancestors_[static_cast<size_t>(p) * levels + l] = h_.levels()[l][static_cast<size_t>(p)];
  }
  // Transition ids, place by place, so a place's transition nodes are a contiguous run of tids.
  size_t largest_place = 0;
  for (int32_t p = 0; p < places_.num_places(); ++p) {
    largest_place = std::max(largest_place, places_.members(p).size());
    if (p >= num_places) continue;
    for (int32_t v : places_.transition_nodes(p)) {
      tid_[static_cast<size_t>(v)] = static_cast<int32_t>(tid_node_.size());
      tid_node_.push_back(v);
      tid_place_.push_back(p);
    }
  }
  return largest_place;
}

std::vector<int8_t> MultiLevelOverlay::BuildCuts() {
  const size_t k = tid_node_.size();
  const auto levels = static_cast<int>(cells_.size());
  // Arcs between places with their crossing level; a node's transition level is the highest
  // crossing level of the arcs into or out of it.
  std::vector<int8_t> transition_level(k, 0);
  cut_begin_.assign(k + 1, 0);
  // Written in place (an update reuses the arrays' memory: fresh pages cost more than the work).
  cut_head_.clear();
  cut_cost_.clear();
  cut_level_.clear();
  for (size_t i = 0; i < k; ++i) {
    const int32_t u = tid_node_[i];
    const int32_t pu = tid_place_[i];
    const size_t first = cut_head_.size();
    // The place overlay's list of u's arcs to other mapped places: both ends are transition
    // nodes, so no scan of u's arcs inside its place.
    const auto local = static_cast<size_t>(places_.local_index(u));
    const std::span<const int32_t> heads = places_.cut_heads(pu, local);
    const std::span<const double> costs = places_.cut_costs(pu, local);
    for (size_t a = 0; a < heads.size(); ++a) {
      const int32_t v = tid_[static_cast<size_t>(heads[a])];
      if (v < 0) continue;  // a place the hierarchy has not taken yet
      const int32_t pv = tid_place_[static_cast<size_t>(v)];
      int level = 1;
      while (level < levels && CellOfPlace(level + 1, pu) != CellOfPlace(level + 1, pv)) ++level;
      const auto l8 = static_cast<int8_t>(level);
      // Highest level first, in arc order within a level (an insertion: stable, in place; a
      // node has a handful of such arcs).
      size_t at = cut_head_.size();
      cut_head_.push_back(v);
      cut_cost_.push_back(costs[a]);
      cut_level_.push_back(l8);
      for (; at > first && cut_level_[at - 1] < l8; --at) {
        cut_head_[at] = cut_head_[at - 1];
        cut_cost_[at] = cut_cost_[at - 1];
        cut_level_[at] = cut_level_[at - 1];
      }
      cut_head_[at] = v;
      cut_cost_[at] = costs[a];
      cut_level_[at] = l8;
      transition_level[i] = std::max(transition_level[i], l8);
      transition_level[static_cast<size_t>(v)] =
          std::max(transition_level[static_cast<size_t>(v)], l8);
    }
    cut_begin_[i + 1] = static_cast<int64_t>(cut_head_.size());
  }
  return transition_level;
}

void MultiLevelOverlay::LayOutCells(const std::vector<int8_t>& transition_level) {
  const size_t k = tid_node_.size();
  const size_t levels = cells_.size();
  const int32_t num_places = h_.num_places();
  // Level 1: the places, with PlaceOverlay's cliques (the same node order).
  transition_index_.assign(k * levels, -1);
  cells_[0].resize(static_cast<size_t>(num_places));
  for (int32_t p = 0; p < num_places; ++p) {
    Cell& cell = cells_[0][static_cast<size_t>(p)];
    cell.interval = places_.interval(p);
    cell.transition.reserve(places_.transition_nodes(p).size());
    for (int32_t v : places_.transition_nodes(p)) {
      const int32_t t = tid_[static_cast<size_t>(v)];
      transition_index_[static_cast<size_t>(t) * levels] = places_.local_index(v);
      cell.transition.push_back(t);
    }
  }
  // Levels 2..L: the transition nodes whose arcs cross that level, in tid order. Each level's
  // nodes are among the level below's, so the list only shrinks going up.
  std::vector<int32_t> crossing;
  for (size_t i = 0; i < k; ++i) {
    if (transition_level[i] >= 2) crossing.push_back(static_cast<int32_t>(i));
  }
  for (size_t l = 2; l <= levels; ++l) {
    auto& cells = cells_[l - 1];
    cells.resize(static_cast<size_t>(h_.level_size(static_cast<int>(l) - 1)));
    size_t kept = 0;
    for (const int32_t i : crossing) {
      if (static_cast<size_t>(transition_level[static_cast<size_t>(i)]) < l) continue;
      crossing[kept++] = i;
      auto& b = cells[static_cast<size_t>(CellOfTid(static_cast<int>(l), i))].transition;
      transition_index_[static_cast<size_t>(i) * levels + l - 1] = static_cast<int32_t>(b.size());
      b.push_back(i);
    }
    crossing.resize(kept);
  }
}

MultiLevelOverlay::Cell* MultiLevelOverlay::Reusable(int l, size_t c, int32_t rep,
                                                     Previous* old) const {
  if (static_cast<size_t>(l) > old->levels || rep < 0) return nullptr;
  const size_t row = static_cast<size_t>(rep) * old->levels;
  if (row >= old->ancestors.size()) return nullptr;
  const int32_t oc = old->ancestors[row + static_cast<size_t>(l - 1)];
  if (oc < 0) return nullptr;  // the place was not mapped before
  Cell& prev = old->cells[static_cast<size_t>(l - 1)][static_cast<size_t>(oc)];
  const std::vector<int32_t>& now = cells_[static_cast<size_t>(l - 1)][c].transition;
  if (prev.transition.size() != now.size() || prev.clique.size() != now.size() * now.size())
    return nullptr;
  for (size_t i = 0; i < now.size(); ++i) {
    if (old->tid_node[static_cast<size_t>(prev.transition[i])] !=
        tid_node_[static_cast<size_t>(now[i])])
      return nullptr;
  }
  return &prev;
}

void MultiLevelOverlay::CustomizeLevel(int l, const std::vector<std::vector<int32_t>>* changed,
                                       Previous* old) {
  // The cells of one level are independent. After an update a cell keeps its clique when SLINK
  // left its places alone and its transition nodes are the same.
  auto& cells = cells_[static_cast<size_t>(l - 1)];
  std::vector<uint8_t> is_changed(cells.size(), changed == nullptr ? 1 : 0);
  if (changed != nullptr && static_cast<size_t>(l - 1) < changed->size()) {
    for (int32_t c : (*changed)[static_cast<size_t>(l - 1)]) is_changed[static_cast<size_t>(c)] = 1;
  }
  std::vector<int32_t> rep(cells.size(), -1);  // a place of each cell
  for (int32_t p = h_.num_places() - 1; p >= 0; --p)
    rep[static_cast<size_t>(CellOfPlace(l, p))] = p;
  std::vector<int32_t> todo;
  for (size_t c = 0; c < cells.size(); ++c) {
    Cell* prev = is_changed[c] != 0 ? nullptr : Reusable(l, c, rep[c], old);
    if (prev != nullptr) {
      cells[c].clique = std::move(prev->clique);
      cells[c].interval = prev->interval;
    } else {
      todo.push_back(static_cast<int32_t>(c));
    }
  }
  const auto n_cells = static_cast<int32_t>(todo.size());
  customized_ += n_cells;
  const int workers = threads_;
  auto run = [&](int worker) {
    CellSearch ws;
    for (int32_t i = worker; i < n_cells; i += workers)
      Customize(l, todo[static_cast<size_t>(i)], &ws);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < std::min(workers, n_cells); ++w) pool.emplace_back(run, w);
  run(0);
  for (std::thread& t : pool) t.join();
}

int32_t MultiLevelOverlay::num_cells(int level) const {
  return static_cast<int32_t>(cells_[static_cast<size_t>(level - 1)].size());
}

std::vector<int32_t> MultiLevelOverlay::TransitionNodes(int level, int32_t cell) const {
  std::vector<int32_t> nodes;
  for (int32_t t : cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)].transition)
    nodes.push_back(tid_node_[static_cast<size_t>(t)]);
  return nodes;
}

PlaceInterval MultiLevelOverlay::Interval(int level, int32_t cell) const {
  return cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)].interval;
}

const double* MultiLevelOverlay::CliqueRow(int level, int32_t cell, int32_t i) const {
  const Cell& c = cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)];
  const std::vector<double>& clique = level == 1 ? places_.clique(cell) : c.clique;
  return clique.data() + static_cast<size_t>(i) * c.transition.size();
}

void MultiLevelOverlay::SearchInCell(int level, int32_t source, int32_t target,
                                     CellSearch* ws) const {
  const size_t k = tid_node_.size();
  if (ws->dist.size() != k) {
    ws->dist.assign(k, kInf);
    ws->parent.assign(k, -1);
    ws->via.assign(k, 0);
    ws->heap.Reset(k, ws->dist.data());
    ws->touched.clear();
  }
  for (int32_t t : ws->touched) {
    ws->dist[static_cast<size_t>(t)] = kInf;
    ws->parent[static_cast<size_t>(t)] = -1;
  }
  ws->heap.Forget(ws->touched);
  ws->touched.clear();
  const int child = level - 1;
  ws->dist[static_cast<size_t>(source)] = 0.0;
  ws->via[static_cast<size_t>(source)] = 0;
  ws->touched.push_back(source);
  ws->heap.Update(source);
  auto relax = [&](int32_t from, int32_t to, double nd, int8_t via) {
    if (nd < ws->dist[static_cast<size_t>(to)]) {
      if (!std::isfinite(ws->dist[static_cast<size_t>(to)])) ws->touched.push_back(to);
      ws->dist[static_cast<size_t>(to)] = nd;
      ws->parent[static_cast<size_t>(to)] = from;
      ws->via[static_cast<size_t>(to)] = via;
      ws->heap.Update(to);
    }
  };
  while (!ws->heap.empty()) {
    const int32_t u = ws->heap.Pop();
    const double d = ws->dist[static_cast<size_t>(u)];
    if (u == target) break;
    // The child cell's clique ...
    // (not after a clique step: cliques are shortest distances, so a second step in the same
    // clique is never shorter).
    const int32_t cu = CellOfTid(child, u);
    const int32_t bi = TransitionIndex(child, u);
    if (bi >= 0 && ws->via[static_cast<size_t>(u)] == 0) {
      const auto& b = cells_[static_cast<size_t>(child - 1)][static_cast<size_t>(cu)].transition;
      const double* row = CliqueRow(child, cu, bi);
      for (size_t j = 0; j < b.size(); ++j) {
        if (std::isfinite(row[j]) && b[j] != u)
          relax(u, b[j], d + row[j], static_cast<int8_t>(child));
      }
    }
    // ... and the arcs to the other children of this cell (crossing level `child` exactly).
    for (int64_t a = cut_begin_[static_cast<size_t>(u)]; a < cut_begin_[static_cast<size_t>(u) + 1];
         ++a) {
      if (cut_level_[static_cast<size_t>(a)] != child) continue;
      relax(u, cut_head_[static_cast<size_t>(a)], d + cut_cost_[static_cast<size_t>(a)], 0);
    }
  }
}

void MultiLevelOverlay::Customize(int level, int32_t cell, CellSearch* ws) {
  Cell& c = cells_[static_cast<size_t>(level - 1)][static_cast<size_t>(cell)];
  const size_t k = c.transition.size();
  c.clique.assign(k * k, kInf);
  PlaceInterval iv{kInf, 0.0};
  for (size_t i = 0; i < k; ++i) {
    SearchInCell(level, c.transition[i], -1, ws);
    for (size_t j = 0; j < k; ++j) {
      const double d = ws->dist[static_cast<size_t>(c.transition[j])];
      c.clique[i * k + j] = d;
      if (i != j && std::isfinite(d)) {
        iv.min = std::min(iv.min, d);
        iv.max = std::max(iv.max, d);
      }
    }
  }
  c.interval = std::isfinite(iv.min) ? iv : PlaceInterval{0.0, 0.0};
}

size_t MultiLevelOverlay::memory_bytes() const {
  size_t bytes = (tid_.size() + tid_node_.size() + tid_place_.size() + cut_head_.size()) * 4 +
                 cut_begin_.size() * 8 + cut_cost_.size() * 8 + cut_level_.size() +
                 dist_.size() * 13 + (transition_index_.size() + ancestors_.size()) * 4;
  for (const auto& level : cells_) {
    for (const Cell& c : level) bytes += c.transition.size() * 4 + c.clique.size() * 8;
  }
  return bytes;
}

}  // namespace toponav::algorithms
