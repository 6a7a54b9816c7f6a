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
  std::vector<Arc> arcs;  // all of them, in online ids (each edge both ways)
  exec::Rng rng{5};

  // Hands room (bx, by) to `h` as place `place`; returns how it grew.
  OnlineHierarchy::Grew AddRoom(OnlineHierarchy* h, int bx, int by, int32_t place) {
    std::vector<Pose2d> pos;
    std::vector<int32_t> places;
    std::vector<Arc> new_arcs;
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
          const double cost = rng.Uniform(0.5, 2.0);
          new_arcs.push_back({a, b, cost});
          new_arcs.push_back({b, a, cost});
        }
      }
    }
    arcs.insert(arcs.end(), new_arcs.begin(), new_arcs.end());
    positions.insert(positions.end(), pos.begin(), pos.end());
    return h->Add(pos, places, new_arcs);
  }

  // The largest relative gap (summation order aside: 1e-16) between the hierarchy's cost and a flat
  // Dijkstra's, over pairs.
  double MaxGap(OnlineHierarchy* h, int pairs) {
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
  ASSERT_EQ(whole.Add(f.positions, h.place_of(), f.arcs), OnlineHierarchy::Grew::kRebuilt);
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
  // A loop closed between two old nodes (one way: the route back must not use it).
  const Arc loop{0, h.nodes() - 1, 0.1};
  f.arcs.push_back(loop);
  EXPECT_EQ(h.Add({}, {}, std::span<const Arc>(&loop, 1)), OnlineHierarchy::Grew::kRebuilt);
  EXPECT_LT(f.MaxGap(&h, 200), 1e-12);
  EXPECT_NEAR(h.Cost(0, h.nodes() - 1), 0.1, 1e-12);
  EXPECT_GT(h.Cost(h.nodes() - 1, 0), 0.5);
  EXPECT_EQ(h.rebuilds(), 3);
}

// One-way doors (a new room's arcs to the old ones go one way only): still grown in place, the
// distances inside places no longer symmetric, and every route still exact.
TEST(OnlineHierarchyTest, OneWayDoorsGrowInPlaceAndStayExact) {
  Floor f;
  OnlineHierarchy h;
  f.AddRoom(&h, 0, 0, 0);
  Floor g = f;  // the same first room
  OnlineHierarchy one_way;
  one_way.Add(g.positions, h.place_of(), g.arcs);
  // Room 1 by hand: its own arcs both ways, to room 0 only from room 1.
  std::vector<Pose2d> pos;
  std::vector<int32_t> places;
  std::vector<Arc> arcs;
  const int32_t first = one_way.nodes();
  for (int i = 0; i < 9; ++i) {
    pos.push_back({1.5 + 0.5 * (i % 3), 0.5 * (i / 3), 0.0});
    places.push_back(1);
    if (i % 3 > 0) {
      arcs.push_back({first + i, first + i - 1, 1.0});
      arcs.push_back({first + i - 1, first + i, 1.0});
    }
    if (i >= 3) {
      arcs.push_back({first + i, first + i - 3, 1.0});
      arcs.push_back({first + i - 3, first + i, 1.0});
    }
    if (i % 3 == 0) arcs.push_back({first + i, 3 * (i / 3) + 2, 0.7});  // to room 0's east column
  }
  g.arcs.insert(g.arcs.end(), arcs.begin(), arcs.end());
  EXPECT_EQ(one_way.Add(pos, places, arcs), OnlineHierarchy::Grew::kInPlace);
  EXPECT_LT(g.MaxGap(&one_way, 300), 1e-12);
  EXPECT_FALSE(std::isfinite(one_way.Cost(0, first)));  // no way back into room 1
  EXPECT_NEAR(one_way.Cost(first, 2), 0.7, 1e-12);
}

TEST(OnlineHierarchyTest, RejectsAPlaceOutOfOrderOrAnEdgeToNoNode) {
  OnlineHierarchy h;
  const Pose2d p{0.0, 0.0, 0.0};
  const int32_t skip = 1;  // the first place must be 0
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&skip, 1), {}),
            OnlineHierarchy::Grew::kRejected);
  const Arc dangling{0, 5, 1.0};
  const int32_t zero = 0;
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&zero, 1),
                  std::span<const Arc>(&dangling, 1)),
            OnlineHierarchy::Grew::kRejected);
  const Arc nan_cost{0, 0, std::nan("")};
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&zero, 1),
                  std::span<const Arc>(&nan_cost, 1)),
            OnlineHierarchy::Grew::kRejected);
  EXPECT_EQ(h.nodes(), 0);
  EXPECT_EQ(h.Add(std::span<const Pose2d>(&p, 1), std::span<const int32_t>(&zero, 1), {}),
            OnlineHierarchy::Grew::kRebuilt);
  EXPECT_EQ(h.places(), 1);
  EXPECT_EQ(h.Cost(0, 0), 0.0);
}

}  // namespace
}  // namespace toponav::algorithms
