#include "algorithms/places/place_features.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

void PlaceFeatures(const PlaceFeatureParams& params, const AppearanceDescriptor& camera,
                   std::span<const float> depths_m, std::span<float> scratch,
                   std::span<float> out) {
  const int h = std::clamp(params.harmonics, 1, kDescriptorHarmonics);
  size_t nc = 0;
  for (int n = 0; n < h; ++n) {
    const double v = camera[static_cast<size_t>(n)];  // I(0, n)
    out[nc++] = static_cast<float>(params.w_camera * std::log1p(std::max(0.0, v)));
  }
  const size_t n = std::min(depths_m.size(), scratch.size());
  for (size_t i = 0; i < n; ++i) {
    scratch[i] = std::clamp(depths_m[i], 0.1f, static_cast<float>(params.max_range_m));
  }
  std::sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(n));
  for (int j = 0; j < kLaserQuantiles; ++j) {
    // Quantiles at (j + 0.5) / kLaserQuantiles.
    double q = params.max_range_m;
    if (n > 0) {
      const size_t at = std::min(
          n - 1, static_cast<size_t>((j + 0.5) * static_cast<double>(n) / kLaserQuantiles));
      q = scratch[at];
    }
    out[nc + static_cast<size_t>(j)] = static_cast<float>(params.w_laser * std::log(q));
  }
}

}  // namespace toponav::algorithms
