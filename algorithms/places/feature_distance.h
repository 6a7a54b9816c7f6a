// The distance between two frames' (or places') feature vectors (place_features.h): Euclidean,
// over the shorter of the two, accumulated in double. Place detection's coherency tests, the
// place learner's feature step and the place memory's costs all use it.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

namespace toponav::algorithms {

inline double FeatureDistance(std::span<const float> a, std::span<const float> b) {
  double s = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

}  // namespace toponav::algorithms
