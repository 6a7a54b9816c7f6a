// PlaceOverlay's per-place update (place_overlay.h): one place's clique and border tables,
// recomputed for its new transition nodes only, by Dijkstra inside the place.
#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"
#include "algorithms/topomap/place_overlay.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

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

// Dijkstra inside the place from `source`. With `wanted` (per local node, 1 for the nodes whose
// distance is needed; `wanted_count` of them), it stops once those are settled: the other labels
// are then upper bounds only.
void LocalDistances(const LocalPlace& lp, int32_t source, std::vector<double>* dist,
                    IndexedMinHeap* heap, const std::vector<uint8_t>* wanted = nullptr,
                    size_t wanted_count = 0) {
  dist->assign(lp.offsets.size() - 1, kInf);
  double* d = dist->data();
  heap->Reset(dist->size(), d);
  d[source] = 0.0;
  heap->Update(source);
  size_t settled = 0;
  while (!heap->empty()) {
    const int32_t u = heap->Pop();
    if (wanted != nullptr && (*wanted)[static_cast<size_t>(u)] != 0 && ++settled == wanted_count)
      return;
    for (int32_t a = lp.offsets[static_cast<size_t>(u)]; a < lp.offsets[static_cast<size_t>(u) + 1];
         ++a) {
      const int32_t v = lp.heads[static_cast<size_t>(a)];
      const double nd = d[u] + lp.costs[static_cast<size_t>(a)];
      if (nd < d[v]) {
        d[v] = nd;
        heap->Update(v);
      }
    }
  }
}

// The shortest and the longest finite distance between two of a place's k transition nodes.
PlaceInterval CliqueInterval(const std::vector<double>& c, size_t k) {
  PlaceInterval iv{kInf, 0.0};
  for (size_t i = 0; i < k; ++i) {
    for (size_t j = 0; j < k; ++j) {
      if (i != j && std::isfinite(c[i * k + j])) {
        iv.min = std::min(iv.min, c[i * k + j]);
        iv.max = std::max(iv.max, c[i * k + j]);
      }
    }
  }
  return std::isfinite(iv.min) ? iv : PlaceInterval{0.0, 0.0};
}

}  // namespace

void PlaceOverlay::UpdatePlace(int32_t place, const std::vector<int32_t>& kept,
                               const std::vector<double>& kept_clique) {
  const auto& t = transition_[static_cast<size_t>(place)];
  const auto& m = members_[static_cast<size_t>(place)];
  const size_t k = t.size(), k_old = kept.size();
  // Each transition node's position in the previous list (both lists are in node order).
  std::vector<int32_t> old_pos(k, -1);
  for (size_t i = 0, j = 0; i < k && j < k_old;) {
    if (t[i] == kept[j])
      old_pos[i++] = static_cast<int32_t>(j++);
    else if (t[i] < kept[j])
      ++i;
    else
      ++j;
  }
  BorderTable old_to, old_from;
  std::swap(old_to, to_border_[static_cast<size_t>(place)]);
  std::swap(old_from, from_border_[static_cast<size_t>(place)]);
  auto& c = clique_[static_cast<size_t>(place)];
  c.assign(k * k, kInf);
  if (tables_) {
    to_border_[static_cast<size_t>(place)].Reset(symmetric_ ? 0 : m.size() * k, single_);
    from_border_[static_cast<size_t>(place)].Reset(m.size() * k, single_);
  }
  auto& to = to_border_[static_cast<size_t>(place)];
  auto& from = from_border_[static_cast<size_t>(place)];
  bool any_new = false, any_kept = false;
  for (size_t i = 0; i < k; ++i) {
    if (old_pos[i] < 0) {
      any_new = true;
      continue;
    }
    any_kept = true;
    const auto oi = static_cast<size_t>(old_pos[i]);
    for (size_t j = 0; j < k; ++j) {
      if (old_pos[j] >= 0) c[i * k + j] = kept_clique[oi * k_old + static_cast<size_t>(old_pos[j])];
    }
    if (!tables_) continue;
    for (size_t v = 0; v < m.size(); ++v) {
      if (!symmetric_) to.Set(v * k + i, old_to.Get(v * k_old + oi));
      from.Set(v * k + i, old_from.Get(v * k_old + oi));
    }
  }
  if (any_new) {
    LocalPlace lp;
    std::vector<double> dist;
    IndexedMinHeap heap;
    // Forward from each new node: its clique row and d(it -> node); reversed: its column and
    // d(node -> it). The reversed pass is needed for the tables or for the kept rows, unless
    // the arcs are symmetric (then the column is the row).
    const bool reversed = !symmetric_ && (tables_ || any_kept);
    // Without tables only the transition nodes' distances are kept: each search stops there.
    std::vector<uint8_t> wanted;
    if (!tables_) {
      wanted.assign(m.size(), 0);
      for (int32_t v : t) wanted[static_cast<size_t>(index_in_place_[static_cast<size_t>(v)])] = 1;
    }
    for (int pass = 0; pass < (reversed ? 2 : 1); ++pass) {
      BuildLocalPlace(g_, m, place_of_, index_in_place_, pass == 1, &lp);
      for (size_t i = 0; i < k; ++i) {
        if (old_pos[i] >= 0) continue;
        LocalDistances(lp, index_in_place_[static_cast<size_t>(t[i])], &dist, &heap,
                       tables_ ? nullptr : &wanted, k);
        for (size_t j = 0; j < k; ++j) {
          const double d = dist[static_cast<size_t>(index_in_place_[static_cast<size_t>(t[j])])];
          (pass == 0 ? c[i * k + j] : c[j * k + i]) = d;
          if (symmetric_) c[j * k + i] = d;
        }
        if (!tables_) continue;
        auto& table = pass == 0 ? from : to;
        for (size_t v = 0; v < m.size(); ++v) table.Set(v * k + i, dist[v]);
      }
    }
  }
  intervals_[static_cast<size_t>(place)] = CliqueInterval(c, k);
}

}  // namespace toponav::algorithms
