#include "algorithms/topomap/rhps.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

RecursiveHierarchicalSearch::RecursiveHierarchicalSearch(PlaceOverlay* overlay,
                                                         const SlinkHierarchy* hierarchy,
                                                         const MultiLevelOverlay& cells)
    : overlay_(overlay), h_(hierarchy) {
  const int levels = h_->num_levels();
  intervals_.resize(static_cast<size_t>(levels));
  arcs_.resize(static_cast<size_t>(levels));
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
    iv.resize(k);
    for (size_t c = 0; c < k; ++c) iv[c] = cells.Interval(l + 1, static_cast<int32_t>(c));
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
