// Visual connectivity between two frames' laser views, the geometric cue for a place boundary.
//
// Thesis section 3.6 starts a new vantage point when "visual connectivity" to the last one is
// lost; beyond appendix D, we use the same notion to end a place: a door is where the robot
// crosses from what one room's frames see into what they cannot. For frames a and b, each with a
// pose in one frame and a depth per bearing bin:
//   V(a -> b) = |{ returns p of a : ||p - x_b|| < R, ||p - x_b|| <= d_b(bearing_b(p)) + margin }|
//               / |{ returns p of a : ||p - x_b|| < R }|
// a return being a bin of a nearer than R (the laser's range), d_b the depth b saw along the
// bearing from b to p: the share of a's walls in b's range that b sees too, not hidden behind
// something nearer. A return beyond b's range says nothing, so it is not counted; with no return
// counted, V = 1 (no evidence of a boundary). The connectivity is symmetric:
//   C(a, b) = min(V(a -> b), V(b -> a)),
// low across a door (each side's walls are hidden from the other) and high within a room.
#pragma once

#include <span>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

struct ConnectivityParams {
  double max_range_m = 5.6;  // R: the laser's range
  double margin_m = 0.2;     // a wall this much behind b's depth is still seen (noise, bins)
};

// A frame's laser view: bin i looks along pose.yaw_rad + bin0_rad + i * 2 pi / size().
struct DepthView {
  Pose2d pose;
  std::span<const float> depths_m;
  double bin0_rad = 0.0;
};

// The view's returns (bins nearer than the range) in the poses' frame, into xs and ys (as many
// values as bins); the count written.
size_t ViewReturns(const DepthView& v, const ConnectivityParams& params, std::span<float> xs,
                   std::span<float> ys);
// V(a -> b) from a's returns (ViewReturns), so that a frame tested against several is projected
// once.
double VisibilityOfReturns(std::span<const float> xs, std::span<const float> ys, const DepthView& b,
                           const ConnectivityParams& params);
double Visibility(const DepthView& a, const DepthView& b, const ConnectivityParams& params);
double Connectivity(const DepthView& a, const DepthView& b, const ConnectivityParams& params);

}  // namespace toponav::algorithms
