#include "algorithms/topomap/rhps.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

RecursiveHierarchicalSearch::RecursiveHierarchicalSearch(PlaceOverlay* overlay,
                                                         const SlinkHierarchy* hierarchy,
                                                         MultiLevelOverlay& cells)
    : overlay_(overlay), h_(hierarchy), cells_(cells) {
  Rebuild();
}

void RecursiveHierarchicalSearch::Rebuild() {
  const MultiLevelOverlay& cells = cells_;
  const int levels = h_->num_levels();
  intervals_.resize(static_cast<size_t>(levels));
  arcs_.resize(static_cast<size_t>(levels));
  work_.resize(static_cast<size_t>(levels));
  for (int l = 0; l < levels; ++l) {
    const std::vector<int32_t>& cluster_of_place = h_->levels()[static_cast<size_t>(l)];
    const auto k = static_cast<size_t>(h_->level_size(l));
    auto& arcs = arcs_[static_cast<size_t>(l)];
    arcs.assign(k, {});
    for (int32_t p = 0; p < h_->num_places(); ++p) {
      const int32_t cp = cluster_of_place[static_cast<size_t>(p)];
      for (const auto& [q, c] : overlay_->place_arcs(p)) {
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
    work_[static_cast<size_t>(l)].allowed.assign(k, 0);
  }
  // The children of every cluster, one level down.
  children_.resize(static_cast<size_t>(levels));
  for (int l = 1; l < levels; ++l) {
    const auto& up = h_->levels()[static_cast<size_t>(l)];
    const auto& down = h_->levels()[static_cast<size_t>(l - 1)];
    auto& kids = children_[static_cast<size_t>(l)];
    kids.assign(static_cast<size_t>(h_->level_size(l)), {});
    std::vector<uint8_t> seen(static_cast<size_t>(h_->level_size(l - 1)), 0);
    for (size_t p = 0; p < up.size(); ++p) {
      if (seen[static_cast<size_t>(down[p])] != 0) continue;
      seen[static_cast<size_t>(down[p])] = 1;
      kids[static_cast<size_t>(up[p])].push_back(down[p]);
    }
  }
}

std::vector<int32_t> RecursiveHierarchicalSearch::RouteAtLevel(
    int level, int32_t a, int32_t b, const std::vector<int32_t>& allowed) const {
  Workspace& ws = work_[static_cast<size_t>(level)];
  for (int32_t c : allowed) ws.allowed[static_cast<size_t>(c)] = 1;
  std::vector<int32_t> route =
      OptimisticRoute(arcs_[static_cast<size_t>(level)], intervals_[static_cast<size_t>(level)], a,
                      b, &ws.allowed, &ws.route);
  for (int32_t c : allowed) ws.allowed[static_cast<size_t>(c)] = 0;
  return route;
}

std::vector<int32_t> RecursiveHierarchicalSearch::PlaceRoute(int32_t s, int32_t t) const {
  const std::vector<int32_t>& place_of = overlay_->place_of();
  const int32_t ps = place_of[static_cast<size_t>(s)], pt = place_of[static_cast<size_t>(t)];
  if (ps == pt) return {ps};
  const int top = h_->CommonAncestorLevel(ps, pt);
  if (top < 1) return {};  // different components
  const auto& levels = h_->levels();
  // Plan among the children of the common ancestor, then among the children of the route's
  // clusters, level by level down to the places.
  std::vector<int32_t> allowed =
      children_[static_cast<size_t>(top)]
               [static_cast<size_t>(levels[static_cast<size_t>(top)][static_cast<size_t>(ps)])];
  std::vector<int32_t> route;
  for (int l = top - 1; l >= 0; --l) {
    const auto& level = levels[static_cast<size_t>(l)];
    route =
        RouteAtLevel(l, level[static_cast<size_t>(ps)], level[static_cast<size_t>(pt)], allowed);
    if (route.empty()) return overlay_->PlaceRoute(s, t);  // a cluster not strongly connected
    if (l == 0) break;
    allowed.clear();
    for (int32_t c : route) {
      const auto& kids = children_[static_cast<size_t>(l)][static_cast<size_t>(c)];
      allowed.insert(allowed.end(), kids.begin(), kids.end());
    }
  }
  return route;
}

double RecursiveHierarchicalSearch::Cost(int32_t s, int32_t t) {
  const std::vector<int32_t> route = PlaceRoute(s, t);
  const double cost = overlay_->RefineCost(s, t, route);
  if (std::isfinite(cost) || route.empty()) return cost;
  const double exact = cells_.Cost(s, t);
  if (std::isfinite(exact)) ++fallbacks_;  // a route exists that the place route missed
  return exact;
}

}  // namespace toponav::algorithms
