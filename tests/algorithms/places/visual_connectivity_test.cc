// Visual connectivity (visual_connectivity.h) and the place boundary it gives the place learner
// (place_learner.h), on laser views cast in two square rooms joined by a door.
#include "algorithms/places/visual_connectivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/places/place_learner.h"

namespace toponav::algorithms {
namespace {

constexpr int kBins = 180;

// Two rooms, x in [-4, -0.15] and [0.15, 4], y in [-2, 2], the 0.3 m wall between them with a
// 0.8 m door at |y| < 0.4 (a wall thinner than the margin would be seen from both sides).
double CastInTwoRooms(double x, double y, double bearing) {
  const double c = std::cos(bearing), s = std::sin(bearing);
  double t = 1e9;
  auto hit_x = [&](double wall_x, bool door) {  // a face of constant x
    if (std::abs(c) < 1e-12) return;
    const double u = (wall_x - x) / c;
    if (u <= 1e-9) return;
    const double yy = y + u * s;
    if (std::abs(yy) > 2.0) return;
    if (door && std::abs(yy) < 0.4) return;
    t = std::min(t, u);
  };
  auto hit_y = [&](double wall_y, double x_min, double x_max) {  // a face of constant y
    if (std::abs(s) < 1e-12) return;
    const double u = (wall_y - y) / s;
    const double xx = x + u * c;
    if (u > 1e-9 && xx >= x_min && xx <= x_max) t = std::min(t, u);
  };
  hit_x(-4.0, false);
  hit_x(4.0, false);
  hit_x(-0.15, true);
  hit_x(0.15, true);
  hit_y(-2.0, -4.0, 4.0);
  hit_y(2.0, -4.0, 4.0);
  hit_y(-0.4, -0.15, 0.15);  // the door's jambs
  hit_y(0.4, -0.15, 0.15);
  return std::min(t, 5.6);
}

std::vector<float> ViewAt(double x, double y, double yaw) {
  std::vector<float> d(kBins);
  for (int i = 0; i < kBins; ++i)
    d[static_cast<size_t>(i)] =
        static_cast<float>(CastInTwoRooms(x, y, yaw + 2.0 * M_PI * i / kBins));
  return d;
}

TEST(VisualConnectivityTest, HighWithinARoomLowAcrossTheWallAndSymmetric) {
  const ConnectivityParams p;
  const std::vector<float> a = ViewAt(-3.0, 1.0, 0.3), b = ViewAt(-1.5, -1.0, -2.0);
  const std::vector<float> c = ViewAt(2.0, 1.2, 1.0);
  const DepthView va{{-3.0, 1.0, 0.3}, a}, vb{{-1.5, -1.0, -2.0}, b}, vc{{2.0, 1.2, 1.0}, c};
  EXPECT_GT(Connectivity(va, vb, p), 0.95);  // one room, seen from two corners
  EXPECT_LT(Connectivity(vb, vc, p), 0.35);  // through the door only
  EXPECT_DOUBLE_EQ(Connectivity(vb, vc, p), Connectivity(vc, vb, p));
  // The heading is the view's: the same view turned and told so is the same view.
  std::vector<float> turned(kBins);
  for (int i = 0; i < kBins; ++i) turned[static_cast<size_t>(i)] = b[(i + 45) % kBins];
  const DepthView vt{{-1.5, -1.0, -2.0 + 45.0 * 2.0 * M_PI / kBins}, turned};
  EXPECT_GT(Connectivity(vb, vt, p), 0.99);
  // Views beyond each other's range give no evidence of a boundary.
  const std::vector<float> near(kBins, 1.0f);
  EXPECT_DOUBLE_EQ(Visibility(DepthView{{0, 0, 0}, near}, DepthView{{20, 0, 0}, near}, p), 1.0);
}

PlaceLearnerParams LearnerParams(double tau_v) {
  PlaceLearnerParams p;
  p.detect_features.w_laser = 0.0;
  p.memory_features = p.detect_features;
  p.detector.tau_c = 0.1;
  p.detector.tau_m = 0.04;
  p.detector.tau_w = 3;
  p.detector.tau_n = 1;
  p.detector.tau_p = 2;
  p.boundary.tau_v = tau_v;
  return p;
}

// A walk from the left room to the right one through the door, a frame every 1.2 m as the
// COLD node sequences have one every metre or so, every frame painted alike: the camera cannot
// tell the rooms apart, the laser can.
std::vector<LearnedPlace> Walk(double tau_v) {
  PlaceLearner learner(LearnerParams(tau_v));
  AppearanceDescriptor camera{};
  camera[0] = 120.0f;
  const Pose2d frames[] = {{-3.4, 1.2, 0.0},  {-2.2, 1.2, 0.3}, {-1.0, 1.2, -0.6},
                           {1.0, -1.2, -0.6}, {2.2, -1.2, 0.0}, {3.4, -1.2, 0.2}};
  std::vector<LearnedPlace> places;
  LearnedPlace place;
  uint32_t k = 0;
  for (const Pose2d& f : frames) {
    const std::vector<float> d = ViewAt(f.x_m, f.y_m, f.yaw_rad);
    if (learner.Add(camera, d, FramePose{f, 0.0}, k++, &place)) places.push_back(place);
  }
  while (learner.Flush(&place)) places.push_back(place);
  return places;
}

TEST(PlaceLearnerTest, AWalkThroughADoorIsTwoPlacesByTheLaserAloneAndOneWithoutIt) {
  const std::vector<LearnedPlace> two = Walk(0.6);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].first, 0u);
  EXPECT_EQ(two[0].last, 2u);
  EXPECT_EQ(two[1].first, 3u);     // the first frame beyond the door
  EXPECT_EQ(two[1].last, 5u);      // the frame held back for its test reaches a place at Flush
  EXPECT_TRUE(two[1].recognized);  // painted alike: the memory takes it for the first room
  const std::vector<LearnedPlace> one = Walk(0.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].last, 5u);
}

}  // namespace
}  // namespace toponav::algorithms
