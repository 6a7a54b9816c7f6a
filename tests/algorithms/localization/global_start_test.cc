#include "algorithms/localization/global_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace toponav::algorithms {
namespace {

struct Segment {
  double x0, y0, x1, y1;
};

// A 360 degree scan (0.5 degree steps, up to 5.6 m) from `pose` against the walls, in the
// robot's frame.
void Scan(const std::vector<Segment>& walls, const Pose2d& pose, std::vector<double>* xs,
          std::vector<double>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = pose.yaw_rad + i * M_PI / 360.0;
    const double dx = std::cos(a), dy = std::sin(a);
    double best = 5.6;
    for (const Segment& w : walls) {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double t = ((w.x0 - pose.x_m) * ey - (w.y0 - pose.y_m) * ex) / den;
      const double u = ((w.x0 - pose.x_m) * dy - (w.y0 - pose.y_m) * dx) / den;
      if (t > 0.02 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    if (best >= 5.6) continue;
    const double local = i * M_PI / 360.0;
    xs->push_back(best * std::cos(local));
    ys->push_back(best * std::sin(local));
  }
}

std::vector<Segment> Box(double x0, double y0, double x1, double y1) {
  return {{x0, y0, x1, y0}, {x1, y0, x1, y1}, {x1, y1, x0, y1}, {x0, y1, x0, y0}};
}

ReferenceMap MapOf(const std::vector<Segment>& walls, const std::vector<Pose2d>& poses) {
  ReferenceMap map;
  for (const Pose2d& p : poses) {
    ReferenceNode n;
    n.pose = p;
    Scan(walls, p, &n.xs, &n.ys);
    map.push_back(std::move(n));
  }
  return map;
}

// An L-shaped room with a pillar: no symmetry, so the laser alone finds the start, from any
// heading, between nodes.
TEST(GlobalStart, TheLaserAloneFindsTheStartInARoomWithoutSymmetry) {
  std::vector<Segment> walls = {{0, 0, 6, 0}, {6, 0, 6, 3}, {6, 3, 3, 3},
                                {3, 3, 3, 5}, {3, 5, 0, 5}, {0, 5, 0, 0}};
  for (const Segment& s : Box(4.0, 1.0, 4.4, 1.4)) walls.push_back(s);
  const ReferenceMap map =
      MapOf(walls, {{1, 1, 0}, {2.5, 1.2, 0.3}, {5, 2.2, 1.0}, {1.5, 3.5, -1}});
  const Pose2d truth{2.9, 1.6, 2.4};
  std::vector<double> xs, ys;
  Scan(walls, truth, &xs, &ys);
  GlobalStart start(&map);
  ASSERT_TRUE(start.Begin(xs, ys, nullptr, nullptr));
  const GlobalStartResult& r = start.Run();
  ASSERT_EQ(r.state, GlobalStartState::kLocated) << ToString(r.state);
  EXPECT_EQ(r.candidates, 4);
  EXPECT_EQ(r.tried, 4);
  EXPECT_NEAR(r.pose.x_m, truth.x_m, 0.05);
  EXPECT_NEAR(r.pose.y_m, truth.y_m, 0.05);
  EXPECT_NEAR(std::remainder(r.pose.yaw_rad - truth.yaw_rad, 2 * M_PI), 0.0, 0.03);
  EXPECT_LT(r.runner_up_score, 0.9 * r.best_score);
}

// A plain rectangle looks the same from (x, y, yaw) and (-x, -y, yaw + pi): the laser alone
// cannot tell them apart and the start is rejected as ambiguous, naming both poses; the camera
// (each end painted differently) settles it.
TEST(GlobalStart, ASymmetricRoomIsAmbiguousUntilTheCameraTellsTheEndsApart) {
  const std::vector<Segment> walls = Box(-3, -2, 3, 2);
  ReferenceMap map = MapOf(walls, {{-1.5, 0, 0}, {1.5, 0, 0}});
  const Pose2d truth{1.2, 0.4, 0.2};
  std::vector<double> xs, ys;
  Scan(walls, truth, &xs, &ys);
  GlobalStart laser_only(&map);
  ASSERT_TRUE(laser_only.Begin(xs, ys, nullptr, nullptr));
  const GlobalStartResult& a = laser_only.Run();
  ASSERT_EQ(a.state, GlobalStartState::kAmbiguous);
  const bool truth_first = std::hypot(a.pose.x_m - truth.x_m, a.pose.y_m - truth.y_m) < 0.1;
  const Pose2d& other = truth_first ? a.runner_up : a.pose;
  EXPECT_NEAR(other.x_m, -truth.x_m, 0.1);
  EXPECT_NEAR(other.y_m, -truth.y_m, 0.1);

  // Appearance: node 1's end is the one the robot sees.
  map[0].descriptor.fill(0.0);
  map[1].descriptor.fill(0.0);
  map[0].descriptor[1] = 1.0;
  map[1].descriptor[2] = 1.0;
  AppearanceDescriptor seen{};
  seen[2] = 0.9;
  seen[1] = 0.1;
  const Dfc dfc{};
  GlobalStartParams one;  // the ratio test alone (no floor of candidates)
  one.min_candidates = 1;
  GlobalStart with_camera(&map, one);
  ASSERT_TRUE(with_camera.Begin(xs, ys, &dfc, &seen));
  const GlobalStartResult& c = with_camera.Run();
  ASSERT_EQ(c.state, GlobalStartState::kLocated)
      << ToString(c.state) << " " << c.pose.x_m << "," << c.pose.y_m << " vs " << c.runner_up.x_m
      << "," << c.runner_up.y_m << " " << c.best_score << " " << c.runner_up_score << " seeds "
      << c.seeds;
  EXPECT_EQ(c.candidates, 1);
  EXPECT_EQ(c.best_node, 1);
  EXPECT_NEAR(c.pose.x_m, truth.x_m, 0.05);
  EXPECT_NEAR(c.pose.y_m, truth.y_m, 0.05);
  EXPECT_GT(c.interpolation_x_m, 0.0);

  // With the default floor of candidates both nodes are tried, and the mirror image is back.
  GlobalStart floor(&map);
  ASSERT_TRUE(floor.Begin(xs, ys, &dfc, &seen));
  EXPECT_EQ(floor.Run().candidates, 2);
  EXPECT_EQ(floor.result().state, GlobalStartState::kAmbiguous);
}

// Two identical L-shaped rooms 100 m apart: the start in one is truly ambiguous. The camera
// ranks the other room's 13 nodes first (look-alike rooms, or one paint everywhere, can mislead
// it). With the camera choosing the candidates (its ratio test, at least the 12 most alike: the old
// default) the true room is never tried and the start is located in the wrong room; with every node
// tried (the default) both rooms fit and the start is refused.
TEST(GlobalStart, AStartWhoseTruePlaceTheCameraRanksLastIsNotLocatedElsewhere) {
  std::vector<Segment> room = {{0, 0, 6, 0}, {6, 0, 6, 3}, {6, 3, 3, 3},
                               {3, 3, 3, 5}, {3, 5, 0, 5}, {0, 5, 0, 0}};
  for (const Segment& s : Box(4.0, 1.0, 4.4, 1.4)) room.push_back(s);
  std::vector<Segment> walls = room;
  for (Segment s : room) {
    s.x0 += 100.0;
    s.x1 += 100.0;
    walls.push_back(s);
  }
  std::vector<Pose2d> poses;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{1, 1},
                                                                   {2, 1},
                                                                   {3, 1},
                                                                   {5, 0.5},
                                                                   {5, 2.2},
                                                                   {1, 2},
                                                                   {2, 2},
                                                                   {3, 2},
                                                                   {1, 3.5},
                                                                   {2, 3.5},
                                                                   {1, 4.5},
                                                                   {2, 4.5},
                                                                   {5.5, 2.5}}) {
    poses.push_back({100.0 + x, y, 0.0});  // the other room's
  }
  poses.push_back({1, 1, 0});  // the true room's
  poses.push_back({2.5, 1.2, 0.3});
  ReferenceMap map = MapOf(walls, poses);
  for (size_t i = 0; i < map.size(); ++i) {
    map[i].descriptor.fill(0.0);
    map[i].descriptor[i < 13 ? 2 : 1] = 1.0;
  }
  AppearanceDescriptor seen{};
  seen[2] = 0.9;
  seen[1] = 0.1;
  const Dfc dfc{};
  const Pose2d truth{2.9, 1.6, 2.4};
  std::vector<double> xs, ys;
  Scan(walls, truth, &xs, &ys);

