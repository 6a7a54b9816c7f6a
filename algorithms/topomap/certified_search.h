// The hierarchical search with a guarantee (beyond the thesis; issue 14, item 6).
//
// The thesis's RHPS (rhps.h) plans with the lower ends of the clusters' interval costs and can
// return a route far from the optimum on grid-like places (section 5.6's optimism). This search
// returns, with each route, a certified lower bound on the optimum, and refines until the
// route's cost is within `factor` (1.05 by default) of that bound, hence of the optimum d*:
//   1. RHPS's route, of true cost C >= d*.
//   2. A lower bound B <= d* (CostLowerBound: landmarks and the straight line). C <= factor * B
//      certifies C: done.
//   3. Refine: the place-level optimistic route over every place, not only inside the common
//      ancestor (PlaceOverlay::PlaceLevelCost); the better of the two routes, checked again.
//   4. Search: the exact multi-level overlay as A* with B as potential, stopped as soon as
//      f * (its least key) reaches the best route known (multilevel_overlay.h, BoundedCost),
//      with f = 1 + (factor - 1) / 5: the routes that need a search end within 1 % (at the
//      default factor), which keeps the mean gap low; the optimum at worst.
// Every answer is thus within `factor` of optimal; which step answered is counted.
#pragma once

#include <cstdint>

#include "algorithms/topomap/landmark_bounds.h"
#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/rhps.h"

namespace toponav::algorithms {

struct CertifiedCost {
  double cost = kInfiniteCost;  // true cost of a real route (+inf: no route)
  double lower_bound = 0.0;     // certified: the optimum is at least this
  int step = 0;                 // the step of the header that answered: 2, 3 or 4
};

struct CertifiedCounts {
  int64_t queries = 0;
  int64_t certified_rhps = 0;     // RHPS's route and the bound were enough (step 2)
  int64_t certified_refined = 0;  // the place-level refinement was enough (step 3)
  int64_t searched = 0;           // the bounded overlay search answered (step 4)
  int64_t search_improved = 0;    // ... with a better route than the hierarchical ones
};

class CertifiedSearch {
 public:
  // `factor` >= 1.
  CertifiedSearch(RecursiveHierarchicalSearch* rhps, PlaceOverlay* places, MultiLevelOverlay* exact,
                  const CostLowerBound* bound, double factor = 1.05);

  CertifiedCost Cost(int32_t s, int32_t t);

  double factor() const { return factor_; }
  const CertifiedCounts& counts() const { return counts_; }

 private:
  RecursiveHierarchicalSearch* rhps_;
  PlaceOverlay* places_;
  MultiLevelOverlay* exact_;
  const CostLowerBound* bound_;
  double factor_;
  double search_factor_;
  CertifiedCounts counts_;
};

}  // namespace toponav::algorithms
