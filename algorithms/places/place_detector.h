// Place detection, the TSC model's first capability (thesis appendix D): the stream of
// appearances I(c_k) is partitioned into places D subset K, each a run of frames that share a
// perceptual signature, by informativeness, coherency and plenitude.
//
// Our reading (appendix D gives the three tests, not their order; [2] is not in the thesis):
//   - Informativeness: a frame whose panorama grey mean is outside [min_mean, max_mean] or whose
//     grey variance is below min_variance (a dark, blinded or blank view) is dropped: it neither
//     extends nor ends a place.
//   - Coherency: frame k is coherent when D(I_k, I_ref) <= tau_c, I_ref being the place's last
//     coherent frame (the previous frame, while no window is open) and D the Euclidean distance
//     on the feature vector (place_features.h).
//     Beyond the thesis: also incoherent when D(I_k, mean of the place) > tau_m (tau_m > 0), since
//     a door is crossed over several nodes that each see both rooms, and the step from one
//     frame to the next stays small while the drift from the place grows.
//   - Window: an incoherent frame opens a window, and the frames that follow join it. A window
//     holding more than tau_n coherent frames (its gap) is closed as a transient: its frames
//     join the place (a person walking past, a glance through a door). When the window holds
//     tau_w frames the place ends where the window began, and the window's frames start the
//     next place; beyond the thesis, with tau_m > 0, a full window whose mean is within tau_m of
//     the place's mean is a transient too.
//   - Beyond the thesis, a boundary frame (PlaceFrame::boundary: the visual connectivity to the
//     place was lost, place_learner.h) ends the place before it at once, the open window's
//     frames joining the place they were seen in, and starts the next place; on an
//     uninformative frame the boundary waits for the next informative one.
//   - Plenitude: a place that ends with fewer than tau_p frames is not detected (its frames are
//     counted as unassigned): the robot has not seen enough of it to know it.
// Each detected place carries its first and last frame index, its frame count, the mean of its
// frames' features and the mean of their payloads: a second vector per frame that the detector
// does not test, only averages over the very frames of the place (what the place memory learns,
// place_memory.h, when it learns other features than detection tests). Incremental: O(dims) per
// frame; buffers are sized at construction and Add does not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct PlaceDetectorParams {
  int dims = 0;                // feature length
  int payload_dims = 0;        // payload length (0: none)
  double min_mean = 20.0;      // grey levels
  double max_mean = 235.0;     // grey levels
  double min_variance = 25.0;  // grey levels^2
  double tau_c = 0.1;          // coherency: feature distance to the reference frame
  double tau_m = 0.04;         // and to the place's mean (0: not tested)
  int tau_w = 5;               // window: incoherent frames that end a place
  int tau_n = 1;               // gap: coherent frames that close the window as a transient
  int tau_p = 2;               // plenitude: frames a place needs
  // Beyond the thesis: a full window ends the place only when the visual connectivity of its
  // first frame (PlaceFrame::connectivity) is below this (0: not tested).
  double tau_gate = 0.0;
};

// The config keys of PlaceDetectorParams (algorithms/param_table.h).
inline ParamRows<PlaceDetectorParams> PlaceDetectorParamRows() {
  static const ParamRow<PlaceDetectorParams> kRows[] = {
      {"places.min_mean", &PlaceDetectorParams::min_mean, 0.0, 255.0, "grey",
       "informative: panorama grey mean at least this"},
      {"places.max_mean", &PlaceDetectorParams::max_mean, 0.0, 255.0, "grey", "and at most this"},
      {"places.min_variance", &PlaceDetectorParams::min_variance, 0.0, 65025.0, "grey^2",
       "and grey variance at least this"},
      {"places.tau_c", &PlaceDetectorParams::tau_c, 0.0, 1e6, "",
       "coherency: feature distance to the previous frame"},
      {"places.tau_m", &PlaceDetectorParams::tau_m, 0.0, 1e6, "",
       "and to the place's mean (0: not tested; beyond the thesis)"},
      {"places.tau_w", &PlaceDetectorParams::tau_w, 1, 1000, "",
       "window: incoherent frames that end a place"},
      {"places.tau_n", &PlaceDetectorParams::tau_n, 0, 1000, "",
       "gap: coherent frames that close the window"},
      {"places.tau_p", &PlaceDetectorParams::tau_p, 1, 100000, "",
       "plenitude: frames a place needs"},
      {"places.tau_gate", &PlaceDetectorParams::tau_gate, 0.0, 1.0, "",
       "a full window ends a place only below this connectivity (0: off)"},
  };
  return kRows;
}

struct PlaceFrame {
  std::span<const float> features;  // dims values
  std::span<const float> payload;   // payload_dims values (averaged, not tested)
  double grey_mean = 128.0;
  double grey_variance = 1000.0;
  uint32_t index = 0;         // position in the stream (a node id, a frame count)
  bool boundary = false;      // a place starts here (the visual connectivity to the last was lost)
  double connectivity = 0.0;  // to the last frames, in [0, 1] (place_learner.h); 0: not measured
};

struct DetectedPlace {
  uint32_t first = 0, last = 0;  // frame indices, inclusive
  int frames = 0;
  std::vector<float> mean;          // dims
  std::vector<float> payload_mean;  // payload_dims
};

class PlaceDetector {
 public:
  explicit PlaceDetector(const PlaceDetectorParams& params);
  // Feeds one frame; true when a place ended with it (then *out holds the place).
  bool Add(const PlaceFrame& frame, DetectedPlace* out);
  // The end of the stream: the open place (window frames included), if it has tau_p frames.
  bool Flush(DetectedPlace* out);

  int uninformative() const { return uninformative_; }
  int unassigned() const { return unassigned_; }  // frames of places below plenitude
  const PlaceDetectorParams& params() const { return params_; }

 private:
  // A run of frames: the place being collected or the window.
  struct Run {
    std::vector<double> sum, payload_sum;
    int frames = 0;
    uint32_t first = 0, last = 0;
    void Clear();
    void Add(const PlaceFrame& f);
    void Absorb(const Run& other);
  };
  double DistanceToReference(std::span<const float> f) const;
  double DistanceToPlaceMean(std::span<const float> f) const;
  bool WindowNearPlace() const;
  bool Emit(const Run& run, DetectedPlace* out);

  PlaceDetectorParams params_;
  Run place_, window_;
  std::vector<float> reference_;
  int gap_ = 0;
  bool boundary_waits_ = false;       // a boundary fell on an uninformative frame
  double window_connectivity_ = 0.0;  // the window's first frame's
  int uninformative_ = 0, unassigned_ = 0;
};

}  // namespace toponav::algorithms
