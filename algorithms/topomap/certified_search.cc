#include "algorithms/topomap/certified_search.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

CertifiedSearch::CertifiedSearch(RecursiveHierarchicalSearch* rhps, PlaceOverlay* places,
                                 MultiLevelOverlay* exact, const CostLowerBound* bound,
                                 double factor)
    : rhps_(rhps),
      places_(places),
      exact_(exact),
      bound_(bound),
      factor_(std::max(1.0, factor)),
      search_factor_(1.0 + (factor_ - 1.0) / 5.0) {}

CertifiedCost CertifiedSearch::Cost(int32_t s, int32_t t) {
  ++counts_.queries;
  const double bound = s == t ? 0.0 : (*bound_)(s, t);
  double best = rhps_->Cost(s, t);
  if (best <= factor_ * bound || best == 0.0) {
    ++counts_.certified_rhps;
    return {best, std::min(best, bound), 2};
  }
  if (std::isfinite(best)) {
    best = std::min(best, places_->PlaceLevelCost(s, t));
    if (best <= factor_ * bound) {
      ++counts_.certified_refined;
      return {best, bound, 3};
    }
  }
  ++counts_.searched;
  const MultiLevelOverlay::Bounded searched =
      exact_->BoundedCost(s, t, *bound_, best, search_factor_);
  if (searched.cost < best) ++counts_.search_improved;
  return {searched.cost, std::max(bound, searched.lower_bound), 4};
}

}  // namespace toponav::algorithms
