// Appendix B and section 4.2: DFC descriptors, the heading from their phase (errata F.4), and
// local against complete interpolation (errata eqs. 4.1, 4.2).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/localization/appearance.h"

namespace toponav::algorithms {
namespace {

constexpr int kW = 640, kH = 142;

// A textured panorama (smooth bands plus blocks), like the simulated camera's.
std::vector<uint8_t> Panorama(int seed) {
  std::vector<uint8_t> img(static_cast<size_t>(kW) * kH);
  for (int j = 0; j < kH; ++j) {
    for (int i = 0; i < kW; ++i) {
      const double phi = 2.0 * M_PI * i / kW;
      double g = 120 + 40 * std::sin(3 * phi + seed) + 30 * std::cos(7 * phi + 0.5 * seed) +
                 25 * std::sin(0.05 * j * (seed + 1)) + ((i / 37 + j / 20 + seed) % 3) * 15;
      img[static_cast<size_t>(j * kW + i)] = static_cast<uint8_t>(std::clamp(g, 0.0, 255.0));
    }
  }
  return img;
}

// The panorama after the robot turned by +k columns (2 pi k / W rad): the scene moves to lower
// pan angles.
std::vector<uint8_t> Turned(const std::vector<uint8_t>& img, int k) {
  std::vector<uint8_t> out(img.size());
  for (int j = 0; j < kH; ++j) {
    for (int i = 0; i < kW; ++i) {
      out[static_cast<size_t>(j * kW + i)] = img[static_cast<size_t>(j * kW + (i + k + kW) % kW)];
    }
  }
  return out;
}

TEST(AppearanceTest, HarmonicShiftUsesOneDescriptorsNormAndIgnoresBrightness) {
  // Errata F.4: the denominator is a^2 + b^2 of the reference. A brighter current image (x2)
  // turned by 0.2 rad on harmonic 3 still gives 0.2.
  const double a = 3.0, b = 4.0, m = 3, delta = 0.2;
  const double a2 = 2.0 * (std::cos(m * delta) * a - std::sin(m * delta) * b);
  const double b2 = 2.0 * (std::sin(m * delta) * a + std::cos(m * delta) * b);
  EXPECT_NEAR(HarmonicShift(a, b, a2, b2, 3), delta, 1e-12);
}

TEST(AppearanceTest, HeadingFromDfcPhaseRecoversTurnsBeyondTheThirdHarmonicsPeriod) {
  DfcComputer dfc(kW, kH);
  const std::vector<uint8_t> ref = Panorama(1);
  Dfc r, q;
  ASSERT_TRUE(dfc.Compute(ref, kW, kH, &r));
  for (int k : {10, 100, 200, -250}) {  // 0.098, 0.98, 1.96 (> pi/3), -2.45 rad
    ASSERT_TRUE(dfc.Compute(Turned(ref, k), kW, kH, &q));
    const double expected = 2.0 * M_PI * k / kW;
    EXPECT_NEAR(WrapAngle(HeadingDifference(r, q) - expected), 0.0, 1e-6) << k;
    // The descriptor does not change with heading (eq. 4.9).
    EXPECT_LT(DescriptorDistance(Describe(r), Describe(q)), 1e-9);
  }
  EXPECT_FALSE(dfc.Compute(ref, kW - 1, kH, &q));  // a frame of the wrong size
}

TEST(AppearanceTest, LocalInterpolationResistsPerceptualAliasingWhereCompleteDoesNot) {
  // Nodes every 0.2 m along x in [0, 2]; their descriptors change smoothly with x. A node far
  // away at (10, 0) looks like the one at x = 1 (perceptual aliasing, section 4.2.1).
  std::vector<AppearanceNode> nodes;
  const auto descriptor = [](double x) {
    AppearanceDescriptor d{};
    for (size_t i = 0; i < d.size(); ++i) d[i] = std::sin(0.3 * static_cast<double>(i) + x);
    return d;
  };
  for (int i = 0; i <= 10; ++i) nodes.push_back({{0.2 * i, 0.0, 0.0}, descriptor(0.2 * i)});
  nodes.push_back({{10.0, 0.0, 0.0}, descriptor(1.0)});
  const AppearanceDescriptor here = descriptor(1.05);  // the robot is at x = 1.05
  const InterpolationResult local = LocalInterpolation(nodes, here);
  const InterpolationResult complete = CompleteInterpolation(nodes, here);
  ASSERT_TRUE(local.ok && complete.ok);
  EXPECT_LT(std::abs(local.x_m - 1.05), 0.12);
  EXPECT_GT(std::abs(complete.x_m - 1.05), 1.0);  // pulled towards the look-alike
  EXPECT_GE(local.candidates, 2);  // both look-alikes are candidates (eq. 4.1 reading)
}

TEST(AppearanceTest, NoNodesIsNotAnEstimate) {
  const std::vector<AppearanceNode> none;
  EXPECT_FALSE(LocalInterpolation(none, AppearanceDescriptor{}).ok);
  EXPECT_FALSE(CompleteInterpolation(none, AppearanceDescriptor{}).ok);
}

}  // namespace
}  // namespace toponav::algorithms
