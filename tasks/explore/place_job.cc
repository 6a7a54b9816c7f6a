#include "tasks/explore/place_job.h"

#include <algorithm>

#include "exec/clock.h"
#include "exec/hash.h"
#include "exec/time.h"

namespace toponav::tasks {

using algorithms::LearnedPlace;
using algorithms::OnlineHierarchy;

PlaceJob::PlaceJob(const algorithms::PlaceLearnerParams& params, size_t max_nodes,
                   std::span<const algorithms::AppearanceDescriptor> frame_descriptors,
                   std::span<const std::array<float, algorithms::kBubbleBins>> frame_depths,
                   std::span<const algorithms::Pose2d> frame_poses)
    : learner_(params),
      frame_desc_(frame_descriptors),
      frame_depths_(frame_depths),
      frame_poses_(frame_poses),
      node_pose_(max_nodes),
      node_parent_(max_nodes, -1),
      node_frame_(max_nodes, -1),
      edges_(max_nodes),
      frame_entry_(frame_descriptors.size(), -1) {}

void PlaceJob::Prepare(size_t frames, const algorithms::ExploredMap& map,
                       std::span<const int32_t> node_frame, bool last) {
  frames_in_ = std::min(frames, frame_desc_.size());
  last_ = last;
  nodes_in_ = std::min(map.complete_nodes(), node_pose_.size());
  for (size_t i = 0; i < nodes_in_; ++i) {
    node_pose_[i] = map.nodes()[i].pose;
    node_parent_[i] = map.nodes()[i].parent;
    node_frame_[i] = i < node_frame.size() ? node_frame[i] : -1;
  }
  edges_in_ = 0;
  for (const algorithms::ExploredEdge& e : map.edges()) {
    if (edges_in_ == edges_.size()) break;
    edges_[edges_in_++] = {static_cast<int32_t>(e.from), static_cast<int32_t>(e.to), e.cost_m};
  }
}

void PlaceJob::Take(const LearnedPlace& place) {
  ++detected_;
  if (place.recognized) ++recognized_;
  taken_.push_back(place);
  closed_frame_ = place.last;
  if (place.entry < 0) return;
  for (uint32_t f = place.first; f <= place.last && f < frame_entry_.size(); ++f)
    frame_entry_[f] = place.entry;
}

int32_t PlaceJob::EntryOf(size_t node, int32_t frame) const {
  const int32_t parent = node_parent_[node];
  const int32_t parent_entry = parent >= 0 && static_cast<size_t>(parent) < node_entry_.size()
                                   ? node_entry_[static_cast<size_t>(parent)]
                                   : (node_entry_.empty() ? -1 : node_entry_.back());
  if (frame < 0) return parent_entry;
  if (frame > closed_frame_) return finished_ ? parent_entry : -2;
  if (frame_entry_[static_cast<size_t>(frame)] >= 0)
    return frame_entry_[static_cast<size_t>(frame)];
  // Between places: the place that follows (taken_ is in stream order).
  for (const LearnedPlace& p : taken_) {
    if (static_cast<int64_t>(p.first) > frame) return p.entry >= 0 ? p.entry : parent_entry;
  }
  return parent_entry;
}

void PlaceJob::PlaceNewNodes() {
  const size_t first = node_entry_.size();
  std::vector<algorithms::Pose2d> positions;
  std::vector<int32_t> places;
  int32_t next_place = hierarchy_.places();  // the hierarchy numbers new places on, in order
  for (size_t i = first; i < nodes_in_; ++i) {
    int32_t entry = EntryOf(i, node_frame_[i]);
    if (entry == -2) break;  // its place has not closed yet
    if (entry < 0) {         // no frame and no parent's place: the first place, once there is one
      if (learner_.memory().size() == 0) break;
      entry = 0;
    }
    node_entry_.push_back(entry);
    if (static_cast<size_t>(entry) >= place_of_entry_.size())
      place_of_entry_.resize(static_cast<size_t>(entry) + 1, -1);
    int32_t& place = place_of_entry_[static_cast<size_t>(entry)];
    if (place < 0) place = next_place++;
    positions.push_back(node_pose_[i]);
    places.push_back(place);
  }
  std::vector<algorithms::Arc> arcs;  // each edge both ways
  const auto placed = static_cast<int32_t>(node_entry_.size());
  while (edges_done_ < edges_in_ &&
         std::max(edges_[edges_done_].from, edges_[edges_done_].to) < placed) {
    const Edge& e = edges_[edges_done_++];
    if (e.from == e.to) continue;
    arcs.push_back({e.from, e.to, e.cost_m});
    arcs.push_back({e.to, e.from, e.cost_m});
  }
  const int32_t places_before = hierarchy_.places();
  const exec::Duration t0 = exec::ThreadCpuNow();
  const OnlineHierarchy::Grew grew = hierarchy_.Add(positions, places, arcs);
  const double us = exec::ToMicroseconds(exec::ThreadCpuNow() - t0);
  const int32_t added = hierarchy_.places() - places_before;
  if (grew == OnlineHierarchy::Grew::kInPlace && added > 0) {
    for (int32_t k = 0; k < added; ++k) in_place_us_.push_back(us / added);
  } else if (grew == OnlineHierarchy::Grew::kRebuilt) {
    rebuild_us_.push_back(us);
  }
}

void PlaceJob::Run() {
  LearnedPlace place;
  for (; frames_done_ < frames_in_; ++frames_done_) {
    const auto f = static_cast<uint32_t>(frames_done_);
    const exec::Duration t0 = exec::ThreadCpuNow();
    const bool ended = learner_.Add(frame_desc_[f], frame_depths_[f],
                                    algorithms::BubbleFramePose(frame_poses_[f]), f, &place);
    detect_us_.push_back(exec::ToMicroseconds(exec::ThreadCpuNow() - t0));
    if (ended) Take(place);
  }
  if (last_ && !finished_) {
    while (learner_.Flush(&place)) Take(place);
    if (learner_.memory().size() == 0 && frames_done_ > 0) {
      // Not one place reached plenitude: the whole stream is one place.
      place.first = 0;
      place.last = static_cast<uint32_t>(frames_done_ - 1);
      place.entry =
          learner_.LearnFrame(frame_desc_[0], frame_depths_[0], static_cast<int>(frames_done_));
      place.recognized = false;
      Take(place);
    }
    finished_ = true;
  }
  PlaceNewNodes();
}

uint64_t PlaceJob::Digest() const {
  exec::Hasher h;
  h.Add(static_cast<int64_t>(hierarchy_.nodes()));
  for (int32_t p : hierarchy_.place_of()) h.Add(p);
  if (const algorithms::SlinkHierarchy* s = hierarchy_.slink(); s != nullptr) {
    for (const std::vector<int32_t>& level : s->levels()) {
      for (int32_t c : level) h.Add(c);
    }
  }
  return h.digest();
}

}  // namespace toponav::tasks
