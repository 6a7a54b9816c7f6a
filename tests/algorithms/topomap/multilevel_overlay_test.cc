#include "algorithms/topomap/multilevel_overlay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/topomap/rhps.h"
#include "algorithms/topomap/shortest_path.h"
#include "exec/rng.h"
#include "tests/support/path_walk.h"
#include "tests/support/place_grids.h"

namespace toponav::algorithms {
namespace {

// A w x h grid with random asymmetric costs and some one-way streets, cut into 3 x 3 places.
struct OneWayGrid : testing::PlaceGrid {
  OneWayGrid(int w, int h, uint64_t seed, bool integer_costs = false, bool symmetric = false) {
    exec::Rng rng(seed);
    std::vector<Arc> arcs;
    auto id = [&](int x, int y) { return y * w + x; };
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
          if (nx >= w || ny >= h) continue;
          const bool one_way = !symmetric && rng.Uniform(0.0, 1.0) < 0.15;
          auto cost = [&] {
            const double c = rng.Uniform(1.0, 4.0);
            return integer_costs ? std::round(c * 1000.0) : c;
          };
          const double forward = cost();
          arcs.push_back({id(x, y), id(nx, ny), forward});
          if (!one_way) arcs.push_back({id(nx, ny), id(x, y), symmetric ? forward : cost()});
        }
      }
    }
    static_cast<testing::PlaceGrid&>(*this) = testing::GridWithPlaces(w, h, 3, arcs);
  }
};

class MultiLevelOverlayTest : public ::testing::TestWithParam<bool> {};

// Exact on every query, with the place tables (GetParam) and without, one-way arcs included;
// the unpacked path is a real path of that cost.
TEST_P(MultiLevelOverlayTest, CostAndPathAreOptimal) {
  OneWayGrid f(24, 21, 7);
  PlaceOverlay places(f.graph, f.place_of, f.num_places, GetParam() ? size_t{1} << 30 : 0);
  ASSERT_EQ(places.has_tables(), GetParam());
  const SlinkHierarchy hierarchy(f.num_places, places.PlaceEdges(), LevelCriterion::kThird);
  ASSERT_GE(hierarchy.num_levels(), 4);
  MultiLevelOverlay overlay(places, hierarchy, 2);
  ShortestPathSearch search(f.graph);
  exec::Rng rng(11);
  int routed = 0;
  for (int q = 0; q < 400; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % 504),
               t = static_cast<int32_t>(rng.NextU64() % 504);
    const PathResult d = search.Dijkstra(s, t);
    const double cost = overlay.Cost(s, t);
    if (!d.found) {
      EXPECT_FALSE(std::isfinite(cost)) << s << " -> " << t;
      continue;
    }
    ++routed;
    ASSERT_NEAR(cost, d.cost, 1e-9) << s << " -> " << t;
    const HierPath p = overlay.Path(s, t);
    ASSERT_TRUE(p.found);
    ASSERT_FALSE(p.nodes.empty());
    EXPECT_EQ(p.nodes.front(), s);
    EXPECT_EQ(p.nodes.back(), t);
    EXPECT_NEAR(WalkCost(f.graph, p.nodes), d.cost, 1e-9) << s << " -> " << t;
  }
  EXPECT_GT(routed, 300);
}

INSTANTIATE_TEST_SUITE_P(Tables, MultiLevelOverlayTest, ::testing::Bool());

// Integer costs (as in DIMACS files) put the border tables in single precision; the answers
// stay exact, and the tables take half the memory of double ones.
TEST(MultiLevelOverlayCells, SinglePrecisionTablesStayExact) {
  OneWayGrid ints(24, 21, 7, true), reals(24, 21, 7, false);
  PlaceOverlay places(ints.graph, ints.place_of, ints.num_places, size_t{1} << 30);
  PlaceOverlay doubles(reals.graph, reals.place_of, reals.num_places, size_t{1} << 30);
  ASSERT_TRUE(places.has_tables());
  EXPECT_LT(places.memory_bytes(), doubles.memory_bytes());
  const SlinkHierarchy hierarchy(ints.num_places, places.PlaceEdges(), LevelCriterion::kThird);
  MultiLevelOverlay overlay(places, hierarchy);
  ShortestPathSearch search(ints.graph);
  exec::Rng rng(5);
  for (int q = 0; q < 300; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % 504),
               t = static_cast<int32_t>(rng.NextU64() % 504);
    const PathResult d = search.Dijkstra(s, t);
    if (d.found) {
      EXPECT_EQ(overlay.Cost(s, t), d.cost) << s << " -> " << t;
    } else {
      EXPECT_FALSE(std::isfinite(overlay.Cost(s, t)));
    }
  }
}

