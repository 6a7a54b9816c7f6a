// Appendix D from frame to place memory, one frame at a time: each frame's features
// (place_features.h: detection's and the memory's), place detection over them
// (place_detector.h), and each detected place recognized in the place memory (eqs. D.1-D.2)
// and updated, or learned (incremental SLINK, place_memory.h).
//
// The same steps build a map's places after a mission (topomap/topo_map_build.h) and as the
// robot explores (the exploration task's place job), so the two give the same places.
// Beyond appendix D, with boundary.tau_v > 0 a place also ends where the visual connectivity
// (visual_connectivity.h) to the last frames is lost:
//   frame k is a candidate when  max_{j=1..J} C(k, k-j) - w_step * ||f_k - f_{k-1}|| < tau_v,
//   f the detection features (a door is crossed where the view and the look both change);
//   the candidate starts a place when frame k+1 does not see the frames before k either:
//   max_{j=2..J} C(k+1, k+1-j) < tau_v + confirm (one frame glimpsed through clutter is no
//   door). So frames reach the detector one frame late; Flush passes the last one.
// Allocates (the memory grows): it runs beside the executive, not in a frame.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/param_table.h"
#include "algorithms/places/place_detector.h"
#include "algorithms/places/place_features.h"
#include "algorithms/places/place_memory.h"
#include "algorithms/places/visual_connectivity.h"

namespace toponav::algorithms {

struct VisibilityBoundaryParams {
  double tau_v = 0.6;    // connectivity below which a place ends (0: not tested)
  int frames = 4;        // J: the recent frames a frame is tested against
  double confirm = 0.1;  // the next frame's test is against tau_v + confirm
  double w_step = 2.0;   // weight of the detection features' step from the previous frame
  ConnectivityParams connectivity;
};

// The config keys of VisibilityBoundaryParams (algorithms/param_table.h).
inline ParamRows<VisibilityBoundaryParams> VisibilityBoundaryParamRows() {
  static const ParamRow<VisibilityBoundaryParams> kRows[] = {
      {"places.tau_v", &VisibilityBoundaryParams::tau_v, 0.0, 1.0, "",
       "a place ends where the laser views' visual connectivity drops below this (0: off)"},
      {"places.tau_v_frames", &VisibilityBoundaryParams::frames, 1, 64, "",
       "the recent frames a frame's connectivity is measured against"},
      {"places.tau_v_confirm", &VisibilityBoundaryParams::confirm, 0.0, 1.0, "",
       "the next frame confirms below tau_v + this"},
      {"places.w_step", &VisibilityBoundaryParams::w_step, 0.0, 1e3, "",
       "weight of the feature step taken from the connectivity"},
  };
  return kRows;
}

// Where a frame was seen from: its pose (any one frame for the whole stream) and the bearing of
// its first depth bin in the robot frame (bin i at bin0_rad + i * 2 pi / bins).
struct FramePose {
  Pose2d pose;
  double bin0_rad = 0.0;
};

struct PlaceLearnerParams {
  PlaceFeatureParams detect_features;
  // The place memory's: richer than detection's (a place is told from the others by how it
  // looks; its start, by a cue that holds still within it).
  PlaceFeatureParams memory_features{.harmonics = 2};
  VisibilityBoundaryParams boundary;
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
  bool Add(const AppearanceDescriptor& camera, std::span<const float> depths_m,
           const FramePose& pose, uint32_t index, LearnedPlace* out);
  // Add in two halves, to time them apart: detection (true when a place ended: detected()),
  // then recognition and learning of that place.
  bool Detect(const AppearanceDescriptor& camera, std::span<const float> depths_m,
              const FramePose& pose, uint32_t index);
  LearnedPlace TakeDetected() { return TakePlace(place_, &memory_); }
  const DetectedPlace& detected() const { return place_; }
  // The last frame's detection features and its connectivity to the recent frames (1: none).
  std::span<const float> features() const { return detect_; }
  double connectivity() const { return connectivity_; }
  // The end of the stream: the places still open, when they reach plenitude. Call until false
  // (the frame held back for its boundary test may end one place before the last).
  bool Flush(LearnedPlace* out);
  // Learns one place from this frame's memory features standing for `frames` frames (a stream
  // in which no place reached plenitude is one place); its entry, or -1.
  int32_t LearnFrame(const AppearanceDescriptor& camera, std::span<const float> depths_m,
                     int frames);

  const PlaceMemory& memory() const { return memory_; }
  const PlaceDetector& detector() const { return detector_; }
  const PlaceLearnerParams& params() const { return params_; }

 private:
  void Features(const AppearanceDescriptor& camera, std::span<const float> depths_m);
  // The visual connectivity test: frame k's candidacy, and whether it confirms the pending one.
  void TestConnectivity(std::span<const float> depths_m, const FramePose& pose, bool* candidate,
                        bool* confirms);
  bool FeedPending(bool boundary);

  PlaceLearnerParams params_;
  PlaceDetector detector_;
  PlaceMemory memory_;
  std::vector<float> detect_, payload_, scratch_;
  DetectedPlace place_;
  double connectivity_ = 1.0;
  // The last J frames' views, a ring (newest at recent_head_).
  struct View {
    FramePose pose;
    std::vector<float> depths_m;
    std::vector<float> xs, ys;  // its returns (ViewReturns)
    size_t returns = 0;
  };
  View here_;  // the frame being tested
  std::vector<View> recent_;
  size_t recent_head_ = 0, recent_count_ = 0;
  // The frame that waits one frame for its boundary's confirmation.
  bool has_pending_ = false, pending_candidate_ = false;
  uint32_t pending_index_ = 0;
  double pending_connectivity_ = 0.0;
  std::vector<float> pending_detect_, pending_payload_;
};

}  // namespace toponav::algorithms
