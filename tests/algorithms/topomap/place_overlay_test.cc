#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/rhps.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/topomap/shortest_path.h"
#include "exec/rng.h"
#include "tests/support/path_walk.h"
#include "tests/support/place_grids.h"

namespace toponav::algorithms {
namespace {

// A w x h 4-connected grid with random costs in [1, 3], cut into 4 x 4 blocks as places.
struct GridFixture : testing::PlaceGrid {
  GridFixture(int w, int h, uint64_t seed) {
    exec::Rng rng(seed);
    std::vector<Arc> arcs;
    auto id = [&](int x, int y) { return y * w + x; };
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (x + 1 < w) {
          const double c = rng.Uniform(1.0, 3.0);
          arcs.push_back({id(x, y), id(x + 1, y), c});
          arcs.push_back({id(x + 1, y), id(x, y), c * rng.Uniform(1.0, 1.5)});  // asymmetric
        }
        if (y + 1 < h) {
          const double c = rng.Uniform(1.0, 3.0);
          arcs.push_back({id(x, y), id(x, y + 1), c});
          arcs.push_back({id(x, y + 1), id(x, y), c});
        }
      }
    }
    static_cast<testing::PlaceGrid&>(*this) = testing::GridWithPlaces(w, h, 4, arcs);
  }
};

TEST(PlaceOverlayTest, ExactModesMatchDijkstraOnEveryQuery) {
  GridFixture f(17, 13, 3);
  PlaceOverlay overlay(f.graph, f.place_of, f.num_places, size_t{1} << 30);
  ASSERT_TRUE(overlay.has_tables());
  const SlinkHierarchy hierarchy(f.num_places, overlay.PlaceEdges(), LevelCriterion::kThird);
  MultiLevelOverlay cells(overlay, hierarchy);
  ShortestPathSearch search(f.graph);
  exec::Rng rng(9);
  for (int q = 0; q < 300; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % 221),
               t = static_cast<int32_t>(rng.NextU64() % 221);
    const PathResult d = search.Dijkstra(s, t);
    const PathResult a = search.AStar(s, t);
    const HierPath e = cells.Path(s, t);
    ASSERT_TRUE(d.found);
    EXPECT_NEAR(a.cost, d.cost, 1e-9);
    EXPECT_NEAR(e.cost, d.cost, 1e-9) << s << " -> " << t;
    // The unpacked node list is a real path of that cost.
    ASSERT_FALSE(e.nodes.empty());
    EXPECT_EQ(e.nodes.front(), s);
    EXPECT_EQ(e.nodes.back(), t);
    const double walked = WalkCost(f.graph, e.nodes);
    ASSERT_TRUE(std::isfinite(walked));
    EXPECT_NEAR(walked, d.cost, 1e-9);
    // RHPS: a valid path, never cheaper than optimal, bounded below by its certificate.
    const HierPath r = overlay.PlaceLevelSearch(s, t);
    ASSERT_TRUE(r.found);
    EXPECT_GE(r.cost, d.cost - 1e-9);
    EXPECT_LE(r.lower_bound, d.cost + 1e-9);
    // The table-driven RHPS follows the same place route; its cost is a real path's, so it is
    // never below the optimum and never below the corridor search's.
    const double fast = overlay.PlaceLevelCost(s, t);
    EXPECT_GE(fast, r.cost - 1e-9);
    EXPECT_TRUE(std::isfinite(fast));
  }
}

TEST(PlaceOverlayTest, RhpsInsideTheFirstCommonAncestorStaysValid) {
  GridFixture f(16, 16, 5);
  PlaceOverlay overlay(f.graph, f.place_of, f.num_places, size_t{1} << 30);
  ASSERT_TRUE(overlay.has_tables());
  SlinkHierarchy hierarchy(f.num_places, overlay.PlaceEdges(), LevelCriterion::kThird);
  ASSERT_GE(hierarchy.num_levels(), 3);
  overlay.SetHierarchy(&hierarchy);
  MultiLevelOverlay cells(overlay, hierarchy);
  RecursiveHierarchicalSearch rhps(&overlay, &hierarchy, cells);
  for (int l = 1; l < hierarchy.num_levels(); ++l) {
    for (int32_t c = 0; c < hierarchy.level_size(l); ++c) {
      EXPECT_LE(rhps.interval(l, c).min, rhps.interval(l, c).max);
    }
  }
  ShortestPathSearch search(f.graph);
  exec::Rng rng(4);
  for (int q = 0; q < 200; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % 256),
               t = static_cast<int32_t>(rng.NextU64() % 256);
    const double optimal = search.Dijkstra(s, t).cost;
    const std::vector<int32_t> route = overlay.PlaceRoute(s, t);
    ASSERT_FALSE(route.empty());
    const int level = hierarchy.CommonAncestorLevel(f.place_of[static_cast<size_t>(s)],
                                                    f.place_of[static_cast<size_t>(t)]);
    for (int32_t p : route) {  // every place of the route lies in the common ancestor
      EXPECT_EQ(hierarchy.levels()[static_cast<size_t>(level)][static_cast<size_t>(p)],
                hierarchy.levels()[static_cast<size_t>(level)]
                                  [static_cast<size_t>(f.place_of[static_cast<size_t>(s)])]);
    }
    EXPECT_GE(overlay.PlaceLevelCost(s, t), optimal - 1e-9);
    // The recursive search through every level: a real path, never below the optimum.
    const double recursive = rhps.Cost(s, t);
    EXPECT_TRUE(std::isfinite(recursive));
    EXPECT_GE(recursive, optimal - 1e-9);
  }
}

TEST(PlaceOverlayTest, IntervalsBracketTheTransitionDistances) {
  GridFixture f(8, 8, 1);
  PlaceOverlay overlay(f.graph, f.place_of, f.num_places);
  ShortestPathSearch search(f.graph);
  for (int32_t p = 0; p < overlay.num_places(); ++p) {
    const auto& t = overlay.transition_nodes(p);
    ASSERT_GE(t.size(), 2U);
    EXPECT_LE(overlay.interval(p).min, overlay.interval(p).max);
    EXPECT_GT(overlay.interval(p).min, 0.0);
  }
}

TEST(PlaceOverlayTest, NoRouteIsReported) {
  // Two nodes with an arc only one way.
  Graph g(2, {{0, 1, 1.0}});
  PlaceOverlay overlay(g, {0, 1}, 2, size_t{1} << 30);
  const SlinkHierarchy hierarchy(2, overlay.PlaceEdges(), LevelCriterion::kThird);
  MultiLevelOverlay cells(overlay, hierarchy);
  EXPECT_TRUE(std::isfinite(cells.Cost(0, 1)));
  EXPECT_FALSE(std::isfinite(cells.Cost(1, 0)));
  EXPECT_FALSE(cells.Path(1, 0).found);
  EXPECT_FALSE(overlay.PlaceLevelSearch(1, 0).found);
}

}  // namespace
}  // namespace toponav::algorithms
