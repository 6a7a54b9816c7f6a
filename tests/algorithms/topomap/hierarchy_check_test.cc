// The hierarchy's routes on a learned map against a flat Dijkstra (hierarchy_check.h).
#include "algorithms/topomap/hierarchy_check.h"

#include <gtest/gtest.h>

namespace toponav::algorithms {
namespace {

// Two rooms of three nodes on a line, joined by one door edge; a detour inside room 1 makes the
// optimistic search (the lower end of each place's interval) able to be wrong, never the exact.
TopoMap TwoRooms() {
  TopoMap m;
  for (int i = 0; i < 6; ++i) {
    TopoNode n;
    n.pose = {static_cast<double>(i), 0.0, 0.0};
    n.place = i < 3 ? 0 : 1;
    m.nodes.push_back(n);
  }
  for (uint32_t i = 0; i + 1 < 6; ++i) m.edges.push_back({i, i + 1, {}, 1.0});
  m.edges.push_back({3, 5, {}, 5.0});  // a long way round inside room 1
  m.places = {{1.0, 0.0, 3, 0}, {4.0, 0.0, 3, 1}};
  return m;
}

TEST(HierarchyCheck, TheExactSearchMatchesDijkstraOnEveryPair) {
  const HierarchyCheck h = CheckHierarchyRoutes(TwoRooms(), LevelCriterion::kThird);
  ASSERT_TRUE(h.ran);
  EXPECT_EQ(h.pairs, 30);  // 6 x 5 ordered pairs, all connected
  EXPECT_GE(h.levels, 1);
  EXPECT_NEAR(h.exact_gap_max, 0.0, 1e-12);
  // Two places: the place-level route is forced, so the optimistic search is exact here too.
  EXPECT_NEAR(h.optimistic_gap_max, 0.0, 1e-12);
  EXPECT_EQ(h.optimistic_within_1pct, h.pairs);
}

// Place B's doors to A and D are 1 apart, its door to C 20 from them: B's interval is [1, 21],
// so the optimistic search (the lower end) goes A -> B -> C for 3 where that way costs 22 and the
// door A - C costs 10. The exact search is still exact.
TEST(HierarchyCheck, TheOptimisticSearchIsWrongWhereAPlacesIntervalIsWide) {
  TopoMap m;
  const std::vector<std::pair<double, int32_t>> nodes = {{0.0, 0},  {1.0, 1}, {2.0, 1}, {21.0, 1},
                                                         {22.0, 2}, {3.0, 3}};  // a0 b0 b1 b2 c0 d0
  for (const auto& [x, place] : nodes) {
    TopoNode n;
    n.pose = {x, 0.0, 0.0};
    n.place = place;
    m.nodes.push_back(n);
  }
  m.edges = {{0, 1, {}, 1.0}, {1, 2, {}, 1.0},  {1, 3, {}, 20.0},
             {3, 4, {}, 1.0}, {0, 4, {}, 10.0}, {2, 5, {}, 1.0}};
  m.places = {{0.0, 0.0, 1, 0}, {8.0, 0.0, 3, 1}, {22.0, 0.0, 1, 2}, {3.0, 0.0, 1, 3}};
  const HierarchyCheck h = CheckHierarchyRoutes(m, LevelCriterion::kThird);
  ASSERT_TRUE(h.ran);
  EXPECT_EQ(h.pairs, 30);
  EXPECT_NEAR(h.exact_gap_max, 0.0, 1e-12);
  EXPECT_GT(h.optimistic_gap_max, 0.5);
  EXPECT_LT(h.optimistic_within_1pct, h.pairs);
}

TEST(HierarchyCheck, ANodeWithoutAPlaceIsNotChecked) {
  TopoMap m = TwoRooms();
  m.nodes[2].place = -1;
  EXPECT_FALSE(CheckHierarchyRoutes(m, LevelCriterion::kThird).ran);
  m.nodes[2].place = 7;  // out of range: bad input, never a crash
  EXPECT_FALSE(CheckHierarchyRoutes(m, LevelCriterion::kThird).ran);
}

TEST(HierarchyCheck, PairsStopAtMaxNodes) {
  EXPECT_EQ(CheckHierarchyRoutes(TwoRooms(), LevelCriterion::kThird, 3).pairs, 6);
}

}  // namespace
}  // namespace toponav::algorithms
