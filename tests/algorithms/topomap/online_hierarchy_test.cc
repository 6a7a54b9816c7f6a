#include "algorithms/topomap/online_hierarchy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/topomap/shortest_path.h"
#include "exec/rng.h"

namespace toponav::algorithms {
namespace {

// A robot mapping a floor of rooms: a 12 x 9 grid of nodes (0.5 m apart, random symmetric
// costs), each 3 x 3 block a room, handed over one room at a time in a snake order, each with
// its edges to the rooms mapped before it.
struct Floor {
  static constexpr int kW = 12, kH = 9, kBlock = 3;
  std::vector<int32_t> online_id = std::vector<int32_t>(kW * kH, -1);
  std::vector<Pose2d> positions;
  std::vector<OnlineEdge> edges;  // all of them, in online ids
  exec::Rng rng{5};

  // Hands room (bx, by) to `h` as place `place`; returns how it grew.
  OnlineHierarchy::Grew AddRoom(OnlineHierarchy* h, int bx, int by, int32_t place) {
    std::vector<Pose2d> pos;
    std::vector<int32_t> places;
    std::vector<OnlineEdge> new_edges;
    const int32_t first = h->nodes();
    for (int y = by * kBlock; y < (by + 1) * kBlock; ++y) {
      for (int x = bx * kBlock; x < (bx + 1) * kBlock; ++x) {
        online_id[static_cast<size_t>(y * kW + x)] = first + static_cast<int32_t>(pos.size());
        pos.push_back({0.5 * x, 0.5 * y, 0.0});
        places.push_back(place);
      }
    }
    for (int y = by * kBlock; y < (by + 1) * kBlock; ++y) {
      for (int x = bx * kBlock; x < (bx + 1) * kBlock; ++x) {
        for (const auto& [nx, ny] :
             {std::pair{x - 1, y}, std::pair{x + 1, y}, std::pair{x, y - 1}, std::pair{x, y + 1}}) {
          if (nx < 0 || ny < 0 || nx >= kW || ny >= kH) continue;
          const int32_t a = online_id[static_cast<size_t>(y * kW + x)];
          const int32_t b = online_id[static_cast<size_t>(ny * kW + nx)];
          // Each edge once: to an older node, or inside the room from the lower id.
          if (b < 0 || (b >= first && b < a)) continue;
          new_edges.push_back({a, b, rng.Uniform(0.5, 2.0)});
        }
      }
    }
    edges.insert(edges.end(), new_edges.begin(), new_edges.end());
    positions.insert(positions.end(), pos.begin(), pos.end());
    return h->Add(pos, places, new_edges);
  }

