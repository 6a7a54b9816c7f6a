#include "exec/app/datasets/indoor_graph.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "exec/rng.h"

namespace toponav::app::datasets {
namespace {

// Arcs (both directions) between all nodes within `cell` of each other, through a spatial
// hash of `cell`-sized squares; costs are the rounded Euclidean lengths.
std::vector<algorithms::Arc> ArcsWithin(const std::vector<double>& xs,
                                        const std::vector<double>& ys, double cell) {
  const auto n = static_cast<int32_t>(xs.size());
  std::unordered_map<int64_t, std::vector<int32_t>> cells;
  auto key = [](int64_t cx, int64_t cy) { return cx * 1'000'003 + cy; };
  for (int32_t i = 0; i < n; ++i) {
    cells[key(static_cast<int64_t>(std::floor(xs[static_cast<size_t>(i)] / cell)),
              static_cast<int64_t>(std::floor(ys[static_cast<size_t>(i)] / cell)))]
        .push_back(i);
  }
  std::vector<algorithms::Arc> arcs;
  for (int32_t i = 0; i < n; ++i) {
    const auto cx = static_cast<int64_t>(std::floor(xs[static_cast<size_t>(i)] / cell));
    const auto cy = static_cast<int64_t>(std::floor(ys[static_cast<size_t>(i)] / cell));
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells.find(key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (int32_t j : it->second) {
          if (j == i) continue;
          const double d = std::hypot(xs[static_cast<size_t>(i)] - xs[static_cast<size_t>(j)],
                                      ys[static_cast<size_t>(i)] - ys[static_cast<size_t>(j)]);
          if (d <= cell) arcs.push_back({i, j, std::round(d)});
        }
      }
    }
  }
  return arcs;
}

PlaceGraph GenerateRooms(int rooms, uint64_t seed) {
  // Rooms of 4 m x 3 m on both sides of a corridor (1.2 m wide). In each room the robot drives a
  // lawn-mower path with 0.5 m between lanes; the corridor gets one lane; a doorway links each
  // room to the corridor. Nodes every `step` metres along the paths; arcs between all nodes
  // within 0.2 m (both directions), costs in millimetres of Euclidean length.
  exec::Rng rng(seed);
  const double room_w = 2.4, room_h = 2.0, lane = 0.5, radius = 0.2;
  const double step = 0.028;
  const int per_side = (rooms + 1) / 2;
  std::vector<double> xs, ys;
  std::vector<int32_t> place;
  auto add = [&](double x, double y, int32_t p) {
    xs.push_back(1000.0 * (x + rng.Normal(0.0, 0.005)));
    ys.push_back(1000.0 * (y + rng.Normal(0.0, 0.005)));
    place.push_back(p);
  };
  const double corridor_y = room_h + 0.6;
  // The corridor is cut into places of `segment_cols` room widths (as COLD labels corridor
  // segments), so no place grows with the building.
  const int segment_cols = 2;
  const int segments = (per_side + segment_cols - 1) / segment_cols;
  // Place ids: the corridor segments first, then the rooms, so the last place is a room (the
  // kind of place exploration adds; `bench hier` adds the last place incrementally).
  auto segment_of = [&](double x) {
    const int col = std::clamp(static_cast<int>(x / room_w), 0, per_side - 1);
    return col / segment_cols;
  };
  for (int r = 0; r < rooms; ++r) {
    const int side = r % 2, col = r / 2;
    const double x0 = col * room_w, y0 = side == 0 ? 0.0 : room_h + 1.2;
    for (int l = 0; l * lane <= room_h - 0.25; ++l) {
      const double y = y0 + 0.25 + l * lane;
      for (double x = 0.25; x <= room_w - 0.25; x += step)
        add(x0 + (l % 2 == 0 ? x : room_w - x), y, segments + r);
      // The turn to the next lane.
      const double tx = x0 + (l % 2 == 0 ? room_w - 0.25 : 0.25);
      for (double d = step; d < lane && (l + 1) * lane <= room_h - 0.25; d += step)
        add(tx, y + d, segments + r);
    }
    // Doorway from the room's middle to the corridor.
    const double dx = x0 + room_w / 2;
    const double from = side == 0 ? room_h - 0.25 : y0 + 0.25;
    for (double y = from; side == 0 ? y <= corridor_y : y >= corridor_y;
         y += side == 0 ? step : -step) {
      add(dx, y, std::abs(y - corridor_y) < 0.3 ? segment_of(dx) : segments + r);
    }
  }
  for (double x = 0.25; x <= per_side * room_w - 0.25; x += step) add(x, corridor_y, segment_of(x));
  const auto n = static_cast<int32_t>(xs.size());
  const std::vector<algorithms::Arc> arcs = ArcsWithin(xs, ys, radius * 1000.0);
  PlaceGraph g;
  g.graph = algorithms::Graph(n, arcs);
  g.graph.x = xs;
  g.graph.y = ys;
  g.place_of = place;
  g.num_places = rooms + segments;
  g.name = "generated indoor graph (" + std::to_string(rooms) + " rooms + " +
           std::to_string(segments) + " corridor segments, seed " + std::to_string(seed) + ")";
  return g;
}

}  // namespace

PlaceGraph GenerateIndoorGraph(int32_t target_nodes, uint64_t seed) {
  // Size the building from a two-room sample: nodes grow linearly with the number of rooms.
  const int32_t two = GenerateRooms(2, seed).graph.num_nodes();
  const int32_t four = GenerateRooms(4, seed).graph.num_nodes();
  const double per_room = (four - two) / 2.0;
  const int rooms = std::max(2, static_cast<int>(std::lround(2 + (target_nodes - two) / per_room)));
  return GenerateRooms(rooms, seed);
}

}  // namespace toponav::app::datasets
