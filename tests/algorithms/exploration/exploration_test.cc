// Exploration by vantage points (thesis chapter 3) and the frontier peer: the bubble surface
// (eq. 3.1), visibility (eq. 3.7), unexplored directions (eqs. 3.2-3.6, 3.11), local decisions
// (section 3.5 with the errata's reading of the overlap test), the global loop on a simulated
// world, the explored map's laser pose correction, and explore_lite's frontier search and cost.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/explored_map.h"
#include "algorithms/exploration/frontier_explorer.h"
#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/exploration/local_decisions.h"
#include "algorithms/exploration/scan_grid.h"
#include "algorithms/exploration/vantage_explorer.h"
#include "algorithms/exploration/view_directions.h"
#include "algorithms/geometry/occupancy_grid.h"

namespace toponav::algorithms {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A point at range r along bearing a (robot frame).
void Add(LaserBubble* b, double r, double a) { b->AddPoint(r * std::cos(a), r * std::sin(a)); }

// The scan a 360-beam laser sees from `pose` in `world` (robot frame, returns only).
void Scan(const OccupancyGrid& world, const Pose2d& pose, std::vector<float>* xs,
          std::vector<float>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = i * M_PI / 360.0;
    const double r = world.CastRay(pose.x_m, pose.y_m, pose.yaw_rad + a, 5.6);
    if (r >= 5.6) continue;
    xs->push_back(static_cast<float>(r * std::cos(a)));
    ys->push_back(static_cast<float>(r * std::sin(a)));
  }
}

// Two 6 m x 4 m rooms joined by a 1 m door in the wall at x = 6.
OccupancyGrid TwoRooms() {
  OccupancyGrid g(260, 100, 0.05, -0.5, -0.5);
  for (double x = -0.4; x <= 12.4; x += 0.05) {
    g.FillDisk(x, -0.2, 0.1);
    g.FillDisk(x, 4.2, 0.1);
  }
  for (double y = -0.2; y <= 4.2; y += 0.05) {
    g.FillDisk(-0.2, y, 0.1);
    g.FillDisk(12.2, y, 0.1);
    if (y < 1.5 || y > 2.5) g.FillDisk(6.0, y, 0.1);
  }
  return g;
}

TEST(LaserBubbleTest, BinsKeepTheNearestReturnAndStartOpen) {
  LaserBubble b;
  EXPECT_TRUE(b.open(0));
  Add(&b, 3.0, 10.5 * kDeg);
  Add(&b, 2.0, 10.2 * kDeg);
  EXPECT_DOUBLE_EQ(b.RangeAlong(10.4 * kDeg), 2.0);
  EXPECT_FALSE(b.open(b.BinOf(10.4 * kDeg)));
  EXPECT_DOUBLE_EQ(b.RangeAlong(-90 * kDeg), b.max_range_m());  // no return: tau_max, open
}

TEST(LaserBubbleTest, VisibilityComparesDepthWithDistance) {
  // Eq. 3.7: visible iff the depth towards c exceeds |c - c_k|.
  LaserBubble b;
  Add(&b, 2.0, 0.5 * kDeg);  // a wall 2 m ahead (bin 0)
  const Pose2d base{1.0, 1.0, 0.0};
  EXPECT_TRUE(Visible(b, base, 2.5, 1.0));   // 1.5 m ahead
  EXPECT_FALSE(Visible(b, base, 3.5, 1.0));  // behind the wall
  EXPECT_TRUE(Visible(b, base, 1.0, 4.0));   // 3 m to the left, open
  const Pose2d turned{1.0, 1.0, M_PI / 2};   // the bubble turns with the base point
  EXPECT_FALSE(Visible(b, turned, 1.0, 3.5));
}