  // The largest relative gap (summation order aside: 1e-16) between the hierarchy's cost and a flat
  // Dijkstra's, over pairs.
  double MaxGap(OnlineHierarchy* h, int pairs) {
    std::vector<Arc> arcs;
    for (const OnlineEdge& e : edges) {
      arcs.push_back({e.a, e.b, e.cost});
      arcs.push_back({e.b, e.a, e.cost});
    }
    const Graph flat(h->nodes(), arcs);
    ShortestPathSearch search(flat);
    exec::Rng pick(9);
    double worst = 0.0;
    for (int q = 0; q < pairs; ++q) {
      const auto s = static_cast<int32_t>(pick.NextU64() % static_cast<uint64_t>(h->nodes()));
      const auto t = static_cast<int32_t>(pick.NextU64() % static_cast<uint64_t>(h->nodes()));
      const PathResult d = search.Dijkstra(s, t);
      const double c = h->Cost(s, t);
      if (!d.found) {
        EXPECT_FALSE(std::isfinite(c));
        continue;
      }
      worst = std::max(worst, std::abs(c - d.cost) / std::max(d.cost, 1e-9));
      const HierPath p = h->Path(s, t);
      EXPECT_TRUE(p.found);
      EXPECT_NEAR(p.cost, d.cost, 1e-9 * std::max(1.0, d.cost));
    }
    return worst;
  }
};

TEST(OnlineHierarchyTest, EachNewRoomIsAddedInPlaceAndRoutesStayExact) {
  Floor f;
  OnlineHierarchy h;
  int32_t place = 0;
  for (int by = 0; by < Floor::kH / Floor::kBlock; ++by) {
    for (int i = 0; i < Floor::kW / Floor::kBlock; ++i) {
      const int bx = by % 2 == 0 ? i : Floor::kW / Floor::kBlock - 1 - i;
      const OnlineHierarchy::Grew grew = f.AddRoom(&h, bx, by, place);
      EXPECT_EQ(grew,
                place == 0 ? OnlineHierarchy::Grew::kRebuilt : OnlineHierarchy::Grew::kInPlace)
          << "room " << place;
      ++place;
      EXPECT_LT(f.MaxGap(&h, 60), 1e-12) << "after room " << place;
    }
  }
  EXPECT_EQ(h.places(), 12);
  EXPECT_EQ(h.places_added_in_place(), 11);
  EXPECT_EQ(h.rebuilds(), 1);
  ASSERT_NE(h.slink(), nullptr);
  EXPECT_GE(h.levels(), 2);  // the SLINK levels grew with the places
  EXPECT_LT(f.MaxGap(&h, 400), 1e-12);

  // The same map built at once has the same SLINK levels: growing in place is no approximation.
  OnlineHierarchy whole;
  ASSERT_EQ(whole.Add(f.positions, h.place_of(), f.edges), OnlineHierarchy::Grew::kRebuilt);
  EXPECT_EQ(whole.slink()->levels(), h.slink()->levels());
}

TEST(OnlineHierarchyTest, ARevisitedPlaceOrALoopBetweenOldNodesRebuildsAndStaysExact) {
  Floor f;
  OnlineHierarchy h;
  f.AddRoom(&h, 0, 0, 0);
  f.AddRoom(&h, 1, 0, 1);
  // A room recognized as place 0 (a revisit): its nodes join an old place.
  EXPECT_EQ(f.AddRoom(&h, 1, 1, 0), OnlineHierarchy::Grew::kRebuilt);
  EXPECT_LT(f.MaxGap(&h, 200), 1e-12);
  // A loop closed between two old nodes.
  const OnlineEdge loop{0, h.nodes() - 1, 0.1};
  f.edges.push_back(loop);
  EXPECT_EQ(h.Add({}, {}, std::span<const OnlineEdge>(&loop, 1)), OnlineHierarchy::Grew::kRebuilt);
  EXPECT_LT(f.MaxGap(&h, 200), 1e-12);
  EXPECT_NEAR(h.Cost(0, h.nodes() - 1), 0.1, 1e-12);
  EXPECT_EQ(h.rebuilds(), 3);
}

TEST(OnlineHierarchyTest, RejectsAPlaceOutOfOrderOrAnEdgeToNoNode) {
  OnlineHierarchy h;
  const Pose2d p{0.0, 0.0, 0.0};
  const int32_t skip = 1;  // the first place must be 0
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&skip, 1), {}),
            OnlineHierarchy::Grew::kRejected);
  const OnlineEdge dangling{0, 5, 1.0};
  const int32_t zero = 0;
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&zero, 1),
                  std::span<const OnlineEdge>(&dangling, 1)),
            OnlineHierarchy::Grew::kRejected);
  const OnlineEdge nan_cost{0, 0, std::nan("")};
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&zero, 1),
                  std::span<const OnlineEdge>(&nan_cost, 1)),
            OnlineHierarchy::Grew::kRejected);
  EXPECT_EQ(h.nodes(), 0);
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&zero, 1), {}),
            OnlineHierarchy::Grew::kRebuilt);
  EXPECT_EQ(h.places(), 1);
  EXPECT_EQ(h.Cost(0, 0), 0.0);
}

}  // namespace
}  // namespace toponav::algorithms