// A cell's clique entry is the shortest path that stays inside the cell (checked against a
// ground Dijkstra restricted to the cell's places), and its interval brackets them.
TEST(MultiLevelOverlayCells, CliquesAreShortestPathsInsideTheCell) {
  OneWayGrid f(18, 18, 3);
  PlaceOverlay places(f.graph, f.place_of, f.num_places);
  const SlinkHierarchy hierarchy(f.num_places, places.PlaceEdges(), LevelCriterion::kThird);
  const MultiLevelOverlay overlay(places, hierarchy);
  ShortestPathSearch search(f.graph);
  int checked = 0;
  for (int l = 2; l <= overlay.num_levels(); ++l) {
    const auto& cell_of_place = hierarchy.levels()[static_cast<size_t>(l - 1)];
    for (int32_t c = 0; c < overlay.num_cells(l); ++c) {
      std::vector<uint8_t> allowed(static_cast<size_t>(f.num_places), 0);
      for (int32_t p = 0; p < f.num_places; ++p)
        allowed[static_cast<size_t>(p)] = cell_of_place[p] == c;
      const std::vector<int32_t> b = overlay.TransitionNodes(l, c);
      const PlaceInterval iv = overlay.Interval(l, c);
      for (int32_t a : b) {
        const std::vector<double>& d = search.DistancesFrom(a, SearchFilter{&f.place_of, &allowed});
        for (int32_t z : b) {
          if (z == a || !std::isfinite(d[static_cast<size_t>(z)])) continue;
          EXPECT_GE(d[static_cast<size_t>(z)], iv.min - 1e-9);
          EXPECT_LE(d[static_cast<size_t>(z)], iv.max + 1e-9);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 50);
}

// RHPS refines the same place route with or without the place tables, to the same cost.
TEST(MultiLevelOverlayCells, RhpsRefinementIsTheSameWithoutTables) {
  OneWayGrid f(20, 20, 5);
  PlaceOverlay with(f.graph, f.place_of, f.num_places, size_t{1} << 30);
  PlaceOverlay without(f.graph, f.place_of, f.num_places, 16);  // too small a budget
  ASSERT_TRUE(with.has_tables());
  ASSERT_FALSE(without.has_tables());
  const SlinkHierarchy hierarchy(f.num_places, with.PlaceEdges(), LevelCriterion::kThird);
  with.SetHierarchy(&hierarchy);
  without.SetHierarchy(&hierarchy);
  exec::Rng rng(2);
  for (int q = 0; q < 200; ++q) {
    const auto s = static_cast<int32_t>(rng.NextU64() % 400),
               t = static_cast<int32_t>(rng.NextU64() % 400);
    const double a = with.PlaceLevelCost(s, t), b = without.PlaceLevelCost(s, t);
    if (std::isfinite(a) || std::isfinite(b)) {
      EXPECT_NEAR(a, b, 1e-9) << s << " -> " << t;
    }
  }
}

}  // namespace
}  // namespace toponav::algorithms

namespace toponav::algorithms {
namespace {

// Adding places one at a time (section 5.5) gives the same map as building it with every
// place: the same cliques and intervals at every level, the same optimal costs; and an update
// re-customizes fewer cells than there are.
TEST(MultiLevelOverlayCells, AddingPlacesEqualsBuildingFromScratch) {
  // Asymmetric costs with one-way arcs, and symmetric ones (where the reversed searches are
  // skipped), each without and with the border tables.
  for (int variant = 0; variant < 4; ++variant) {
    const bool tables = variant % 2 == 1;
    OneWayGrid f(21, 21, 13, false, variant >= 2);
    const int32_t first = f.num_places - 4;
    {
      const size_t bytes = tables ? size_t{1} << 30 : 0;
      PlaceOverlay full(f.graph, f.place_of, f.num_places, bytes);
      const SlinkHierarchy full_h(f.num_places, full.PlaceEdges(), LevelCriterion::kThird);
      MultiLevelOverlay full_cells(full, full_h);

      PlaceOverlay grown(f.graph, f.place_of, f.num_places, bytes, first);
      SlinkHierarchy grown_h(first, grown.PlaceEdges(), LevelCriterion::kThird);
      grown.SetHierarchy(&grown_h);
      MultiLevelOverlay grown_cells(grown, grown_h);
      RecursiveHierarchicalSearch rhps(&grown, &grown_h, grown_cells);
      int64_t cells_total = 0, recustomized = 0;
      while (grown.num_active() < f.num_places) {
        const std::vector<PlaceEdge> edges = grown.AddPlace();
        grown_cells.Update(grown_h.AddPlace(edges));
        rhps.Rebuild();
        recustomized += grown_cells.last_customized();
        for (int l = 2; l <= grown_cells.num_levels(); ++l) cells_total += grown_cells.num_cells(l);
      }
      EXPECT_LT(recustomized, cells_total);
      ASSERT_EQ(grown_h.num_levels(), full_h.num_levels());
      for (int32_t p = 0; p < f.num_places; ++p) {
        ASSERT_EQ(grown.transition_nodes(p), full.transition_nodes(p)) << "place " << p;
        const auto& a = grown.clique(p);
        const auto& b = full.clique(p);
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) EXPECT_DOUBLE_EQ(a[i], b[i]) << "place " << p;
        if (tables) {
          for (int32_t v : grown.members(p)) {
            for (size_t i = 0; i < grown.transition_nodes(p).size(); ++i) {
              EXPECT_DOUBLE_EQ(grown.to_border(v, i), full.to_border(v, i));
              EXPECT_DOUBLE_EQ(grown.from_border(v, i), full.from_border(v, i));
            }
          }
        }
      }
      for (int l = 1; l <= full_cells.num_levels(); ++l) {
        for (int32_t c = 0; c < full_cells.num_cells(l); ++c) {
          EXPECT_DOUBLE_EQ(grown_cells.Interval(l, c).min, full_cells.Interval(l, c).min);
          EXPECT_DOUBLE_EQ(grown_cells.Interval(l, c).max, full_cells.Interval(l, c).max);
        }
      }
      exec::Rng rng(3);
      ShortestPathSearch oracle(f.graph);
      for (int q = 0; q < 200; ++q) {
        const auto s = static_cast<int32_t>(rng.NextU64() % 441),
                   t = static_cast<int32_t>(rng.NextU64() % 441);
        const double want = full_cells.Cost(s, t);
        const PathResult d = oracle.Dijkstra(s, t);
        EXPECT_EQ(std::isfinite(want), d.found);
        if (std::isfinite(want)) {
          EXPECT_NEAR(want, d.cost, 1e-9);
          EXPECT_NEAR(grown_cells.Cost(s, t), want, 1e-9) << s << " -> " << t;
          EXPECT_GE(rhps.Cost(s, t), want - 1e-9);
        } else {
          EXPECT_FALSE(std::isfinite(grown_cells.Cost(s, t)));
        }
      }
    }
  }
}

}  // namespace
}  // namespace toponav::algorithms