  GlobalStartParams camera_picks;
  camera_picks.min_candidates = 12;
  camera_picks.max_candidates = 32;
  GlobalStart old_rule(&map, camera_picks);
  ASSERT_TRUE(old_rule.Begin(xs, ys, &dfc, &seen));
  const GlobalStartResult& wrong = old_rule.Run();
  EXPECT_EQ(wrong.candidates, 13);  // the ratio test keeps the other room's nodes only
  ASSERT_EQ(wrong.state, GlobalStartState::kLocated) << ToString(wrong.state);
  EXPECT_NEAR(wrong.pose.x_m, truth.x_m + 100.0, 0.1);  // the wrong room

  GlobalStart start(&map);
  ASSERT_TRUE(start.Begin(xs, ys, &dfc, &seen));
  const GlobalStartResult& r = start.Run();
  EXPECT_EQ(r.candidates, static_cast<int>(map.size()));
  ASSERT_EQ(r.state, GlobalStartState::kAmbiguous) << ToString(r.state);
  const double near_x =
      std::min(std::abs(r.pose.x_m - truth.x_m), std::abs(r.runner_up.x_m - truth.x_m));
  EXPECT_LT(near_x, 0.1);  // one of the two named poses is the truth
  EXPECT_NEAR(std::abs(r.pose.x_m - r.runner_up.x_m), 100.0, 0.2);
}

