#include "algorithms/topomap/certified_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/topomap/landmark_bounds.h"
#include "algorithms/topomap/shortest_path.h"
#include "exec/rng.h"
#include "tests/support/place_grids.h"

namespace toponav::algorithms {
namespace {

// A w x h grid with random costs in [1, 4) (some one-way arcs when not symmetric), cut into
// 4 x 4 places: the interval optimism of RHPS is often far off on it.
testing::PlaceGrid RandomGrid(int w, int h, uint64_t seed, bool symmetric) {
  exec::Rng rng(seed);
  std::vector<Arc> arcs;
  auto id = [&](int x, int y) { return y * w + x; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (nx >= w || ny >= h) continue;
        const double forward = rng.Uniform(1.0, 4.0);
        arcs.push_back({id(x, y), id(nx, ny), forward});
        if (symmetric || rng.Uniform(0.0, 1.0) > 0.15)
          arcs.push_back({id(nx, ny), id(x, y), symmetric ? forward : rng.Uniform(1.0, 4.0)});
      }
    }
  }
  return testing::GridWithPlaces(w, h, 4, arcs);
}

class LandmarkBoundsTest : public ::testing::TestWithParam<bool> {};

// The bound never exceeds the optimum, says something on most pairs, and is the exact distance
// from a landmark (which fails if the forward and backward tables were swapped on a digraph).
TEST_P(LandmarkBoundsTest, BoundsAreCertifiedAndTightAtLandmarks) {
  const testing::PlaceGrid g = RandomGrid(20, 18, 3, GetParam());
  const LandmarkBounds landmarks(g.graph, 8);
  ASSERT_EQ(landmarks.count(), 8);
  EXPECT_EQ(landmarks.symmetric(), GetParam());
  ShortestPathSearch search(g.graph);
  exec::Rng rng(5);
  const auto n = static_cast<uint64_t>(g.graph.num_nodes());
  int informative = 0, routed = 0;
  for (int q = 0; q < 400; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % n),
               t = static_cast<int32_t>(rng.NextU64() % n);
    const PathResult d = search.Dijkstra(s, t);
    if (!d.found) continue;
    ++routed;
    const double b = landmarks.LowerBound(s, t);
    ASSERT_LE(b, d.cost) << s << " -> " << t;
    if (b > 0.5 * d.cost) ++informative;
  }
  EXPECT_GT(informative, routed / 2);
  const int32_t l = landmarks.landmarks()[1];
  for (int32_t t : {0, 57, 200, 359}) {
    const PathResult from = search.Dijkstra(l, t);
    ASSERT_TRUE(from.found);
    EXPECT_NEAR(landmarks.LowerBound(l, t), from.cost, 1e-5 * from.cost);
    const PathResult to = search.Dijkstra(t, l);
    ASSERT_TRUE(to.found);
    EXPECT_NEAR(landmarks.LowerBound(t, l), to.cost, 1e-5 * to.cost);
  }
}

INSTANTIATE_TEST_SUITE_P(Symmetric, LandmarkBoundsTest, ::testing::Bool());

struct Hierarchy {
  explicit Hierarchy(const testing::PlaceGrid& g, bool tables)
      : places(g.graph, g.place_of, g.num_places, tables ? size_t{1} << 30 : 0),
        hierarchy(g.num_places, places.PlaceEdges(), LevelCriterion::kThird),
        cells((places.SetHierarchy(&hierarchy), places), hierarchy, 1),
        rhps(&places, &hierarchy, cells),
        landmarks(g.graph, 8),
        bound(g.graph, &landmarks) {}
  PlaceOverlay places;
  SlinkHierarchy hierarchy;
  MultiLevelOverlay cells;
  RecursiveHierarchicalSearch rhps;
  LandmarkBounds landmarks;
  CostLowerBound bound;
};

class CertifiedSearchTest : public ::testing::TestWithParam<bool> {};

// The overlay's A* with the bound as potential and no upper bound is still exact.
TEST_P(CertifiedSearchTest, BoundedOverlaySearchWithFactorOneIsExact) {
  const testing::PlaceGrid g = RandomGrid(24, 20, 9, /*symmetric=*/false);
  Hierarchy h(g, GetParam());
  ShortestPathSearch search(g.graph);
  exec::Rng rng(2);
  for (int q = 0; q < 300; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % 480),
               t = static_cast<int32_t>(rng.NextU64() % 480);
    const PathResult d = search.Dijkstra(s, t);
    const MultiLevelOverlay::Bounded b = h.cells.BoundedCost(s, t, h.bound, kInfiniteCost, 1.0);
    if (!d.found) {
      EXPECT_FALSE(std::isfinite(b.cost));
      continue;
    }
    ASSERT_NEAR(b.cost, d.cost, 1e-6 * d.cost) << s << " -> " << t;
    EXPECT_LE(b.lower_bound, d.cost + 1e-6 * d.cost);
  }
}

// Every answer is a real route's cost within the factor of the optimum, with a lower bound
// that holds; RHPS alone is beyond the factor on some of these queries, and factor 1 is exact.
TEST_P(CertifiedSearchTest, EveryRouteIsWithinTheFactor) {
  const testing::PlaceGrid g = RandomGrid(28, 24, 4, /*symmetric=*/true);
  Hierarchy h(g, GetParam());
  CertifiedSearch certified(&h.rhps, &h.places, &h.cells, &h.bound, 1.05);
  CertifiedSearch exact(&h.rhps, &h.places, &h.cells, &h.bound, 1.0);
  ShortestPathSearch search(g.graph);
  exec::Rng rng(8);
  int rhps_beyond = 0;
  const auto n = static_cast<uint64_t>(g.graph.num_nodes());
  for (int q = 0; q < 300; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % n),
               t = static_cast<int32_t>(rng.NextU64() % n);
    const PathResult d = search.Dijkstra(s, t);
    ASSERT_TRUE(d.found);
    if (h.rhps.Cost(s, t) > 1.05 * d.cost) ++rhps_beyond;
    const CertifiedCost c = certified.Cost(s, t);
    ASSERT_GE(c.cost, d.cost - 1e-9 * d.cost) << s << " -> " << t;
    ASSERT_LE(c.cost, 1.05 * d.cost + 1e-9) << s << " -> " << t;
    ASSERT_LE(c.lower_bound, d.cost + 1e-6 * d.cost) << s << " -> " << t;
    ASSERT_LE(c.cost, 1.05 * c.lower_bound + 1e-9) << s << " -> " << t;
    EXPECT_NEAR(exact.Cost(s, t).cost, d.cost, 1e-6 * d.cost) << s << " -> " << t;
  }
  EXPECT_GT(rhps_beyond, 10);
  const CertifiedCounts& k = certified.counts();
  EXPECT_EQ(k.queries, 300);
  EXPECT_EQ(k.certified_rhps + k.certified_refined + k.searched, k.queries);
  EXPECT_GT(k.certified_rhps, 0);
  EXPECT_GT(k.searched, 0);
  EXPECT_GT(k.search_improved, 0);
}

INSTANTIATE_TEST_SUITE_P(Tables, CertifiedSearchTest, ::testing::Bool());

}  // namespace
}  // namespace toponav::algorithms
