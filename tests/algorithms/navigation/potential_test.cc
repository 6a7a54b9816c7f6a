// The potential (eqs. 2.2-2.5, with the errata fixes) and the controller of eq. 2.6.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/navigation/obstacle_memory.h"
#include "algorithms/navigation/potential.h"
#include "algorithms/navigation/reactive_navigator.h"
#include "tests/support/circle_scan.h"

namespace toponav::algorithms {
namespace {

TEST(PotentialTest, GradientBearingMatchesNumericalGradient) {
  const Pose2d w{2.0, 1.0, 0.7};
  const std::vector<Disk> obstacles = {{1.0, 0.3, 0.15, 0}, {1.5, 1.8, 0.2, 0}};
  const PotentialParams p;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {0.3, 1.2}, {2.8, 0.2}, {1.0, -0.6}, {3.0, 2.5}}) {
    const double h = 1e-6;
    const double gx =
        (LogPhiHat(x + h, y, w, obstacles, p) - LogPhiHat(x - h, y, w, obstacles, p)) / (2 * h);
    const double gy =
        (LogPhiHat(x, y + h, w, obstacles, p) - LogPhiHat(x, y - h, w, obstacles, p)) / (2 * h);
    const GradientResult g = NegativeGradientBearing(x, y, w, obstacles, p);
    EXPECT_FALSE(g.blocked);
    EXPECT_NEAR(WrapAngle(g.bearing_rad - std::atan2(-gy, -gx)), 0.0, 1e-5) << x << "," << y;
  }
}

TEST(PotentialTest, HeadingTermIsNonNegativeAndPrefersApproachAlongTheHeading) {
  // Errata eq. 2.4: the heading term must not go negative. Coming from behind the goal (along its
  // heading) is cheaper than from the side, which is cheaper than from the front.
  const Pose2d w{0.0, 0.0, 0.0};
  const PotentialParams p;
  const double behind = LogPhiHat(-1.0, 0.0, w, {}, p);
  const double side = LogPhiHat(0.0, 1.0, w, {}, p);
  const double front = LogPhiHat(1.0, 0.0, w, {}, p);
  EXPECT_LT(behind, side);
  EXPECT_LT(side, front);
  EXPECT_NEAR(behind, p.k * std::log(1.0 * p.eta1), 1e-12);  // h = 0
  // Errata eq. 2.5: a thousand obstacles neither overflow nor underflow the product.
  std::vector<Disk> many;
  for (int i = 0; i < 1000; ++i) many.push_back({5.0 + 0.01 * i, 3.0, 0.1, 0});
  EXPECT_TRUE(std::isfinite(LogPhiHat(-1.0, 0.0, w, many, p)));
  // Inside an obstacle's inflated disk: blocked, and the way out points away from it.
  const std::vector<Disk> one = {{0.5, 0.0, 0.1, 0}};
  const GradientResult in = NegativeGradientBearing(0.45, 0.01, w, one, p);
  EXPECT_TRUE(in.blocked);
  EXPECT_GT(std::cos(in.bearing_rad - M_PI), 0.9);
}

TEST(PotentialTest, BlockedInANookTheWayOutGoesDeeperIntoNoDisk) {
  // A start 0.21 m from a wall on the north-east and 0.3 m from a chair to the south (as in COLD
  // Saarbruecken seq2): inside both inflated disks. Leaving the deepest (the wall) by the
  // shortest way heads south-west, into the chair; the way out must deepen neither disk and,
  // of those bearings, be the nearest to that shortest way.
  const Pose2d w{-3.0, 0.3, M_PI};
  const std::vector<Disk> nook = {{0.15, 0.15, 0.12, 0}, {0.0, -0.3, 0.12, 0}};
  const PotentialParams p;
  const GradientResult g = NegativeGradientBearing(0.0, 0.0, w, nook, p);
  ASSERT_TRUE(g.blocked);
  for (const Disk& o : nook) {
    const double ox = -o.x_m, oy = -o.y_m;  // outward normal at the robot (0, 0)
    EXPECT_GE(std::cos(g.bearing_rad) * ox + std::sin(g.bearing_rad) * oy, -1e-9);
  }
  // The arc of such bearings is [3pi/4, pi] (from the wall's normal -3pi/4 and the chair's
  // pi/2); its end nearest the wall's normal is pi, wherever the waypoint is.
  EXPECT_NEAR(WrapAngle(g.bearing_rad - M_PI), 0.0, 1e-9);
  const GradientResult east = NegativeGradientBearing(0.0, 0.0, {3.0, 0.0, 0.0}, nook, p);
  EXPECT_NEAR(WrapAngle(east.bearing_rad - M_PI), 0.0, 1e-9);
  // Between two disks on opposite sides the way out is sideways; with a third across that,
  // every bearing deepens one: the shortest way out of the deepest (the first), as before.
  const std::vector<Disk> between = {{0.3, 0.0, 0.1, 0}, {-0.31, 0.0, 0.1, 0}};
  const GradientResult side = NegativeGradientBearing(0.0, 0.05, w, between, p);
  ASSERT_TRUE(side.blocked);
  EXPECT_GT(std::sin(side.bearing_rad), 0.98);
  const std::vector<Disk> wedge = {{0.3, 0.0, 0.1, 0}, {-0.31, 0.0, 0.1, 0}, {0.0, 0.37, 0.1, 0}};
  const GradientResult in = NegativeGradientBearing(0.0, 0.05, w, wedge, p);
  ASSERT_TRUE(in.blocked);
  EXPECT_NEAR(WrapAngle(in.bearing_rad - std::atan2(0.05, -0.3)), 0.0, 1e-9);
}

TEST(PotentialControlTest, NeverReversesAndTurnsHardWhenFacingAway) {
  const ReactiveParams p;
  const NavCommand ahead = PotentialControl(0.0, 0.0, 5.0, p);
  EXPECT_DOUBLE_EQ(ahead.v_mps, p.v_max_mps);
  EXPECT_DOUBLE_EQ(ahead.omega_radps, 0.0);
  const NavCommand behind = PotentialControl(0.0, 3.0, 5.0, p);  // errata eq. 2.6: v >= 0
  EXPECT_DOUBLE_EQ(behind.v_mps, 0.0);
  EXPECT_DOUBLE_EQ(behind.omega_radps, p.omega_max_radps);
  EXPECT_NEAR(PotentialControl(0.0, 0.0, 0.25, p).v_mps, p.v_max_mps * 0.25 / p.slow_radius_m,
              1e-12);
}

}  // namespace
}  // namespace toponav::algorithms
