// PointHash: the ring search returns what a scan of every point would, ties included, and
// AnyWithin agrees with it.
#include "algorithms/localization/point_hash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace toponav::algorithms {
namespace {

// The nearest point within radius by a scan of all of them (ties: the lower index).
int BruteNearest(const std::vector<double>& xs, const std::vector<double>& ys, double x, double y,
                 double radius) {
  int best = -1;
  double best2 = radius * radius;
  for (size_t i = 0; i < xs.size(); ++i) {
    const double d2 = (xs[i] - x) * (xs[i] - x) + (ys[i] - y) * (ys[i] - y);
    if (d2 < best2) {
      best2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

TEST(PointHashTest, RingSearchFindsTheNearestWithinRadiiOfManyCells) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  std::vector<double> xs, ys;
  // A sparse cloud and a duplicated point, so that some queries meet exact ties.
  for (int i = 0; i < 300; ++i) {
    xs.push_back(coord(rng));
    ys.push_back(coord(rng));
  }
  xs.push_back(xs[10]);
  ys.push_back(ys[10]);
  PointHash hash(xs.size(), 64);
  hash.Build(xs, ys, 0.15);
  int found = 0, missing = 0;
  for (int q = 0; q < 3000; ++q) {
    const double x = coord(rng) * 1.2, y = coord(rng) * 1.2;  // some outside the grid
    const double radius = 0.05 + 1.5 * (q % 10) / 10.0;       // up to ten cells
    const int want = BruteNearest(xs, ys, x, y, radius);
    const int got = hash.Nearest(x, y, radius);
    ASSERT_EQ(got < 0, want < 0) << q;
    if (want >= 0) {
      // The same distance (a tie may pick the duplicate's twin).
      const double dw = std::hypot(xs[want] - x, ys[want] - y);
      const double dg = std::hypot(xs[got] - x, ys[got] - y);
      ASSERT_EQ(dg, dw) << q;
      ++found;
    } else {
      ++missing;
    }
    ASSERT_EQ(hash.AnyWithin(x, y, radius), want >= 0) << q;
  }
  EXPECT_GT(found, 500);  // both cases are exercised
  EXPECT_GT(missing, 500);
  // The duplicate itself: the first of the two in cell order.
  const int twin = hash.Nearest(xs[10], ys[10], 0.5);
  EXPECT_TRUE(twin == 10 || twin == 300);
  EXPECT_EQ(hash.Nearest(xs[10], ys[10], 0.5), twin);  // deterministic
}

}  // namespace
}  // namespace toponav::algorithms
