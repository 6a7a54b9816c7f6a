#include "exec/app/datasets/movingai.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hal/sim/world_loader.h"

namespace toponav::app::datasets {
namespace {

// Free cells, row-major from the map's top row (the .map's own order).
struct FreeCells {
  int h = 0, w = 0;
  std::vector<uint8_t> free;
  bool ok(int r, int c) const {
    return r >= 0 && c >= 0 && r < h && c < w && free[static_cast<size_t>(r) * w + c] != 0;
  }
};

// 8-connected arcs between free cells, diagonals only where both side cells are free.
std::vector<algorithms::Arc> GridArcs(const FreeCells& g) {
  std::vector<algorithms::Arc> arcs;
  for (int r = 0; r < g.h; ++r) {
    for (int c = 0; c < g.w; ++c) {
      if (!g.ok(r, c)) continue;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if ((dr == 0 && dc == 0) || !g.ok(r + dr, c + dc)) continue;
          if (dr != 0 && dc != 0 && (!g.ok(r + dr, c) || !g.ok(r, c + dc)))
            continue;  // no corner cutting
          arcs.push_back(
              {r * g.w + c, (r + dr) * g.w + (c + dc), dr != 0 && dc != 0 ? std::sqrt(2.0) : 1.0});
        }
      }
    }
  }
  return arcs;
}

// The connected pieces of free cells inside the square (br, bc), flood-filled along the graph's
// arcs from *places on; the id of the largest (-1 when the square has no free cell).
int32_t FillSquare(const FreeCells& g, const algorithms::Graph& graph, int block, int br, int bc,
                   std::vector<int32_t>* piece, int32_t* places) {
  int32_t largest = -1, largest_size = 0;
  std::vector<int32_t> stack;
  for (int r = br * block; r < std::min(g.h, (br + 1) * block); ++r) {
    for (int c = bc * block; c < std::min(g.w, (bc + 1) * block); ++c) {
      const auto v = static_cast<size_t>(r) * g.w + c;
      if (!g.free[v] || (*piece)[v] >= 0) continue;
      const int32_t id = (*places)++;
      int32_t size = 0;
      (*piece)[v] = id;
      stack.assign(1, static_cast<int32_t>(v));
      while (!stack.empty()) {
        const int32_t u = stack.back();
        stack.pop_back();
        ++size;
        for (int64_t a = graph.begin(u); a < graph.end(u); ++a) {
          const int32_t x = graph.head(a);
          const int xr = x / g.w, xc = x % g.w;
          if ((*piece)[static_cast<size_t>(x)] >= 0 || xr / block != br || xc / block != bc)
            continue;
          (*piece)[static_cast<size_t>(x)] = id;
          stack.push_back(x);
        }
      }
      if (size > largest_size) {
        largest_size = size;
        largest = id;
      }
    }
  }
  return largest;
}

// Places: the connected pieces of free cells inside each block x block square (a wall can cut
// a square in two, and a place's map must be connected inside it). A square's blocked cells
// (isolated nodes) join its largest piece.
std::vector<int32_t> SquarePlaces(const FreeCells& g, const algorithms::Graph& graph, int block,
                                  int32_t* places) {
  std::vector<int32_t> piece(static_cast<size_t>(g.h) * g.w, -1);
  const int bw = (g.w + block - 1) / block;
  for (int br = 0; br * block < g.h; ++br) {
    for (int bc = 0; bc < bw; ++bc) {
      int32_t largest = FillSquare(g, graph, block, br, bc, &piece, places);
      if (largest < 0) largest = (*places)++;  // a square with no free cell: one place of walls
      for (int r = br * block; r < std::min(g.h, (br + 1) * block); ++r) {
        for (int c = bc * block; c < std::min(g.w, (bc + 1) * block); ++c) {
          const auto v = static_cast<size_t>(r) * g.w + c;
          if (piece[v] < 0) piece[v] = largest;
        }
      }
    }
  }
  return piece;
}

}  // namespace

exec::Status LoadMovingAiGraph(const std::string& map_path, int block, PlaceGraph* out,
                               int* width_out) {
  hal::sim::World world;  // the same parser as the simulator's Moving AI worlds
  if (exec::Status s = hal::sim::LoadMovingAi(map_path, 1.0, &world); !s.ok()) return s;
  FreeCells g;
  g.h = world.grid.height();
  g.w = world.grid.width();
  if (static_cast<int64_t>(g.h) * g.w > 50'000'000)
    return exec::Status::Error(map_path + ": map too large");
  g.free.assign(static_cast<size_t>(g.h) * g.w, 0);
  for (int r = 0; r < g.h; ++r) {
    for (int c = 0; c < g.w; ++c)
      g.free[static_cast<size_t>(r) * g.w + c] = world.grid.Occupied(c, g.h - 1 - r) ? 0 : 1;
  }
  // Node id = r * w + c for every cell (blocked cells are isolated nodes): ids match .scen.
  out->graph = algorithms::Graph(g.h * g.w, GridArcs(g));
  out->graph.x.resize(static_cast<size_t>(g.h) * g.w);
  out->graph.y.resize(static_cast<size_t>(g.h) * g.w);
  int32_t places = 0;
  out->place_of = SquarePlaces(g, out->graph, block, &places);
  for (int r = 0; r < g.h; ++r) {
    for (int c = 0; c < g.w; ++c) {
      out->graph.x[static_cast<size_t>(r) * g.w + c] = c;
      out->graph.y[static_cast<size_t>(r) * g.w + c] = r;
    }
  }
  out->num_places = places;
  out->name = map_path;
  if (width_out != nullptr) *width_out = g.w;
  return exec::Status::Ok();
}

}  // namespace toponav::app::datasets
