#include "exec/app/datasets/floor_graph.h"

#include "algorithms/topomap/union_find.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace toponav::app::datasets {

namespace {

// Lattice nodes in a room where the robot's disk fits, every spacing_m from (x_lo, y_lo).
struct Lattice {
  int cols = 0, rows = 0;
  std::vector<int32_t> node_at;  // per lattice point: its node, -1 for none
  std::vector<double> xs, ys;
  std::vector<int32_t> room_of;
};

Lattice LayLattice(const algorithms::OccupancyGrid& world, const algorithms::RoomMap& rooms,
                   const FloorGraphParams& p, double x_lo, double y_lo, int cols, int rows) {
  Lattice l;
  l.cols = cols;
  l.rows = rows;
  l.node_at.assign(static_cast<size_t>(cols) * static_cast<size_t>(rows), -1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = x_lo + c * p.spacing_m, y = y_lo + r * p.spacing_m;
      const int32_t room = rooms.RoomAt(x, y);
      if (room < 0 || world.DiskOverlaps(x, y, p.robot_radius_m)) continue;
      l.node_at[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)] =
          static_cast<int32_t>(l.xs.size());
      l.xs.push_back(x);
      l.ys.push_back(y);
      l.room_of.push_back(room);
    }
  }
  return l;
}

// Arcs between lattice nodes at most max_arc_m apart along free segments (checked every half
// cell of the map), both directions, costs in millimetres.
std::vector<algorithms::Arc> LatticeArcs(const algorithms::OccupancyGrid& world,
                                         const FloorGraphParams& p, const Lattice& l) {
  const int reach = static_cast<int>(std::floor(p.max_arc_m / p.spacing_m));
  const double step = 0.5 * world.resolution_m();
  auto swept = [&](double x0, double y0, double x1, double y1) {
    const double d = std::hypot(x1 - x0, y1 - y0);
    for (double s = step; s < d; s += step) {
      if (world.DiskOverlaps(x0 + (x1 - x0) * s / d, y0 + (y1 - y0) * s / d, p.robot_radius_m))
        return false;
    }
    return true;
  };
  std::vector<algorithms::Arc> arcs;
  const int rows = l.rows, cols = l.cols;
  const std::vector<int32_t>& node_at = l.node_at;
  const std::vector<double>& xs = l.xs;
  const std::vector<double>& ys = l.ys;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int32_t u =
          node_at[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)];
      if (u < 0) continue;
      for (int dr = 0; dr <= reach; ++dr) {
        for (int dc = -reach; dc <= reach; ++dc) {
          if (dr == 0 && dc <= 0) continue;  // each pair once, both arcs added
          const double len = p.spacing_m * std::hypot(dr, dc);
          if (len > p.max_arc_m + 1e-9 || r + dr >= rows || c + dc < 0 || c + dc >= cols) continue;
          const int32_t v = node_at[static_cast<size_t>(r + dr) * static_cast<size_t>(cols) +
                                    static_cast<size_t>(c + dc)];
          if (v < 0) continue;
          const auto su = static_cast<size_t>(u), sv = static_cast<size_t>(v);
          if (!swept(xs[su], ys[su], xs[sv], ys[sv])) continue;
          arcs.push_back({u, v, std::round(len * 1000.0)});
          arcs.push_back({v, u, std::round(len * 1000.0)});
        }
      }
    }
  }
  return arcs;
}

