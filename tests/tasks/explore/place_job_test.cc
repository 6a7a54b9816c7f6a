#include "tasks/explore/place_job.h"

#include <gtest/gtest.h>

#include <cmath>

namespace toponav::tasks {
namespace {

using algorithms::AppearanceDescriptor;
using algorithms::kBubbleBins;
using algorithms::Pose2d;

// A stream through three rooms, A, B and A again, 12 frames each (36 frames), told apart by the
// camera's mean grey I(0, 0) and its spread I(0, 1); a map node every third frame, each reached
// from the one before.
struct Walk {
  static constexpr int kFrames = 36, kEvery = 3;
  std::vector<AppearanceDescriptor> desc = std::vector<AppearanceDescriptor>(kFrames);
  std::vector<std::array<float, kBubbleBins>> depths =
      std::vector<std::array<float, kBubbleBins>>(kFrames);
  std::vector<Pose2d> poses = std::vector<Pose2d>(kFrames);
  std::vector<int32_t> node_frame;
  algorithms::ExploredMap map{algorithms::ExploredMapParams{}};

  Walk() {
    for (int f = 0; f < kFrames; ++f) {
      const bool room_b = f >= 12 && f < 24;
      desc[static_cast<size_t>(f)][0] = room_b ? 400.0 : 50.0;
      desc[static_cast<size_t>(f)][1] = room_b ? 30.0 : 5.0;
      depths[static_cast<size_t>(f)].fill(2.0f);
      poses[static_cast<size_t>(f)] = Pose2d{0.5 * f / kEvery, 0.0, 0.0};
    }
  }
  static bool RoomB(int node) { return node * kEvery >= 12 && node * kEvery < 24; }
  // Adds the nodes recorded before frame `frames`.
  void AddNodesBefore(int frames) {
    std::vector<float> xs, ys;  // a round room, 2 m all around
    for (int i = 0; i < 360; ++i) {
      xs.push_back(static_cast<float>(2.0 * std::cos(i * M_PI / 180.0)));
      ys.push_back(static_cast<float>(2.0 * std::sin(i * M_PI / 180.0)));
    }
    while (static_cast<int>(node_frame.size()) * kEvery < frames) {
      const auto k = static_cast<int32_t>(node_frame.size());
      map.Add(Pose2d{0.5 * k, 0.0, 0.0}, xs, ys, k - 1, static_cast<uint32_t>(k));
      node_frame.push_back(k * kEvery);
    }
  }
};

algorithms::PlaceLearnerParams Params() {
  algorithms::PlaceLearnerParams p;
  p.detect_features.w_laser = 0.0;
  p.memory_features = p.detect_features;
  p.memory_features.harmonics = 2;
  p.detector.tau_c = 0.1;
  p.detector.tau_m = 0.04;
  p.detector.tau_w = 3;
  p.detector.tau_n = 1;
  p.detector.tau_p = 3;
  p.memory.tau_r = 0.5;
  return p;
}

// Whether the stream comes in one hand-off or as the robot records it, the places, the nodes'
// places and the hierarchy are the same: the room visited twice is one place, recognized.
TEST(PlaceJobTest, HandOffsAsTheRobotGoesGiveTheSamePlacesAsOneAtTheEnd) {
  Walk whole;
  whole.AddNodesBefore(Walk::kFrames);
  PlaceJob at_once(Params(), 64, whole.desc, whole.depths, whole.poses);
  at_once.Prepare(Walk::kFrames, whole.map, whole.node_frame, /*last=*/true);
  at_once.Run();

  Walk walk;
  PlaceJob online(Params(), 64, walk.desc, walk.depths, walk.poses);
  walk.AddNodesBefore(10);
  online.Prepare(10, walk.map, walk.node_frame, false);
  online.Run();
  EXPECT_EQ(online.hierarchy().nodes(), 0);  // no place has closed: the nodes wait
  for (int frames : {20, 30}) {
    walk.AddNodesBefore(frames);
    online.Prepare(static_cast<size_t>(frames), walk.map, walk.node_frame, false);
    online.Run();
  }
  EXPECT_GT(online.hierarchy().nodes(), 0);
  walk.AddNodesBefore(Walk::kFrames);
  online.Prepare(Walk::kFrames, walk.map, walk.node_frame, true);
  online.Run();

  for (const PlaceJob* job : {&at_once, &online}) {
    ASSERT_TRUE(job->finished());
    const std::vector<int32_t>& entry = job->node_entry();
    ASSERT_EQ(entry.size(), 12u);
    EXPECT_EQ(job->hierarchy().places(), 2);
    EXPECT_GE(job->recognized(), 1);
    for (int k = 0; k < 12; ++k) {
      EXPECT_EQ(entry[static_cast<size_t>(k)] == entry[4], Walk::RoomB(k)) << "node " << k;
    }
  }
  EXPECT_EQ(online.node_entry(), at_once.node_entry());
  EXPECT_EQ(online.Digest(), at_once.Digest());
  EXPECT_EQ(online.hierarchy().place_of(), at_once.hierarchy().place_of());
  // Room A's second visit added nodes to an old place: a rebuild, not a place added in place.
  EXPECT_GE(online.hierarchy().rebuilds(), 2);
  EXPECT_GE(online.hierarchy().places_added_in_place(), 1);
}

}  // namespace
}  // namespace toponav::tasks
