#include "algorithms/topomap/slink_hierarchy.h"

#include <gtest/gtest.h>

namespace toponav::algorithms {
namespace {

// Six places on a line, gaps 1, 5, 1, 9, 1: single linkage joins the close pairs first.
std::vector<PlaceEdge> Line() {
  return {{0, 1, 1.0}, {1, 2, 5.0}, {2, 3, 1.0}, {3, 4, 9.0}, {4, 5, 1.0}, {0, 2, 6.0}};
}

TEST(SlinkHierarchyTest, MergesInSpanningTreeOrderAndCutsLevels) {
  SlinkHierarchy h(6, Line(), LevelCriterion::kThird);  // 6 -> 2 -> 1
  ASSERT_EQ(h.merges().size(), 5U);  // a spanning tree: the 6.0 edge is never used
  EXPECT_DOUBLE_EQ(h.merges()[0].distance, 1.0);
  EXPECT_DOUBLE_EQ(h.merges()[3].distance, 5.0);
  EXPECT_DOUBLE_EQ(h.merges()[4].distance, 9.0);
  ASSERT_EQ(h.num_levels(), 3);
  EXPECT_EQ(h.level_size(0), 6);
  EXPECT_EQ(h.level_size(1), 2);  // {0,1,2,3} and {4,5}
  EXPECT_EQ(h.level_size(2), 1);
  EXPECT_EQ(h.levels()[1][0], h.levels()[1][3]);
  EXPECT_NE(h.levels()[1][3], h.levels()[1][4]);
  EXPECT_EQ(h.CommonAncestorLevel(0, 1), 1);
  EXPECT_EQ(h.CommonAncestorLevel(0, 5), 2);
  EXPECT_EQ(h.CommonAncestorLevel(2, 2), 0);
  // Heights: the places at 0, then the last merge below each cut (5.0 joins {0..3}; 9.0 all).
  EXPECT_DOUBLE_EQ(h.level_height(0), 0.0);
  EXPECT_DOUBLE_EQ(h.level_height(1), h.merges()[3].distance);
  EXPECT_DOUBLE_EQ(h.level_height(2), 9.0);
}

TEST(SlinkHierarchyTest, CriteriaGiveTheThesisLevelSizes) {
  EXPECT_EQ(Varsigma(100, LevelCriterion::kFifth), 20);
  EXPECT_EQ(Varsigma(100, LevelCriterion::kThird), 33);
  EXPECT_EQ(Varsigma(100, LevelCriterion::kSqrt), 10);
  EXPECT_EQ(Varsigma(2, LevelCriterion::kFifth), 1);
}

TEST(SlinkHierarchyTest, AddingAPlaceEqualsBuildingFromScratch) {
  std::vector<PlaceEdge> all = Line();
  all.push_back({5, 6, 0.5});
  all.push_back({3, 6, 2.0});
  SlinkHierarchy scratch(7, all, LevelCriterion::kThird);
  SlinkHierarchy grown(6, Line(), LevelCriterion::kThird);
  const auto changed = grown.AddPlace({{5, 6, 0.5}, {3, 6, 2.0}});
  ASSERT_EQ(grown.num_levels(), scratch.num_levels());
  for (int l = 0; l < grown.num_levels(); ++l) EXPECT_EQ(grown.levels()[l], scratch.levels()[l]);
  // Place 6 is new at level 0; above, the clusters that took it in changed.
  ASSERT_FALSE(changed.empty());
  EXPECT_EQ(changed[0], (std::vector<int32_t>{6}));
}

TEST(SlinkHierarchyTest, DisconnectedPlacesStayApart) {
  SlinkHierarchy h(4, {{0, 1, 1.0}, {2, 3, 1.0}}, LevelCriterion::kSqrt);
  EXPECT_EQ(h.level_size(h.num_levels() - 1), 2);
  EXPECT_EQ(h.CommonAncestorLevel(0, 3), -1);
}

}  // namespace
}  // namespace toponav::algorithms