// The largest connected component as the graph, its nodes in millimetres, each room (in name
// order) a place.
PlaceGraph LargestComponent(const Lattice& l, const std::vector<algorithms::Arc>& arcs,
                            const algorithms::RoomMap& rooms) {
  const auto n = static_cast<int32_t>(l.xs.size());
  const std::vector<double>& xs = l.xs;
  const std::vector<double>& ys = l.ys;
  const std::vector<int32_t>& room_of = l.room_of;
  algorithms::UnionFind uf(static_cast<size_t>(n));
  for (const auto& a : arcs) uf.parent[static_cast<size_t>(uf.Find(a.from))] = uf.Find(a.to);
  std::map<int32_t, int32_t> size;
  for (int32_t i = 0; i < n; ++i) ++size[uf.Find(i)];
  int32_t biggest = -1, best = 0;
  for (const auto& [root, count] : size)
    if (count > best) best = count, biggest = root;
  std::vector<int32_t> keep(static_cast<size_t>(n), -1);
  PlaceGraph g;
  std::map<int32_t, int32_t> place_index;  // room -> dense place id, rooms in name order
  std::vector<std::pair<std::string, int32_t>> kept_rooms;
  for (int32_t i = 0; i < n; ++i) {
    if (uf.Find(i) != biggest) continue;
    keep[static_cast<size_t>(i)] = static_cast<int32_t>(g.graph.x.size());
    g.graph.x.push_back(xs[static_cast<size_t>(i)] * 1000.0);
    g.graph.y.push_back(ys[static_cast<size_t>(i)] * 1000.0);
    const int32_t room = room_of[static_cast<size_t>(i)];
    if (!place_index.count(room)) {
      place_index[room] = 0;
      kept_rooms.emplace_back(rooms.rooms()[static_cast<size_t>(room)].name, room);
    }
  }
  std::sort(kept_rooms.begin(), kept_rooms.end());
  for (size_t k = 0; k < kept_rooms.size(); ++k)
    place_index[kept_rooms[k].second] = static_cast<int32_t>(k);
  for (int32_t i = 0; i < n; ++i)
    if (keep[static_cast<size_t>(i)] >= 0)
      g.place_of.push_back(place_index[room_of[static_cast<size_t>(i)]]);
  std::vector<algorithms::Arc> kept;
  for (const auto& a : arcs) {
    const int32_t u = keep[static_cast<size_t>(a.from)], v = keep[static_cast<size_t>(a.to)];
    if (u >= 0 && v >= 0) kept.push_back({u, v, a.cost});
  }
  std::vector<double> gx = std::move(g.graph.x), gy = std::move(g.graph.y);
  g.graph = algorithms::Graph(static_cast<int32_t>(gx.size()), kept);
  g.graph.x = std::move(gx);
  g.graph.y = std::move(gy);
  g.num_places = static_cast<int32_t>(kept_rooms.size());
  g.name = "floor graph (" + std::to_string(g.num_places) + " rooms, " +
           std::to_string(n - static_cast<int32_t>(g.place_of.size())) +
           " lattice nodes outside the largest component dropped)";
  return g;
}

}  // namespace

exec::Status BuildFloorGraph(const algorithms::OccupancyGrid& world,
                             const algorithms::RoomMap& rooms, const FloorGraphParams& p,
                             PlaceGraph* out) {
  if (!(p.spacing_m >= 0.05) || !(p.max_arc_m >= p.spacing_m) || p.max_arc_m > 20.0 * p.spacing_m)
    return exec::Status::Error(
        "gen-graph: need --spacing-m >= 0.05 and --max-arc-m in [spacing, 20 spacings]");
  double x_lo = 1e300, y_lo = 1e300, x_hi = -1e300, y_hi = -1e300;
  for (const auto& r : rooms.rooms()) {
    for (const auto& [x, y] : r.vertices_m) {
      x_lo = std::min(x_lo, x);
      y_lo = std::min(y_lo, y);
      x_hi = std::max(x_hi, x);
      y_hi = std::max(y_hi, y);
    }
  }
  const int cols = static_cast<int>(std::floor((x_hi - x_lo) / p.spacing_m)) + 1;
  const int rows = static_cast<int>(std::floor((y_hi - y_lo) / p.spacing_m)) + 1;
  if (rooms.rooms().empty() || cols <= 0 || rows <= 0 || static_cast<double>(cols) * rows > 5e7)
    return exec::Status::Error(
        "gen-graph: the rooms' extent over --spacing-m is empty or too large");
  const Lattice lattice = LayLattice(world, rooms, p, x_lo, y_lo, cols, rows);
  if (lattice.xs.empty()) {
    return exec::Status::Error("gen-graph: no free lattice node inside the rooms");
  }
  PlaceGraph g = LargestComponent(lattice, LatticeArcs(world, p, lattice), rooms);
  *out = std::move(g);
  return exec::Status::Ok();
}

}  // namespace toponav::app::datasets