// The seeds cover the free space the nodes saw, not only their surroundings: in the L-shaped
// room the robot stands 3.7 m from the only node, beyond the pillar. Seeds near the node alone
// (seed_reach_m 1.5, as far as the five seeds 1.5 m about each node used to reach) do not bring
// the match there; the default grid does.
TEST(GlobalStart, SeedsReachAStartMetresFromItsNode) {
  std::vector<Segment> walls = {{0, 0, 6, 0}, {6, 0, 6, 3}, {6, 3, 3, 3},
                                {3, 3, 3, 5}, {3, 5, 0, 5}, {0, 5, 0, 0}};
  for (const Segment& s : Box(4.0, 1.0, 4.4, 1.4)) walls.push_back(s);
  const Pose2d truth{4.5, 2.3, 2.0};
  const ReferenceMap map = MapOf(walls, {{1, 1, 0}});
  std::vector<double> xs, ys;
  Scan(walls, truth, &xs, &ys);
  const auto off_m = [&](const GlobalStartResult& r) {
    return std::hypot(r.pose.x_m - truth.x_m, r.pose.y_m - truth.y_m);
  };

  GlobalStartParams near_node;
  near_node.seed_reach_m = 1.5;
  GlobalStart few(&map, near_node);
  ASSERT_TRUE(few.Begin(xs, ys, nullptr, nullptr));
  const GlobalStartResult& a = few.Run();
  EXPECT_TRUE(a.state != GlobalStartState::kLocated || off_m(a) > 0.3) << ToString(a.state);

  GlobalStart start(&map);
  EXPECT_GT(start.seeds_total(), few.seeds_total());
  EXPECT_EQ(start.seeds_dropped(), 0U);
  ASSERT_TRUE(start.Begin(xs, ys, nullptr, nullptr));
  const GlobalStartResult& r = start.Run();
  ASSERT_EQ(r.state, GlobalStartState::kLocated) << ToString(r.state);
  EXPECT_LT(off_m(r), 0.05);
  EXPECT_NEAR(std::remainder(r.pose.yaw_rad - truth.yaw_rad, 2 * M_PI), 0.0, 0.03);
}

// A scan from somewhere else entirely matches no node: not found, not a guess.
TEST(GlobalStart, AScanFromAnotherPlaceIsNotFound) {
  const ReferenceMap map = MapOf(Box(0, 0, 8, 1.2), {{1, 0.6, 0}, {4, 0.6, 0}, {7, 0.6, 0}});
  std::vector<double> xs, ys;
  Scan(Box(-2.5, -2.5, 2.5, 2.5), {0.3, -0.2, 0.0}, &xs, &ys);
  GlobalStart start(&map);
  ASSERT_TRUE(start.Begin(xs, ys, nullptr, nullptr));
  EXPECT_EQ(start.Run().state, GlobalStartState::kNotFound);
  EXPECT_FALSE(start.Begin({}, {}, nullptr, nullptr));
}

}  // namespace
}  // namespace toponav::algorithms
