#include "algorithms/localization/radius_cover.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace toponav::algorithms {
namespace {

bool WithinBrute(const std::vector<double>& xs, const std::vector<double>& ys, double x, double y,
                 double r) {
  for (size_t i = 0; i < xs.size(); ++i) {
    const double dx = xs[i] - x, dy = ys[i] - y;
    if (dx * dx + dy * dy < r * r) return true;
  }
  return false;
}

// Every kInside and kOutside answer agrees with the brute-force test, on random sets and
// queries (many of them near the balls' edges); most queries need no exact test.
TEST(RadiusCoverTest, InsideAndOutsideAnswersAreExact) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0), jitter(-0.02, 0.02);
  RadiusCover cover(512);
  int decided = 0, queries = 0;
  for (double r : {0.05, 0.1, 0.3}) {
    std::vector<double> xs, ys;
    for (int i = 0; i < 300; ++i) {
      xs.push_back(u(rng));
      ys.push_back(u(rng));
    }
    cover.Build(xs, ys, r);
    EXPECT_EQ(cover.radius_m(), r);
    for (int q = 0; q < 20000; ++q) {
      double x = u(rng) * 1.5, y = u(rng) * 1.5;
      if (q % 2 == 0) {  // near a ball's edge
        const size_t i = static_cast<size_t>(q / 2) % xs.size();
        const double a = u(rng);
        x = xs[i] + (r + jitter(rng)) * std::cos(a);
        y = ys[i] + (r + jitter(rng)) * std::sin(a);
      }
      const RadiusCover::Cell c = cover.At(x, y);
      const bool within = WithinBrute(xs, ys, x, y, r);
      ++queries;
      if (c == RadiusCover::Cell::kInside) {
        EXPECT_TRUE(within) << x << " " << y << " r " << r;
      }
      if (c == RadiusCover::Cell::kOutside) {
        EXPECT_FALSE(within) << x << " " << y << " r " << r;
      }
      decided += c != RadiusCover::Cell::kEdge;
    }
  }
  EXPECT_GT(decided, queries / 2);
}

// An empty set, or none built, sends every query to the exact test or answers "outside".
TEST(RadiusCoverTest, NothingBuiltAsksTheExactTest) {
  RadiusCover cover(64);
  EXPECT_LT(cover.radius_m(), 0.0);
  cover.Build({}, {}, 0.1);
  EXPECT_EQ(cover.At(0.0, 0.0), RadiusCover::Cell::kEdge);
  const std::vector<double> xs = {0.0}, ys = {0.0};
  cover.Build(xs, ys, 0.1);
  EXPECT_EQ(cover.At(0.0, 0.0), RadiusCover::Cell::kInside);
  EXPECT_EQ(cover.At(5.0, 5.0), RadiusCover::Cell::kOutside);
}

}  // namespace
}  // namespace toponav::algorithms
