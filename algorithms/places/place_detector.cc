#include "algorithms/places/place_detector.h"

#include "algorithms/places/feature_distance.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

void PlaceDetector::Run::Clear() {
  std::fill(sum.begin(), sum.end(), 0.0);
  std::fill(payload_sum.begin(), payload_sum.end(), 0.0);
  frames = 0;
}

void PlaceDetector::Run::Add(const PlaceFrame& f) {
  for (size_t i = 0; i < sum.size(); ++i) sum[i] += f.features[i];
  for (size_t i = 0; i < payload_sum.size(); ++i) payload_sum[i] += f.payload[i];
  if (frames == 0) first = f.index;
  last = f.index;
  ++frames;
}

void PlaceDetector::Run::Absorb(const Run& other) {
  if (other.frames == 0) return;
  for (size_t i = 0; i < sum.size(); ++i) sum[i] += other.sum[i];
  for (size_t i = 0; i < payload_sum.size(); ++i) payload_sum[i] += other.payload_sum[i];
  if (frames == 0) first = other.first;
  first = std::min(first, other.first);
  last = std::max(last, other.last);
  frames += other.frames;
}

PlaceDetector::PlaceDetector(const PlaceDetectorParams& params) : params_(params) {
  const size_t d = static_cast<size_t>(std::max(0, params_.dims));
  const size_t pd = static_cast<size_t>(std::max(0, params_.payload_dims));
  place_.sum.assign(d, 0.0);
  window_.sum.assign(d, 0.0);
  place_.payload_sum.assign(pd, 0.0);
  window_.payload_sum.assign(pd, 0.0);
  reference_.assign(d, 0.0f);
}

double PlaceDetector::DistanceToReference(std::span<const float> f) const {
  return FeatureDistance(f, reference_);
}

double PlaceDetector::DistanceToPlaceMean(std::span<const float> f) const {
  double s = 0.0;
  for (size_t i = 0; i < place_.sum.size(); ++i) {
    const double d = static_cast<double>(f[i]) - place_.sum[i] / place_.frames;
    s += d * d;
  }
  return std::sqrt(s);
}

bool PlaceDetector::Emit(const Run& run, DetectedPlace* out) {
  if (run.frames < params_.tau_p) {
    unassigned_ += run.frames;
    return false;
  }
  out->first = run.first;
  out->last = run.last;
  out->frames = run.frames;
  out->mean.resize(run.sum.size());  // no allocation once the caller's buffer has dims
  for (size_t i = 0; i < run.sum.size(); ++i)
    out->mean[i] = static_cast<float>(run.sum[i] / run.frames);
  out->payload_mean.resize(run.payload_sum.size());
  for (size_t i = 0; i < run.payload_sum.size(); ++i)
    out->payload_mean[i] = static_cast<float>(run.payload_sum[i] / run.frames);
  return true;
}

bool PlaceDetector::Add(const PlaceFrame& frame, DetectedPlace* out) {
  if (frame.features.size() != reference_.size() ||
      frame.payload.size() != place_.payload_sum.size()) {
    return false;
  }
  if (!(frame.grey_mean >= params_.min_mean && frame.grey_mean <= params_.max_mean &&
        frame.grey_variance >= params_.min_variance)) {
    ++uninformative_;
    boundary_waits_ = boundary_waits_ || frame.boundary;
    return false;
  }
  const std::span<const float> f = frame.features;
  if ((frame.boundary || boundary_waits_) && place_.frames > 0) {
    boundary_waits_ = false;
    place_.Absorb(window_);
    window_.Clear();
    const bool detected = Emit(place_, out);
    place_.Clear();
    place_.Add(frame);
    std::copy(f.begin(), f.end(), reference_.begin());
    return detected;
  }
  boundary_waits_ = false;
  if (place_.frames == 0) {
    place_.Add(frame);
    std::copy(f.begin(), f.end(), reference_.begin());
    return false;
  }
  const bool coherent = DistanceToReference(f) <= params_.tau_c &&
                        (params_.tau_m <= 0.0 || DistanceToPlaceMean(f) <= params_.tau_m);
  if (window_.frames == 0) {
    if (coherent) {
      place_.Add(frame);
      std::copy(f.begin(), f.end(), reference_.begin());
      return false;
    }
    gap_ = 0;
  } else if (coherent && ++gap_ > params_.tau_n) {
    // A transient, not a new place: the window's frames join the place.
    place_.Absorb(window_);
    window_.Clear();
    place_.Add(frame);
    std::copy(f.begin(), f.end(), reference_.begin());
    return false;
  }
  if (window_.frames == 0) window_connectivity_ = frame.connectivity;
  window_.Add(frame);
  if (window_.frames < params_.tau_w) return false;
  // The window is full, yet a transient after all: the robot still sees the place the window
  // began in (tau_gate: a change of look within one space, a wall painted otherwise, a view down
  // a corridor), or the window's mean is still near the place's (tau_m).
  if ((params_.tau_gate > 0.0 && window_connectivity_ >= params_.tau_gate) ||
      (params_.tau_m > 0.0 && WindowNearPlace())) {
    place_.Absorb(window_);
    window_.Clear();
    std::copy(f.begin(), f.end(), reference_.begin());
    return false;
  }
  // The place ended where the window began.
  const bool detected = Emit(place_, out);
  std::swap(place_, window_);
  window_.Clear();
  std::copy(f.begin(), f.end(), reference_.begin());
  return detected;
}

bool PlaceDetector::WindowNearPlace() const {
  double s = 0.0;
  for (size_t i = 0; i < place_.sum.size(); ++i) {
    const double d = window_.sum[i] / window_.frames - place_.sum[i] / place_.frames;
    s += d * d;
  }
  return std::sqrt(s) <= params_.tau_m;
}

bool PlaceDetector::Flush(DetectedPlace* out) {
  place_.Absorb(window_);
  window_.Clear();
  const bool detected = place_.frames > 0 && Emit(place_, out);
  place_.Clear();
  gap_ = 0;
  boundary_waits_ = false;
  return detected;
}

}  // namespace toponav::algorithms
