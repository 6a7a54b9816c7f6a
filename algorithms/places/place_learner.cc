#include "algorithms/places/place_learner.h"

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
      payload_(static_cast<size_t>(params_.memory.dims)) {}

void PlaceLearner::Features(const AppearanceDescriptor& camera, std::span<const float> depths_m) {
  scratch_.resize(depths_m.size());
  PlaceFeatures(params_.detect_features, camera, depths_m, scratch_, detect_);
  PlaceFeatures(params_.memory_features, camera, depths_m, scratch_, payload_);
}

bool PlaceLearner::Add(const AppearanceDescriptor& camera, std::span<const float> depths_m,
                       uint32_t index, LearnedPlace* out) {
  Features(camera, depths_m);
  PlaceFrame frame;
  frame.features = detect_;
  frame.payload = payload_;
  frame.index = index;
  if (!detector_.Add(frame, &place_)) return false;
  *out = TakePlace(place_, &memory_);
  return true;
}

bool PlaceLearner::Flush(LearnedPlace* out) {
  if (!detector_.Flush(&place_)) return false;
  *out = TakePlace(place_, &memory_);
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
