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
  EXPECT_GE(h.optimistic_gap_mean, 0.0);  // never below the optimum
  EXPECT_LE(h.optimistic_within_1pct, h.pairs);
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