namespace toponav::algorithms {
namespace {

// A random directed graph with zero-cost arcs, one-way arcs and places that are not connected
// inside (arbitrary squares of the plane): the exact mode still returns Dijkstra's cost for
// every pair, with and without the border tables.
TEST(MultiLevelOverlayCells, ExactOnRandomDigraphsWithDisconnectedPlaces) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    exec::Rng rng(seed);
    const int32_t n = 400;
    std::vector<double> x(n), y(n);
    for (int32_t i = 0; i < n; ++i) {
      x[static_cast<size_t>(i)] = rng.Uniform(0.0, 40.0);
      y[static_cast<size_t>(i)] = rng.Uniform(0.0, 40.0);
    }
    std::vector<Arc> arcs;
    for (int32_t i = 0; i < n; ++i) {
      for (int32_t j = 0; j < n; ++j) {
        const double dx = x[static_cast<size_t>(i)] - x[static_cast<size_t>(j)],
                     dy = y[static_cast<size_t>(i)] - y[static_cast<size_t>(j)];
        if (i == j || dx * dx + dy * dy > 9.0 || rng.Uniform(0.0, 1.0) < 0.4) continue;
        arcs.push_back({i, j, std::floor(rng.Uniform(0.0, 5.0))});  // costs 0..4
      }
    }
    Graph g(n, arcs);
    std::vector<int32_t> place_of(static_cast<size_t>(n));
    for (int32_t i = 0; i < n; ++i) {
      place_of[static_cast<size_t>(i)] =
          static_cast<int32_t>(x[static_cast<size_t>(i)] / 10.0) * 4 +
          static_cast<int32_t>(y[static_cast<size_t>(i)] / 10.0);
    }
    for (size_t bytes : {size_t{0}, size_t{1} << 30}) {
      PlaceOverlay places(g, place_of, 16, bytes);
      const SlinkHierarchy hierarchy(16, places.PlaceEdges(), LevelCriterion::kThird);
      MultiLevelOverlay overlay(places, hierarchy);
      ShortestPathSearch search(g);
      for (int q = 0; q < 300; ++q) {
        const auto s = static_cast<int32_t>(rng.NextU64() % n),
                   t = static_cast<int32_t>(rng.NextU64() % n);
        const PathResult d = search.Dijkstra(s, t);
        const double cost = overlay.Cost(s, t);
        ASSERT_EQ(std::isfinite(cost), d.found) << "seed " << seed << ": " << s << " -> " << t;
        if (d.found) {
          ASSERT_EQ(cost, d.cost) << "seed " << seed << ": " << s << " -> " << t;
          EXPECT_EQ(WalkCost(g, overlay.Path(s, t).nodes), d.cost);
        }
      }
    }
  }
}

}  // namespace
}  // namespace toponav::algorithms
