// The appearance of a frame for place detection and the place memory (thesis appendix D, on the
// descriptors of chapter 4 and appendix B): the camera's rotation-invariant DFC descriptor
// I(m, n) (eq. 4.9, appearance.h) and the laser bubble surface's depth profile, in one vector.
//
//   camera part (harmonics values): w_camera * log(1 + I(0, n)) for n < harmonics, the pan-DC
//     terms over tilt (the mean grey, then how it is spread from floor to ceiling), the log
//     compressing them onto comparable scales. Not the pan harmonics m > 0: they follow the
//     room's geometry around the robot and change from one node to the next within a room as
//     much as across a door (measured on the tuning split: with all 100 terms the step between
//     neighbouring nodes was 3 +- 0.5 within rooms and across doors alike);
//   laser part (kLaserQuantiles values): w_laser * log(q_j), q_j the j-th of kLaserQuantiles
//     evenly spaced quantiles of the bubble's depths (metres, clamped to [0.1, max range]),
//     which a rotation leaves unchanged like I does: a room's size and shape, not its heading.
// Distances between frames are Euclidean on this vector (place_detector.h, place_memory.h).
#pragma once

#include <span>

#include "algorithms/localization/appearance.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

inline constexpr int kLaserQuantiles = 8;

struct PlaceFeatureParams {
  int harmonics = 1;  // I(0, n), n < harmonics (at most kDescriptorHarmonics)
  double w_camera = 1.0;
  double w_laser = 0.0;  // the depth profile did not help on the tuning split
  double max_range_m = 5.6;
};

// The config keys of PlaceFeatureParams (algorithms/param_table.h).
inline ParamRows<PlaceFeatureParams> PlaceFeatureParamRows() {
  static const ParamRow<PlaceFeatureParams> kRows[] = {
      {"harmonics", &PlaceFeatureParams::harmonics, 1, 10, "",
       "camera features: DFC magnitudes I(m, n), m, n below this"},
      {"w_camera", &PlaceFeatureParams::w_camera, 0.0, 1e3, "", "the camera features' weight"},
      {"w_laser", &PlaceFeatureParams::w_laser, 0.0, 1e3, "", "the laser depth profile's weight"},
  };
  return kRows;
}

inline int PlaceFeatureDims(const PlaceFeatureParams& p) { return p.harmonics + kLaserQuantiles; }

// Writes PlaceFeatureDims(params) values into out. `depths_m` is the bubble's depth per bin (any
// count >= 1); scratch must hold as many values (it is sorted there; no allocation).
void PlaceFeatures(const PlaceFeatureParams& params, const AppearanceDescriptor& camera,
                   std::span<const float> depths_m, std::span<float> scratch, std::span<float> out);

}  // namespace toponav::algorithms