TEST(LaserBubbleTest, OptimisticTransformStartsAtMaxRangeAndKeepsTheMinimum) {
  LaserBubble b, moved;
  Add(&b, 3.0, 0.5 * kDeg);  // a return 3 m ahead
  b.TransformOptimistic({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, &moved);
  EXPECT_NEAR(moved.RangeAlong(0.5 * kDeg), 2.0, 0.03);  // 1 m closer
  EXPECT_TRUE(moved.open(moved.BinOf(M_PI / 2)));        // unknown: optimistic
}

TEST(ViewDirectionsTest, ObstructedWhereTheDepthJumpsMoreThanTheRobotsWidth) {
  LaserBubble b;
  for (int i = 0; i < 360; ++i) Add(&b, i < 90 ? 1.0 : 3.0, (i + 0.5) * kDeg);
  ViewParams p;
  p.robot_radius_m = 0.18;
  std::vector<ViewDirection> out;
  out.reserve(64);
  const Pose2d base{0.0, 0.0, 0.0};
  ASSERT_EQ(ExtractViews(b, base, 4, p, &out), 2u);  // at 90 and at 0/360 degrees
  const ViewDirection& v = out[0].bearing_rad > 1.0 ? out[0] : out[1];
  EXPECT_EQ(v.kind, ViewKind::kObstructed);
  EXPECT_EQ(v.base, 4u);
  EXPECT_NEAR(v.bearing_rad, 90 * kDeg, 1e-9);
  EXPECT_EQ(v.far_side, 1);  // counter-clockwise of 90 degrees is the 3 m side
  // Eq. 3.6: the centre is at the mean of both depths along the direction; eq. 3.11: psi.
  EXPECT_NEAR(v.cx_m, 0.0, 1e-9);
  EXPECT_NEAR(v.cy_m, 2.0, 1e-9);
  EXPECT_NEAR(v.extent_m, 2.0, 1e-9);
  // A jump narrower than 2 rho_r is no passage.
  p.robot_radius_m = 1.1;
  out.clear();
  EXPECT_EQ(ExtractViews(b, base, 0, p, &out), 0u);
}

TEST(ViewDirectionsTest, OpenRunsAreCutIntoSegmentsNoWiderThanTauD) {
  LaserBubble b;
  for (int i = 0; i < 360; ++i) {
    if (i < 90 || i >= 180) Add(&b, 1.0, (i + 0.5) * kDeg);  // open over [90, 180)
  }
  ViewParams p;
  p.tau_d_rad = 45 * kDeg;
  p.robot_radius_m = 5.0;  // no obstructed entries
  std::vector<ViewDirection> out;
  out.reserve(64);
  ASSERT_EQ(ExtractViews(b, {0.0, 0.0, 0.0}, 0, p, &out), 2u);
  EXPECT_NEAR(out[0].bearing_rad, 112.5 * kDeg, 1e-9);
  EXPECT_NEAR(out[1].bearing_rad, 157.5 * kDeg, 1e-9);
  // Eq. 3.11's open case read as the segment's chord at tau_max (errata: one condition).
  EXPECT_NEAR(out[0].extent_m, 2.0 * 5.6 * std::sin(22.5 * kDeg), 1e-9);
  EXPECT_NEAR(std::hypot(out[0].cx_m, out[0].cy_m), 5.6, 1e-9);
}

TEST(ViewDirectionsTest, NeverBeyondTheReservedCapacity) {
  LaserBubble b;
  for (int i = 0; i < 360; ++i) Add(&b, i % 2 == 0 ? 1.0 : 3.0, (i + 0.5) * kDeg);
  std::vector<ViewDirection> out;
  out.reserve(5);
  EXPECT_EQ(ExtractViews(b, {}, 0, ViewParams{}, &out), 5u);
  EXPECT_EQ(out.capacity(), 5u);
}

TEST(LocalDecisionsTest, OverlapReadingOfTheErrataExcludesWayBackToEarlierBasePoints) {
  // Open all around: one open entry per 45 degrees. An earlier base point 4 m behind (west)
  // makes the directions towards it explored: c_k + n tau_s u lies within n tau_p of it.
  LaserBubble b;
  ViewParams vp;
  std::vector<ViewDirection> u;
  u.reserve(64);
  const Pose2d x{0.0, 0.0, 0.0};
  ExtractViews(b, x, 1, vp, &u);
  ASSERT_EQ(u.size(), 8u);
  LocalParams lp;
  lp.tau_s_m = 2.0;
  lp.tau_p_m = 1.8;
  lp.min_utility_m = 0.0;
  LocalDecider decider(BubbleParams{}, lp);
  std::vector<MoveDirection> dirs;
  dirs.reserve(64);
  const std::vector<Pose2d> bases{{-4.0, 0.0, 0.0}, x};
  decider.Decide(b, x, 1, u, bases, {}, &dirs);
  ASSERT_FALSE(dirs.empty());
  for (const MoveDirection& d : dirs) {
    // West (within about 25 degrees of pi) is explored; every other direction survives.
    EXPECT_GT(std::abs(WrapAngle(d.bearing_rad - M_PI)), 25 * kDeg) << d.bearing_rad;
  }
  bool east = false;
  for (const MoveDirection& d : dirs) east |= std::abs(d.bearing_rad) < 30 * kDeg;
  EXPECT_TRUE(east);
  // The kappa surface says the same: the bin due west is 0, due east 1.
  EXPECT_EQ(decider.kappa()[b.BinOf(M_PI)], 0);
  EXPECT_EQ(decider.kappa()[b.BinOf(0.0)], 1);
}

TEST(LocalDecisionsTest, ObstructedDirectionGivesMovesTowardsItsFarSideOnly) {
  // A wall 1 m away over [0, 90) degrees, open beyond: the gap at 90 degrees (far side
  // counter-clockwise) gives directions in [90 + eps-, 90 + eps+].
  LaserBubble b;
  for (int i = 0; i < 360; ++i) {
    if (i < 90) Add(&b, 1.0, (i + 0.5) * kDeg);
    if (i >= 180) Add(&b, 1.0, (i + 0.5) * kDeg);
  }
  ViewParams vp;
  std::vector<ViewDirection> u;
  u.reserve(64);
  ExtractViews(b, {}, 0, vp, &u);
  std::vector<ViewDirection> obstructed;
  obstructed.reserve(8);
  for (const ViewDirection& e : u) {
    if (e.kind == ViewKind::kObstructed && std::abs(e.bearing_rad - M_PI / 2) < 0.01) {
      obstructed.push_back(e);
    }
  }
  ASSERT_EQ(obstructed.size(), 1u);
  LocalParams lp;
  lp.eps_minus_rad = 10 * kDeg;
  lp.eps_plus_rad = 60 * kDeg;
  lp.min_utility_m = 0.0;
  LocalDecider decider(BubbleParams{}, lp);
  std::vector<MoveDirection> dirs;
  dirs.reserve(16);
  const std::vector<Pose2d> bases{{}};
  decider.Decide(b, {}, 0, obstructed, bases, {}, &dirs);
  for (int i = 0; i < 360; ++i) {
    const bool inside = i >= 100 && i <= 150;
    if (!inside) {
      EXPECT_EQ(decider.kappa()[static_cast<size_t>(i)], 0) << i;
    }
  }
  ASSERT_FALSE(dirs.empty());
  EXPECT_GT(dirs[0].bearing_rad, 95 * kDeg);
  EXPECT_LT(dirs[0].bearing_rad, 155 * kDeg);
  EXPECT_GT(dirs[0].utility, 0.0);
}

// Drives a VantageExplorer on `world` with a robot that reaches every goal at once, until it
// ends; returns the base points. `blind_moves` counts moves whose goal is behind a wall as seen
// from where the robot decided (a move must follow a direction of the bubble it stands in).
std::vector<Pose2d> ExploreByTeleport(const OccupancyGrid& world, Pose2d robot, VantageExplorer* ex,
                                      int max_steps, int* blind_moves = nullptr) {
  std::vector<float> xs, ys;
  double t = 0.0;
  bool nav_ended = false;
  for (int step = 0; step < max_steps && ex->state() != ExploreState::kFinished; ++step) {
    t += 0.2;
    Scan(world, robot, &xs, &ys);
    ExploreInput in;
    in.pose = robot;
    in.xs = xs;
    in.ys = ys;
    in.scan_new = true;
    in.now_s = t;
    in.nav_ended = nav_ended;
    const ExploreOutput out = ex->Step(in);
    nav_ended = false;
    if (out.publish && out.has_goal && ex->state() == ExploreState::kMoving && blind_moves) {
      const double d = std::hypot(out.goal.x_m - robot.x_m, out.goal.y_m - robot.y_m);
      const double a = std::atan2(out.goal.y_m - robot.y_m, out.goal.x_m - robot.x_m);
      if (world.CastRay(robot.x_m, robot.y_m, a, d) < d - 0.1) ++*blind_moves;
    }
    if (out.publish && out.has_goal) {
      // A straight-line navigator: to the goal, or until the robot's disk would touch a wall.
      const double dx = out.goal.x_m - robot.x_m, dy = out.goal.y_m - robot.y_m;
      const double d = std::hypot(dx, dy), x0 = robot.x_m, y0 = robot.y_m;
      for (double s = 0.05; s <= d; s += 0.05) {
        const double x = x0 + dx * s / d, y = y0 + dy * s / d;
        if (world.DiskOverlaps(x, y, 0.2)) break;
        robot.x_m = x;
        robot.y_m = y;
      }
      nav_ended = true;
      t += 1.0;
    }
  }
  return ex->bases();
}

TEST(VantageExplorerTest, ExploresBothRoomsThroughTheDoorAndEndsOnItsOwn) {
  const OccupancyGrid world = TwoRooms();
  VantageParams p;
  VantageExplorer ex(p);
  int blind_moves = 0;
  const std::vector<Pose2d> bases =
      ExploreByTeleport(world, {1.5, 2.0, 0.0}, &ex, 2000, &blind_moves);
  // A base point with no direction left back-traces to one that has; it never borrows that
  // base point's bearing to move from where it stands (a bug we had: goals behind walls).
  EXPECT_EQ(blind_moves, 0);
  EXPECT_EQ(ex.state(), ExploreState::kFinished);
  EXPECT_NE(ex.end(), ExploreEnd::kTimeout);
  bool right_room = false;
  for (const Pose2d& b : bases) right_room |= b.x_m > 6.5;
  std::string where;
  for (const Pose2d& b : bases)
    where += " (" + std::to_string(b.x_m) + ", " + std::to_string(b.y_m) + ")";
  EXPECT_TRUE(right_room) << bases.size() << " base points:" << where << " end "
                          << ExploreEndName(ex.end());
  EXPECT_GE(bases.size(), 2u);
  EXPECT_LE(bases.size(), 20u);  // compact: not a base point every step
  // Every base point is in free space; parents form a tree rooted at the first.
  for (size_t i = 0; i < bases.size(); ++i) {
    EXPECT_FALSE(world.OccupiedAt(bases[i].x_m, bases[i].y_m));
    EXPECT_LT(ex.parents()[i], static_cast<int32_t>(i));
  }
  EXPECT_EQ(ex.parents()[0], -1);
}

// A 14 m corridor (y 0..1.6) with three 4 m x 3 m rooms above it, each behind a 1 m door.
OccupancyGrid CorridorWithRooms() {
  OccupancyGrid g(300, 120, 0.05, -0.5, -0.5);
  auto wall_x = [&](double x0, double x1, double y) {
    for (double x = x0; x <= x1; x += 0.05) g.FillDisk(x, y, 0.1);
  };
  auto wall_y = [&](double x, double y0, double y1) {
    for (double y = y0; y <= y1; y += 0.05) g.FillDisk(x, y, 0.1);
  };
  wall_x(-0.2, 14.2, -0.2);
  wall_x(-0.2, 14.2, 4.8);
  wall_y(-0.2, -0.2, 4.8);
  wall_y(14.2, -0.2, 4.8);
  // The corridor's wall with a door at x in [1.5 + 4.5 r, 2.5 + 4.5 r], and the rooms' walls.
  wall_x(-0.2, 1.5, 1.6);
  wall_x(2.5, 6.0, 1.6);
  wall_x(7.0, 10.5, 1.6);
  wall_x(11.5, 14.2, 1.6);
  wall_y(4.75, 1.6, 4.8);
  wall_y(9.25, 1.6, 4.8);
  return g;
}

// From wherever it starts, every move follows a direction of the bubble the robot stands in:
// back-tracing goes to the base point that has the direction (it once moved along another base
// point's bearing from here, into walls), and a return the navigator gave up on settles where
// the robot is rather than deciding as if it were back.
TEST(VantageExplorerTest, EveryMoveFollowsTheBubbleTheRobotStandsIn) {
  const OccupancyGrid world = CorridorWithRooms();
  for (double sx : {0.8, 7.0, 13.0}) {
    VantageExplorer ex(VantageParams{});
    int blind_moves = 0;
    const std::vector<Pose2d> bases =
        ExploreByTeleport(world, {sx, 0.8, 0.0}, &ex, 3000, &blind_moves);
    EXPECT_EQ(blind_moves, 0) << "start x " << sx;
    EXPECT_EQ(ex.state(), ExploreState::kFinished);
    EXPECT_NE(ex.end(), ExploreEnd::kTimeout);
    EXPECT_GE(bases.size(), 4u);  // it goes somewhere: not one base point and an end
  }
}

// The back-trace search spread over Steps makes the same decisions as one made at once: the same
// base points in the same order, whatever the number of base points searched per step.
TEST(VantageExplorerTest, TheSpreadBackTraceSearchDecidesAsAnUnboundedOne) {
  const OccupancyGrid world = CorridorWithRooms();
  std::vector<std::vector<Pose2d>> runs;
  for (int per_step : {1, 3, 1000}) {
    VantageParams p;
    p.search_per_step = per_step;
    VantageExplorer ex(p);
    runs.push_back(ExploreByTeleport(world, {7.0, 0.8, 0.0}, &ex, 20000));
    EXPECT_EQ(ex.state(), ExploreState::kFinished) << per_step;
  }
  ASSERT_GE(runs[0].size(), 4u);
  for (size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(runs[r].size(), runs[0].size()) << r;
    for (size_t i = 0; i < runs[0].size(); ++i) {
      EXPECT_EQ(runs[r][i].x_m, runs[0][i].x_m) << r << " " << i;
      EXPECT_EQ(runs[r][i].y_m, runs[0][i].y_m) << r << " " << i;
    }
  }
}

TEST(VantageExplorerTest, AClosedRoomEndsCoveredOrWithNoDirectionNotByTimeout) {
  OccupancyGrid world(60, 60, 0.05, -1.5, -1.5);
  for (double a = 0.0; a < 2.0 * M_PI; a += 0.01)
    world.FillDisk(1.2 * std::cos(a), 1.2 * std::sin(a), 0.05);
  VantageExplorer ex(VantageParams{});
  const std::vector<Pose2d> bases = ExploreByTeleport(world, {0.0, 0.0, 0.0}, &ex, 500);
  EXPECT_EQ(ex.state(), ExploreState::kFinished);
  EXPECT_TRUE(ex.end() == ExploreEnd::kCovered || ex.end() == ExploreEnd::kNoDirection);
  EXPECT_EQ(bases.size(), 1u);  // nothing to see beyond the walls: no move
}

// A start in a cluttered passage (as in COLD Saarbruecken seq2): a 1.3 m corridor with a chair
// leg 1.4 m ahead and one 1.4 m behind. No direction has a clear tau_s step, so the thesis's
// decision (and the second pass) has none; the first base point's short-step pass gets out.
TEST(VantageExplorerTest, AStartInAClutteredPassageLeavesByAShortStep) {
  OccupancyGrid world(60, 260, 0.05, -1.5, -6.5);
  for (double y = -6.0; y <= 6.0; y += 0.05) {
    world.FillDisk(-0.75, y, 0.1);
    world.FillDisk(0.75, y, 0.1);
  }
  for (double x = -0.75; x <= 0.75; x += 0.05) {
    world.FillDisk(x, -6.0, 0.1);
    world.FillDisk(x, 6.0, 0.1);
  }
  world.FillDisk(0.0, 1.4, 0.05);
  world.FillDisk(0.0, -1.4, 0.05);
  for (bool short_step : {false, true}) {
    VantageParams p;
    if (!short_step) p.local.short_step_m = p.local.tau_s_m;  // the pass is then the second's
    VantageExplorer ex(p);
    const std::vector<Pose2d> bases = ExploreByTeleport(world, {0.0, 0.0, 0.0}, &ex, 3000);
    EXPECT_EQ(ex.state(), ExploreState::kFinished) << short_step;
    if (short_step) {
      EXPECT_GE(bases.size(), 3u);  // out of the clutter and on along the corridor
    } else {
      EXPECT_EQ(bases.size(), 1u);
      EXPECT_EQ(ex.end(), ExploreEnd::kNoDirection);
    }
  }
}

TEST(VantageExplorerTest, NoNewBasePointBeforeTheTimeoutEndsIt) {
  VantageParams p;
  p.no_progress_s = 5.0;
  VantageExplorer ex(p);
  std::vector<float> xs, ys;
  ExploreInput in;
  in.scan_new = true;
  in.v_mps = 1.0;  // never still: it never looks around
  for (int i = 0; i < 40 && ex.state() != ExploreState::kFinished; ++i) {
    in.now_s = 0.2 * i;
    ex.Step(in);
  }
  EXPECT_EQ(ex.state(), ExploreState::kFinished);
  EXPECT_EQ(ex.end(), ExploreEnd::kTimeout);
}

TEST(ExploredMapTest, LaserPoseCorrectionRemovesOdometryError) {
  const OccupancyGrid world = TwoRooms();
  ExploredMap map(ExploredMapParams{});
  std::vector<float> xs, ys;
  const Pose2d a{1.5, 2.0, 0.0}, b{3.0, 1.4, 0.4};
  Scan(world, a, &xs, &ys);
  ASSERT_EQ(map.Add(a, xs, ys, -1, 0), 0);
  // Odometry says b, off by 0.12 m and 0.04 rad from where the robot really is.
  const Pose2d truth{3.1, 1.33, 0.44};
  Scan(world, truth, &xs, &ys);
  ASSERT_EQ(map.Add(b, xs, ys, 0, 1), 1);
  const ExploredNode& n = map.nodes()[1];
  EXPECT_TRUE(n.matched);
  EXPECT_NEAR(n.pose.x_m, truth.x_m, 0.02);
  EXPECT_NEAR(n.pose.y_m, truth.y_m, 0.02);
  EXPECT_NEAR(n.pose.yaw_rad, truth.yaw_rad, 0.01);
  ASSERT_EQ(map.edges().size(), 1u);
  EXPECT_NEAR(map.edges()[0].cost_m, std::hypot(truth.x_m - a.x_m, truth.y_m - a.y_m), 0.02);
}

TEST(ScanGridTest, RaysClearToTheReturnAndMarkItOccupied) {
  ScanGrid g(10.0, 0.1, 0.0, 0.0, BubbleParams{});
  std::vector<float> xs, ys;  // a wall at x = 2 m over +-20 degrees
  for (double a = -20 * kDeg; a <= 20 * kDeg; a += 0.5 * kDeg) {
    xs.push_back(2.0f);
    ys.push_back(static_cast<float>(2.0 * std::tan(a)));
  }
  g.Integrate({0.0, 0.0, 0.0}, xs, ys);
  EXPECT_EQ(g.state(g.CellX(1.0), g.CellY(0.0)), CellState::kFree);
  EXPECT_EQ(g.state(g.CellX(2.0), g.CellY(0.0)), CellState::kOccupied);
  EXPECT_EQ(g.state(g.CellX(-3.0), g.CellY(0.0)), CellState::kFree);    // open bin: to tau_max
  EXPECT_EQ(g.state(g.CellX(2.5), g.CellY(0.0)), CellState::kUnknown);  // behind the return
}

TEST(FrontierExplorerTest, CostIsExploreLitesWithTheCellSizeTwiceOnTheDistance) {
  FrontierParams p;
  p.grid_side_m = 20.0;
  FrontierExplorer fe(p, {});
  // One scan in a corridor along x: walls at y = +-1, open ahead and behind.
  std::vector<float> xs, ys;
  for (double x = -3.0; x <= 3.0; x += 0.05) {
    xs.push_back(static_cast<float>(x));
    ys.push_back(1.0f);
    xs.push_back(static_cast<float>(x));
    ys.push_back(-1.0f);
  }
  ExploreInput in;
  in.xs = xs;
  in.ys = ys;
  in.scan_new = true;
  const ExploreOutput out = fe.Step(in);
  ASSERT_TRUE(out.has_goal);
  EXPECT_TRUE(std::isnan(out.goal.yaw_rad));  // any heading
  ASSERT_GE(fe.frontiers().size(), 2u);
  for (const Frontier& f : fe.frontiers()) {
    EXPECT_NEAR(f.cost, 3.0 * f.min_distance_m * 0.1 - 1.0 * f.size * 0.1, 1e-9);
    EXPECT_GE(f.size * 0.1, p.min_frontier_size_m);
  }
  EXPECT_LE(fe.frontiers()[0].cost, fe.frontiers()[1].cost);
  // The goal is the cheapest frontier's centroid.
  EXPECT_DOUBLE_EQ(out.goal.x_m, fe.frontiers()[0].centroid_x_m);
}

TEST(FrontierExplorerTest, EndsWhenNoFrontierIsLeft) {
  FrontierParams p;
  p.grid_side_m = 10.0;
  FrontierExplorer fe(p, {});
  // A closed ring of returns 1 m around the robot: nothing unknown next to free space.
  std::vector<float> xs, ys;
  for (int i = 0; i < 720; ++i) {
    xs.push_back(static_cast<float>(std::cos(i * M_PI / 360.0)));
    ys.push_back(static_cast<float>(std::sin(i * M_PI / 360.0)));
  }
  ExploreInput in;
  in.xs = xs;
  in.ys = ys;
  in.scan_new = true;
  fe.Step(in);
  EXPECT_EQ(fe.state(), ExploreState::kFinished);
  EXPECT_EQ(fe.end(), ExploreEnd::kCovered);
}

}  // namespace
}  // namespace toponav::algorithms
