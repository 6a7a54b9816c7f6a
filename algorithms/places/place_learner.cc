#include "algorithms/places/place_learner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/places/feature_distance.h"

namespace toponav::algorithms {
namespace {

PlaceLearnerParams WithDims(PlaceLearnerParams p) {
  p.detector.dims = PlaceFeatureDims(p.detect_features);
  p.memory.dims = PlaceFeatureDims(p.memory_features);
  p.detector.payload_dims = p.memory.dims;
  return p;
}

}  // namespace

PlaceLearner::PlaceLearner(const PlaceLearnerParams& params)
    : params_(WithDims(params)),
      detector_(params_.detector),
      memory_(params_.memory),
      detect_(static_cast<size_t>(params_.detector.dims)),
      payload_(static_cast<size_t>(params_.memory.dims)),
      recent_(static_cast<size_t>(std::max(1, params_.boundary.frames))) {}

void PlaceLearner::Features(const AppearanceDescriptor& camera, std::span<const float> depths_m) {
  scratch_.resize(depths_m.size());
  PlaceFeatures(params_.detect_features, camera, depths_m, scratch_, detect_);
  PlaceFeatures(params_.memory_features, camera, depths_m, scratch_, payload_);
}

bool PlaceLearner::Add(const AppearanceDescriptor& camera, std::span<const float> depths_m,
                       const FramePose& pose, uint32_t index, LearnedPlace* out) {
  if (!Detect(camera, depths_m, pose, index)) return false;
  *out = TakeDetected();
  return true;
}

bool PlaceLearner::Detect(const AppearanceDescriptor& camera, std::span<const float> depths_m,
                          const FramePose& pose, uint32_t index) {
  Features(camera, depths_m);
  if (params_.boundary.tau_v <= 0.0) {
    PlaceFrame frame;
    frame.features = detect_;
    frame.payload = payload_;
    frame.index = index;
    return detector_.Add(frame, &place_);
  }
  bool candidate = false, confirms = false;
  TestConnectivity(depths_m, pose, &candidate, &confirms);
  const bool ended = has_pending_ && FeedPending(pending_candidate_ && confirms);
  // This frame waits for the next one.
  pending_detect_.assign(detect_.begin(), detect_.end());
  pending_payload_.assign(payload_.begin(), payload_.end());
  pending_index_ = index;
  pending_candidate_ = candidate;
  pending_connectivity_ = connectivity_;
  has_pending_ = true;
  return ended;
}

void PlaceLearner::TestConnectivity(std::span<const float> depths_m, const FramePose& pose,
                                    bool* candidate, bool* confirms) {
  const VisibilityBoundaryParams& b = params_.boundary;
  // This frame's view and returns, projected once.
  here_.pose = pose;
  here_.depths_m.assign(depths_m.begin(), depths_m.end());
  here_.xs.resize(depths_m.size());
  here_.ys.resize(depths_m.size());
  auto view_of = [](const View& v) { return DepthView{v.pose.pose, v.depths_m, v.pose.bin0_rad}; };
  auto returns_x = [](const View& v) { return std::span<const float>(v.xs.data(), v.returns); };
  auto returns_y = [](const View& v) { return std::span<const float>(v.ys.data(), v.returns); };
  here_.returns = ViewReturns(view_of(here_), b.connectivity, here_.xs, here_.ys);
  double best = -std::numeric_limits<double>::infinity(), best_before = best;
  const size_t ring = recent_.size();
  for (size_t j = 1; j <= recent_count_; ++j) {
    const View& v = recent_[(recent_head_ + ring - (j - 1)) % ring];
    const double c = std::min(
        VisibilityOfReturns(returns_x(here_), returns_y(here_), view_of(v), b.connectivity),
        VisibilityOfReturns(returns_x(v), returns_y(v), view_of(here_), b.connectivity));
    best = std::max(best, c);
    if (j >= 2) best_before = std::max(best_before, c);
  }
  // The previous frame's features are the pending frame's (none before the first frame).
  const double step =
      pending_detect_.size() == detect_.size() ? FeatureDistance(detect_, pending_detect_) : 0.0;
  connectivity_ = recent_count_ > 0 ? best : 1.0;
  *candidate = recent_count_ > 0 && best - b.w_step * step < b.tau_v;
  *confirms = recent_count_ < 2 || best_before < b.tau_v + b.confirm;
  recent_head_ = (recent_head_ + 1) % ring;
  std::swap(recent_[recent_head_], here_);  // the oldest view's buffers serve the next frame
  recent_count_ = std::min(recent_count_ + 1, ring);
}

bool PlaceLearner::FeedPending(bool boundary) {
  PlaceFrame frame;
  frame.features = pending_detect_;
  frame.payload = pending_payload_;
  frame.index = pending_index_;
  frame.boundary = boundary;
  frame.connectivity = pending_connectivity_;
  return detector_.Add(frame, &place_);
}

bool PlaceLearner::Flush(LearnedPlace* out) {
  if (has_pending_) {
    has_pending_ = false;
    if (FeedPending(pending_candidate_)) {
      *out = TakeDetected();
      return true;
    }
  }
  if (!detector_.Flush(&place_)) return false;
  *out = TakeDetected();
  return true;
}

LearnedPlace TakePlace(const DetectedPlace& place, PlaceMemory* memory) {
  LearnedPlace learned;
  learned.first = place.first;
  learned.last = place.last;
  const Recognition r = memory->Recognize(place.payload_mean);
  if (r.place >= 0) {
    memory->Update(r.place, place.payload_mean, place.frames);
    learned.entry = r.place;
    learned.recognized = true;
  } else {
    learned.entry = memory->Learn(place.payload_mean, place.frames);
  }
  return learned;
}

int32_t PlaceLearner::LearnFrame(const AppearanceDescriptor& camera,
                                 std::span<const float> depths_m, int frames) {
  Features(camera, depths_m);
  return memory_.Learn(payload_, frames);
}

}  // namespace toponav::algorithms
