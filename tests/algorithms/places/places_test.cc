// Place detection and the place memory (thesis appendix D): the detector's tests on synthetic
// appearance streams, the memory's SLINK against the minimum spanning tree it must equal, and
// recognition's threshold (eq. D.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "algorithms/geometry/room_map.h"
#include "algorithms/places/place_detector.h"
#include "algorithms/places/place_memory.h"
#include "tests/support/alloc_counter.h"

namespace toponav::algorithms {
namespace {

constexpr int kDims = 3;

// A stream of frames: `count` frames around `centre` with Gaussian noise of `noise`.
struct Stream {
  std::vector<std::vector<float>> frames;
  std::mt19937 rng{7};
  void Add(int count, float centre, float noise) {
    std::normal_distribution<float> n(0.0f, noise);
    for (int i = 0; i < count; ++i) frames.push_back({centre + n(rng), centre + n(rng), n(rng)});
  }
};

PlaceDetectorParams Params() {
  PlaceDetectorParams p;
  p.dims = kDims;
  p.tau_c = 0.5;
  p.tau_m = 0.0;  // the mean test off (TheMeanTestCatchesAGradualDrift... turns it on)
  p.tau_w = 3;
  p.tau_n = 1;
  p.tau_p = 4;
  return p;
}

std::vector<DetectedPlace> Detect(PlaceDetector* d, const Stream& s,
                                  std::vector<double> means = {}) {
  std::vector<DetectedPlace> out;
  DetectedPlace p;
  for (size_t k = 0; k < s.frames.size(); ++k) {
    PlaceFrame f{
        s.frames[k], {}, k < means.size() ? means[k] : 128.0, 1000.0, static_cast<uint32_t>(k)};
    if (d->Add(f, &p)) out.push_back(p);
  }
  if (d->Flush(&p)) out.push_back(p);
  return out;
}

TEST(PlaceDetectorTest, EachRunOfCoherentFramesIsOnePlaceStartingWhereTheChangeWas) {
  Stream s;
  s.Add(12, 0.0f, 0.05f);
  s.Add(10, 2.0f, 0.05f);
  s.Add(9, 4.0f, 0.05f);
  PlaceDetector d(Params());
  const std::vector<DetectedPlace> places = Detect(&d, s);
  ASSERT_EQ(places.size(), 3u);
  EXPECT_EQ(places[0].first, 0u);
  EXPECT_EQ(places[0].last, 11u);
  EXPECT_EQ(places[1].first, 12u);
  EXPECT_EQ(places[1].last, 21u);
  EXPECT_EQ(places[2].first, 22u);
  EXPECT_EQ(places[2].frames, 9);
  EXPECT_NEAR(places[1].mean[0], 2.0f, 0.05f);
}

TEST(PlaceDetectorTest, AShortIncoherentRunIsATransientNotAPlace) {
  Stream s;
  s.Add(10, 0.0f, 0.05f);
  s.Add(1, 3.0f, 0.05f);  // a glance through a door: then tau_n + 1 coherent frames
  s.Add(10, 0.0f, 0.05f);
  PlaceDetector d(Params());
  const std::vector<DetectedPlace> places = Detect(&d, s);
  ASSERT_EQ(places.size(), 1u);
  EXPECT_EQ(places[0].frames, 21);
}

TEST(PlaceDetectorTest, APlaceBelowPlenitudeIsNotDetected) {
  Stream s;
  s.Add(10, 0.0f, 0.05f);
  s.Add(3, 2.0f, 0.05f);  // fills the window (3) but has fewer than tau_p (4) frames
  s.Add(10, 4.0f, 0.05f);
  PlaceDetector d(Params());
  const std::vector<DetectedPlace> places = Detect(&d, s);
  ASSERT_EQ(places.size(), 2u);
  EXPECT_EQ(places[1].first, 13u);
  EXPECT_EQ(d.unassigned(), 3);
}

TEST(PlaceDetectorTest, UninformativeFramesNeitherExtendNorEndAPlace) {
  Stream s;
  s.Add(10, 0.0f, 0.05f);
  s.Add(5, 9.0f, 0.05f);  // dark frames: would be a new place if they counted
  s.Add(10, 0.0f, 0.05f);
  std::vector<double> means(25, 128.0);
  for (int k = 10; k < 15; ++k) means[static_cast<size_t>(k)] = 3.0;  // below min_mean
  PlaceDetector d(Params());
  const std::vector<DetectedPlace> places = Detect(&d, s, means);
  ASSERT_EQ(places.size(), 1u);
  EXPECT_EQ(places[0].frames, 20);
  EXPECT_EQ(d.uninformative(), 5);
}

// The payload (the place memory's features) is averaged over the place's own frames: not over
// the uninformative ones inside its span.
TEST(PlaceDetectorTest, ThePayloadIsAveragedOverThePlacesOwnFrames) {
  PlaceDetectorParams p = Params();
  p.payload_dims = 1;
  PlaceDetector d(p);
  DetectedPlace out;
  const std::vector<float> f{0.0f, 0.0f, 0.0f};
  for (uint32_t k = 0; k < 10; ++k) {
    const std::vector<float> payload{k == 4 ? 100.0f : 1.0f};
    d.Add({f, payload, k == 4 ? 3.0 : 128.0, 1000.0, k}, &out);  // frame 4 is dark
  }
  ASSERT_TRUE(d.Flush(&out));
  EXPECT_EQ(out.frames, 9);
  ASSERT_EQ(out.payload_mean.size(), 1u);
  EXPECT_FLOAT_EQ(out.payload_mean[0], 1.0f);
}

TEST(PlaceDetectorTest, TheMeanTestCatchesAGradualDriftThatNoSingleStepShows) {
  Stream s;
  for (int k = 0; k < 40; ++k)
    s.frames.push_back({0.1f * static_cast<float>(k), 0.0f, 0.0f});  // steps of 0.1
  PlaceDetectorParams p = Params();
  PlaceDetector without(p);
  EXPECT_EQ(Detect(&without, s).size(), 1u);
  p.tau_m = 1.0;
  PlaceDetector with(p);
  EXPECT_GT(Detect(&with, s).size(), 1u);
}

// The gate (tau_gate): a change of look while the laser still sees the place is no new place.
TEST(PlaceDetectorTest, ALookThatChangesWhereTheLaserStillSeesThePlaceIsNoNewPlace) {
  Stream s;
  s.Add(12, 0.0f, 0.05f);
  s.Add(10, 2.0f, 0.05f);
  auto run = [&](double window_connectivity) {
    PlaceDetectorParams params = Params();
    params.tau_gate = 0.8;
    PlaceDetector d(params);
    std::vector<DetectedPlace> out;
    DetectedPlace p;
    for (size_t k = 0; k < s.frames.size(); ++k) {
      PlaceFrame f{s.frames[k], {}, 128.0, 1000.0, static_cast<uint32_t>(k)};
      f.connectivity = k == 12 ? window_connectivity : 0.95;
      if (d.Add(f, &p)) out.push_back(p);
    }
    if (d.Flush(&p)) out.push_back(p);
    return out;
  };
  const std::vector<DetectedPlace> seen = run(0.9), lost = run(0.3);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].frames, 22);
  ASSERT_EQ(lost.size(), 2u);  // the change began where the laser lost the place
  EXPECT_EQ(lost[1].first, 12u);
}

