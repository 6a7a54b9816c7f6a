// Appendix D from frame to place memory, one frame at a time: each frame's features
// (place_features.h: detection's and the memory's), place detection over them
// (place_detector.h), and each detected place recognized in the place memory (eqs. D.1-D.2)
// and updated, or learned (incremental SLINK, place_memory.h).
//
// The same steps build a map's places after a mission (topomap/topo_map_build.h) and as the
// robot explores (the exploration task's place job), so the two give the same places.
// Allocates (the memory grows): it runs beside the executive, not in a frame.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/localization/appearance.h"
#include "algorithms/places/place_detector.h"
#include "algorithms/places/place_features.h"
#include "algorithms/places/place_memory.h"

namespace toponav::algorithms {

struct PlaceLearnerParams {
  PlaceFeatureParams detect_features, memory_features;
  PlaceDetectorParams detector;  // dims and payload_dims are set from the features
  PlaceMemoryParams memory;      // dims is set from memory_features
};

// A detected place and the memory place that took it.
struct LearnedPlace {
  uint32_t first = 0, last = 0;  // frame indices, inclusive
  int32_t entry = -1;            // the memory place; -1: the memory is full
  bool recognized = false;       // an earlier place (updated), else learned now
};

// A detected place into the memory: recognized (eqs. D.1-D.2) and updated, or learned.
LearnedPlace TakePlace(const DetectedPlace& place, PlaceMemory* memory);

class PlaceLearner {
 public:
  explicit PlaceLearner(const PlaceLearnerParams& params);

  // One frame (`index`: its position in the stream); true when a place ended with it.
  bool Add(const AppearanceDescriptor& camera, std::span<const float> depths_m, uint32_t index,
           LearnedPlace* out);
  // The end of the stream: the open place, when it reaches plenitude.
  bool Flush(LearnedPlace* out);
  // Learns one place from this frame's memory features standing for `frames` frames (a stream
  // in which no place reached plenitude is one place); its entry, or -1.
  int32_t LearnFrame(const AppearanceDescriptor& camera, std::span<const float> depths_m,
                     int frames);

  const PlaceMemory& memory() const { return memory_; }
  const PlaceLearnerParams& params() const { return params_; }

 private:
  void Features(const AppearanceDescriptor& camera, std::span<const float> depths_m);

  PlaceLearnerParams params_;
  PlaceDetector detector_;
  PlaceMemory memory_;
  std::vector<float> detect_, payload_, scratch_;
  DetectedPlace place_;
};

}  // namespace toponav::algorithms
