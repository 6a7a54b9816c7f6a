#include "algorithms/topomap/rhps.h"

#include "algorithms/topomap/min_heap.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

RecursiveHierarchicalSearch::RecursiveHierarchicalSearch(PlaceOverlay* overlay,
                                                         const SlinkHierarchy* hierarchy)
    : overlay_(overlay), h_(hierarchy) {
  const Graph& g = overlay->graph();
  const std::vector<int32_t>& place_of = overlay->place_of();
  const int levels = h_->num_levels();
  intervals_.resize(static_cast<size_t>(levels));
  arcs_.resize(static_cast<size_t>(levels));
  ShortestPathSearch search(g);
  for (int l = 0; l < levels; ++l) {
    const std::vector<int32_t>& cluster_of_place = h_->levels()[static_cast<size_t>(l)];
    const auto k = static_cast<size_t>(h_->level_size(l));
    auto& arcs = arcs_[static_cast<size_t>(l)];
    arcs.assign(k, {});
    for (int32_t p = 0; p < overlay->num_places(); ++p) {
      const int32_t cp = cluster_of_place[static_cast<size_t>(p)];
      for (const auto& [q, c] : overlay->place_arcs(p)) {
        const int32_t cq = cluster_of_place[static_cast<size_t>(q)];
        if (cq == cp) continue;
        auto& out = arcs[static_cast<size_t>(cp)];
        auto it =
            std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == cq; });
        if (it == out.end())
          out.emplace_back(cq, c);
        else
          it->second = std::min(it->second, c);
      }
    }
    auto& iv = intervals_[static_cast<size_t>(l)];
    iv.assign(k, {});
    if (l == 0) {
      for (size_t p = 0; p < k; ++p) iv[p] = overlay->interval(static_cast<int32_t>(p));
      continue;
    }
    // Transition nodes of each cluster and the shortest paths between them inside it.
    std::vector<std::vector<int32_t>> transition(k);
    for (int32_t u = 0; u < g.num_nodes(); ++u) {
      const int32_t cu = cluster_of_place[static_cast<size_t>(place_of[static_cast<size_t>(u)])];
      for (int64_t a = g.begin(u); a < g.end(u); ++a) {
        if (cluster_of_place[static_cast<size_t>(place_of[static_cast<size_t>(g.head(a))])] != cu) {
          transition[static_cast<size_t>(cu)].push_back(u);
          break;
        }
      }
    }
    std::vector<uint8_t> allowed(static_cast<size_t>(overlay->num_places()), 0);
    for (size_t c = 0; c < k; ++c) {
      const auto& tr = transition[c];
      for (int32_t p = 0; p < overlay->num_places(); ++p) {
        allowed[static_cast<size_t>(p)] =
            cluster_of_place[static_cast<size_t>(p)] == static_cast<int32_t>(c) ? 1 : 0;
      }
      PlaceInterval best{kInf, 0.0};
      for (int32_t a : tr) {
        const std::vector<double>& d = search.DistancesFrom(a, SearchFilter{&place_of, &allowed});
        for (int32_t b : tr) {
          const double x = d[static_cast<size_t>(b)];
          if (b == a || !std::isfinite(x)) continue;
          best.min = std::min(best.min, x);
          best.max = std::max(best.max, x);
        }
      }
      iv[c] = std::isfinite(best.min) ? best : PlaceInterval{0.0, 0.0};
    }
  }
}

std::vector<int32_t> RecursiveHierarchicalSearch::PlaceRoute(int32_t s, int32_t t) const {
  const std::vector<int32_t>& place_of = overlay_->place_of();
  const int32_t ps = place_of[static_cast<size_t>(s)], pt = place_of[static_cast<size_t>(t)];
  if (ps == pt) return {ps};
  const int top = h_->CommonAncestorLevel(ps, pt);
  if (top < 1) return {};  // different components
  const auto& levels = h_->levels();
  // Children of the common ancestor, at level top - 1.
  const int32_t ancestor = levels[static_cast<size_t>(top)][static_cast<size_t>(ps)];
  std::vector<uint8_t> allowed(static_cast<size_t>(h_->level_size(top - 1)), 0);
  for (int32_t p = 0; p < overlay_->num_places(); ++p) {
    if (levels[static_cast<size_t>(top)][static_cast<size_t>(p)] == ancestor) {
      allowed[static_cast<size_t>(levels[static_cast<size_t>(top - 1)][static_cast<size_t>(p)])] =
          1;
    }
  }
  std::vector<int32_t> route;
  for (int l = top - 1; l >= 0; --l) {
    const auto& level = levels[static_cast<size_t>(l)];
    route =
        OptimisticRoute(arcs_[static_cast<size_t>(l)], intervals_[static_cast<size_t>(l)],
                        level[static_cast<size_t>(ps)], level[static_cast<size_t>(pt)], &allowed);
    if (route.empty()) return overlay_->PlaceRoute(s, t);  // a cluster not strongly connected
    if (l == 0) break;
    // The next level down may enter only the children of the clusters on this route.
    std::vector<uint8_t> on_route(static_cast<size_t>(h_->level_size(l)), 0);
    for (int32_t c : route) on_route[static_cast<size_t>(c)] = 1;
    allowed.assign(static_cast<size_t>(h_->level_size(l - 1)), 0);
    for (int32_t p = 0; p < overlay_->num_places(); ++p) {
      if (on_route[static_cast<size_t>(level[static_cast<size_t>(p)])] != 0) {
        allowed[static_cast<size_t>(levels[static_cast<size_t>(l - 1)][static_cast<size_t>(p)])] =
            1;
      }
    }
  }
  return route;
}

double RecursiveHierarchicalSearch::Cost(int32_t s, int32_t t) const {
  return overlay_->RefineCost(s, t, PlaceRoute(s, t));
}

}  // namespace toponav::algorithms