TEST(PlaceDetectorTest, AddingFramesAllocatesNothing) {
  Stream s;
  s.Add(30, 0.0f, 0.05f);
  s.Add(30, 2.0f, 0.05f);
  PlaceDetector d(Params());
  DetectedPlace p;
  p.mean.reserve(kDims);
  int64_t allocations = 0;
  int detected = 0;
  {
    testing::ScopedAllocationCount count;
    for (size_t k = 0; k < s.frames.size(); ++k)
      detected += d.Add({s.frames[k], {}, 128.0, 1000.0, static_cast<uint32_t>(k)}, &p);
    allocations = count.count();
  }
  EXPECT_EQ(detected, 1);
  EXPECT_EQ(allocations, 0);
}

// Single-link merge heights are the minimum spanning tree's edge weights (Gower and Ross 1969).
std::vector<double> MstWeights(const std::vector<std::vector<float>>& pts) {
  const size_t n = pts.size();
  std::vector<double> best(n, 1e300), out;
  std::vector<bool> in(n, false);
  best[0] = 0.0;
  for (size_t it = 0; it < n; ++it) {
    size_t u = n;
    for (size_t i = 0; i < n; ++i)
      if (!in[i] && (u == n || best[i] < best[u])) u = i;
    in[u] = true;
    if (it > 0) out.push_back(best[u]);
    for (size_t v = 0; v < n; ++v) {
      double d = 0.0;
      for (int k = 0; k < kDims; ++k) d += std::pow(pts[u][k] - pts[v][k], 2);
      best[v] = std::min(best[v], std::sqrt(d));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> MergeHeights(const PlaceMemory& m) {
  std::vector<double> h;
  for (size_t k = m.size(); k < m.tree().size(); ++k) h.push_back(m.tree()[k].height);
  return h;
}

TEST(PlaceMemoryTest, SlinkMergeHeightsAreTheMinimumSpanningTreeInAnyInsertionOrder) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 10.0f);
  std::vector<std::vector<float>> pts(40);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  const std::vector<double> mst = MstWeights(pts);
  for (int order = 0; order < 3; ++order) {
    std::vector<size_t> idx(pts.size());
    std::iota(idx.begin(), idx.end(), size_t{0});
    std::shuffle(idx.begin(), idx.end(), rng);
    PlaceMemory m({kDims, 1.0, 64});
    for (size_t i : idx) m.Learn(pts[i], 1);
    const std::vector<double> h = MergeHeights(m);
    ASSERT_EQ(h.size(), mst.size());
    for (size_t i = 0; i < h.size(); ++i) EXPECT_NEAR(h[i], mst[i], 1e-5) << i;
    EXPECT_NEAR(m.tree()[static_cast<size_t>(m.root())].height, mst.back(), 1e-5);
  }
}

TEST(PlaceMemoryTest, RecognitionDescendsToTheNearestPlaceOnlyWithinTauR) {
  PlaceMemory m({kDims, 0.5, 16});
  m.Learn(std::vector<float>{0, 0, 0}, 5);
  m.Learn(std::vector<float>{3, 0, 0}, 5);
  m.Learn(std::vector<float>{3, 3, 0}, 5);
  m.Learn(std::vector<float>{10, 10, 10}, 5);
  const Recognition near = m.Recognize(std::vector<float>{3.2f, 2.9f, 0.1f});
  EXPECT_EQ(near.place, 2);
  EXPECT_GE(near.levels, 2);  // went down more than one level of the dendrogram
  EXPECT_LT(near.cost, 0.5);
  const Recognition far = m.Recognize(std::vector<float>{1.5f, 0, 0});  // 1.5 from two places
  EXPECT_EQ(far.place, -1);
  EXPECT_GT(far.cost, 0.5);
}

TEST(PlaceMemoryTest, ARecognizedPlaceIsUpdatedNotLearnedTwice) {
  PlaceMemory m({kDims, 0.5, 16});
  m.Learn(std::vector<float>{0, 0, 0}, 4);
  m.Learn(std::vector<float>{5, 0, 0}, 4);
  const std::vector<float> again{0.4f, 0, 0};
  const Recognition r = m.Recognize(again);
  ASSERT_EQ(r.place, 0);
  m.Update(r.place, again, 4);
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.frames(0), 8);
  EXPECT_NEAR(m.mean(0)[0], 0.2f, 1e-6);
  EXPECT_NEAR(MergeHeights(m)[0], 4.8, 1e-5);  // the dendrogram follows the moved mean
}

TEST(RoomMapTest, PointsFallInTheirPolygonAndOverlapsAreMeasured) {
  RoomMap map({{"a", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}},
               {"b", {{4, 0}, {8, 0}, {8, 3}, {4, 3}}},
               {"c", {{7, 2}, {9, 2}, {9, 4}, {7, 4}}}});
  EXPECT_EQ(map.RoomAt(1.0, 1.0), 0);
  EXPECT_EQ(map.RoomAt(5.0, 1.0), 1);
  EXPECT_EQ(map.RoomAt(8.5, 3.5), 2);
  EXPECT_EQ(map.RoomAt(-1.0, 1.0), -1);
  // a and b share a wall (no area); b and c share 1 m x 1 m.
  ASSERT_EQ(map.overlaps().size(), 1u);
  EXPECT_EQ(map.overlaps()[0].a, 1);
  EXPECT_EQ(map.overlaps()[0].b, 2);
  EXPECT_NEAR(map.overlaps()[0].area_m2, 1.0, 0.05);
}

}  // namespace
}  // namespace toponav::algorithms
