// Camera appearance (thesis appendix B, section 4.2): discrete Fourier coefficients (DFC) of the
// panorama over pan and tilt, a rotation-invariant descriptor for position, the heading from the
// coefficients' phase, and position by local interpolation over reference nodes.
//
// DFC, eq. 4.7: for pan harmonic m and tilt harmonic n, with rho the grey value at pan angle
// phi_i (column i, 2 pi i / W - pi, counter-clockwise as in the simulated and real unwrapping)
// and tilt psi_j (row j mapped linearly to [-pi/2, pi/2]):
//   a = sum rho cos(m phi) cos(2 n psi),  b = sum rho sin(m phi) cos(2 n psi),
//   c = sum rho cos(m phi) sin(2 n psi),  d = sum rho sin(m phi) sin(2 n psi),
// divided by the pixel count. Computed separably (pan sums per row, then tilt), every column.
// The descriptor I has N_I = 100 entries, m, n = 0..9 (10 harmonics, section 3.7):
// I(m, n) = sqrt(a^2 + b^2 + c^2 + d^2), which a rotation leaves unchanged (eq. 4.9).
//
// Heading, eqs. 4.8-4.12: a rotation of the robot by delta turns (a, b) and (c, d) of harmonic m
// by m delta. Per harmonic (errata on F.4: the denominator is a^2 + b^2 of the reference alone)
//   sin(m delta) = (a b' - a' b) / (a^2 + b^2),  cos(m delta) = (a a' + b b') / (a^2 + b^2).
// Averaging over n = 2..10 (section 4.5.1) is done on the unnormalised vectors, which weights each
// harmonic by its strength; then delta = atan2(.) / m. m = 3 (the thesis's) is only known modulo
// 2 pi / 3, so the branch is taken nearest the m = 1 estimate (beyond the thesis).
// Sign: a scene fixed in the world appears at pan phi - delta after the robot turns by +delta,
// so the returned value is the current heading minus the reference's.
//
// Position, eqs. 4.1-4.6 (errata readings): d_i = |I_i - I|; candidates Omega_1 are the nodes with
// (d_i - d_min) / (d_i + d_min) < tau_I (F.1 line 20); the radius tau_d = max_i min_{j != i}
// |c_i - c_j| (eq. 4.2, in position space); for each candidate the local estimate is the
// omega-weighted mean of the nodes within tau_d of it (omega_j = 1 / (d_j + eps)^2); the estimate
// with the least weighted spread (eq. 4.5) wins. The complete interpolation it improves on is
// the weighted mean over every node.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

inline constexpr int kDfcPan = 11;               // m = 0..10
inline constexpr int kDfcTilt = 11;              // n = 0..10
inline constexpr int kDescriptorHarmonics = 10;  // I uses m, n = 0..9: N_I = 100

struct Dfc {
  // [m][n] -> a, b, c, d
  std::array<std::array<std::array<double, 4>, kDfcTilt>, kDfcPan> coeff{};
};

using AppearanceDescriptor = std::array<double, kDescriptorHarmonics * kDescriptorHarmonics>;

class DfcComputer {
 public:
  // Tables for images of width x height, built once.
  DfcComputer(int width, int height);
  // False when the image has the wrong size.
  bool Compute(std::span<const uint8_t> gray, int width, int height, Dfc* out);

 private:
  int w_, h_;
  std::vector<double> cos_m_, sin_m_;  // [m][i]
  std::vector<double> cos_n_, sin_n_;  // [n][j]
  std::vector<double> row_a_, row_b_;  // per row: pan sums for each m
};

AppearanceDescriptor Describe(const Dfc& dfc);
double DescriptorDistance(const AppearanceDescriptor& a, const AppearanceDescriptor& b);

// One harmonic's rotation estimate of eqs. 4.10-4.12 (errata denominator), in (-pi/m, pi/m].
double HarmonicShift(double a, double b, double a2, double b2, int m);
// The heading difference (current - reference) from harmonic m over n = n_lo..n_hi, with the
// branch of m > 1 resolved by m = 1.
double HeadingDifference(const Dfc& reference, const Dfc& current, int m = 3, int n_lo = 2,
                         int n_hi = 10);

struct AppearanceNode {
  Pose2d pose;
  AppearanceDescriptor descriptor{};
};

struct InterpolationResult {
  double x_m = 0.0, y_m = 0.0;
  int best_node = -1;  // k*, the most similar node
  int candidates = 0;  // |Omega_1|
  bool ok = false;
};

InterpolationResult LocalInterpolation(std::span<const AppearanceNode> nodes,
                                       const AppearanceDescriptor& current, double tau_i = 0.2);
InterpolationResult CompleteInterpolation(std::span<const AppearanceNode> nodes,
                                          const AppearanceDescriptor& current);

}  // namespace toponav::algorithms
