#include "exec/app/datasets/graph_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "exec/rng.h"
#include "hal/sim/world_loader.h"

namespace toponav::app::datasets {
namespace {

exec::Status LineError(const std::string& file, int line, const std::string& what) {
  return exec::Status::Error(file + ":" + std::to_string(line) + ": " + what);
}

// The whitespace-separated fields of one line, parsed with std::from_chars (the .gr of a
// million-node graph has 14 million lines; a stream per line would take most of the load).
class Fields {
 public:
  explicit Fields(std::string_view line) : rest_(line) {}
  bool Word(std::string_view* out) {
    Skip();
    const size_t end = rest_.find_first_of(" \t\r");
    *out = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end);
    return !out->empty();
  }
  template <typename T>
  bool Number(T* out) {
    Skip();
    const auto [ptr, ec] = std::from_chars(rest_.data(), rest_.data() + rest_.size(), *out);
    if (ec != std::errc() || (ptr != rest_.data() + rest_.size() && !IsSpace(*ptr))) return false;
    rest_.remove_prefix(static_cast<size_t>(ptr - rest_.data()));
    return true;
  }
  bool AtEnd() {
    Skip();
    return rest_.empty();
  }

 private:
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  void Skip() {
    while (!rest_.empty() && IsSpace(rest_.front())) rest_.remove_prefix(1);
  }
  std::string_view rest_;
};

}  // namespace

exec::Status LoadDimacs(const std::string& gr, const std::string& co, const std::string& places,
                        PlaceGraph* out) {
  std::ifstream in(gr);
  if (!in) return exec::Status::Error(gr + ": cannot read graph");
  int64_t n = -1, m = -1;
  std::vector<algorithms::Arc> arcs;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (line.empty() || line[0] == 'c') continue;
    Fields f(line);
    std::string_view kind;
    f.Word(&kind);
    if (kind == "p") {
      std::string_view sp;
      if (!f.Word(&sp) || sp != "sp" || !f.Number(&n) || !f.Number(&m) || !f.AtEnd() || n <= 0 ||
          n > 100'000'000 || m < 0) {
        return LineError(gr, no, "expected 'p sp NODES ARCS'");
      }
      arcs.reserve(static_cast<size_t>(std::min<int64_t>(m, 500'000'000)));
    } else if (kind == "a") {
      int64_t u = 0, v = 0;
      double w = 0;
      if (n < 0) return LineError(gr, no, "arc before the 'p sp' line");
      if (!f.Number(&u) || !f.Number(&v) || !f.Number(&w) || !f.AtEnd())
        return LineError(gr, no, "expected 'a U V COST'");
      if (u < 1 || u > n || v < 1 || v > n) {
        return LineError(gr, no, "node id out of range 1.." + std::to_string(n));
      }
      if (!(w >= 0) || !std::isfinite(w)) return LineError(gr, no, "negative or invalid arc cost");
      arcs.push_back({static_cast<int32_t>(u - 1), static_cast<int32_t>(v - 1), w});
    } else {
      return LineError(gr, no, "unknown line type '" + std::string(kind) + "'");
    }
  }
  if (n < 0) return exec::Status::Error(gr + ": no 'p sp' line");
  if (static_cast<int64_t>(arcs.size()) != m) {
    return exec::Status::Error(gr + ": the 'p sp' line announces " + std::to_string(m) +
                               " arcs, the file has " + std::to_string(arcs.size()));
  }
  out->graph = algorithms::Graph(static_cast<int32_t>(n), arcs);
  out->name = gr;
  if (!co.empty()) {
    std::ifstream cin(co);
    if (!cin) return exec::Status::Error(co + ": cannot read coordinates");
    out->graph.x.assign(static_cast<size_t>(n), 0.0);
    out->graph.y.assign(static_cast<size_t>(n), 0.0);
    std::vector<uint8_t> seen(static_cast<size_t>(n), 0);
    for (int no = 1; std::getline(cin, line); ++no) {
      if (line.empty() || line[0] == 'c' || line[0] == 'p') continue;
      Fields f(line);
      std::string_view kind;
      int64_t id = 0;
      double x = 0, y = 0;
      if (!f.Word(&kind) || kind != "v" || !f.Number(&id) || !f.Number(&x) || !f.Number(&y) ||
          !f.AtEnd())
        return LineError(co, no, "expected 'v ID X Y'");
      if (id < 1 || id > n) return LineError(co, no, "node id out of range");
      out->graph.x[static_cast<size_t>(id - 1)] = x;
      out->graph.y[static_cast<size_t>(id - 1)] = y;
      seen[static_cast<size_t>(id - 1)] = 1;
    }
    for (int64_t i = 0; i < n; ++i) {
      if (seen[static_cast<size_t>(i)] == 0) {
        return exec::Status::Error(co + ": node " + std::to_string(i + 1) + " has no coordinates");
      }
    }
  }
  out->place_of.assign(static_cast<size_t>(n), 0);
  out->num_places = 1;
  if (!places.empty()) {
    std::ifstream pin(places);
    if (!pin) return exec::Status::Error(places + ": cannot read places");
    std::map<int64_t, int32_t> dense;
    std::vector<uint8_t> seen(static_cast<size_t>(n), 0);
    for (int no = 1; std::getline(pin, line); ++no) {
      if (line.empty() || line[0] == 'c' || line[0] == '#') continue;
      Fields f(line);
      int64_t id = 0, place = 0;
      if (!f.Number(&id) || !f.Number(&place) || !f.AtEnd())
        return LineError(places, no, "expected 'NODE_ID PLACE_ID'");
      if (id < 1 || id > n)
        return LineError(places, no, "node id out of range 1.." + std::to_string(n));
      auto it = dense.emplace(place, static_cast<int32_t>(dense.size())).first;
      out->place_of[static_cast<size_t>(id - 1)] = it->second;
      seen[static_cast<size_t>(id - 1)] = 1;
    }
    for (int64_t i = 0; i < n; ++i) {
      if (seen[static_cast<size_t>(i)] == 0) {
        return exec::Status::Error(places + ": node " + std::to_string(i + 1) + " has no place");
      }
    }
    out->num_places = static_cast<int32_t>(dense.size());
  }
  return exec::Status::Ok();
}

exec::Status LoadMovingAiGraph(const std::string& map_path, int block, PlaceGraph* out,
                               int* width_out) {
  hal::sim::World world;  // the same parser as the simulator's Moving AI worlds
  if (exec::Status s = hal::sim::LoadMovingAi(map_path, 1.0, &world); !s.ok()) return s;
  const int h = world.grid.height(), w = world.grid.width();
  if (static_cast<int64_t>(h) * w > 50'000'000)
    return exec::Status::Error(map_path + ": map too large");
  std::vector<uint8_t> free(static_cast<size_t>(h) * w, 0);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c)
      free[static_cast<size_t>(r) * w + c] = world.grid.Occupied(c, h - 1 - r) ? 0 : 1;
  }
  // Node id = r * w + c for every cell (blocked cells are isolated nodes): ids match .scen.
  std::vector<algorithms::Arc> arcs;
  auto ok = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < h && c < w && free[static_cast<size_t>(r) * w + c];
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (!ok(r, c)) continue;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if ((dr == 0 && dc == 0) || !ok(r + dr, c + dc)) continue;
          if (dr != 0 && dc != 0 && (!ok(r + dr, c) || !ok(r, c + dc)))
            continue;  // no corner cutting
          arcs.push_back(
              {r * w + c, (r + dr) * w + (c + dc), dr != 0 && dc != 0 ? std::sqrt(2.0) : 1.0});
        }
      }
    }
  }
  out->graph = algorithms::Graph(h * w, arcs);
  out->graph.x.resize(static_cast<size_t>(h) * w);
  out->graph.y.resize(static_cast<size_t>(h) * w);
  // Places: the connected pieces of free cells inside each block x block square (a wall can
  // cut a square in two, and a place's map must be connected inside it). A square's blocked
  // cells (isolated nodes) join its largest piece.
  const int bw = (w + block - 1) / block;
  const auto cells = static_cast<size_t>(h) * w;
  std::vector<int32_t> piece(cells, -1);
  int32_t places = 0;
  std::vector<int32_t> stack;
  for (int br = 0; br * block < h; ++br) {
    for (int bc = 0; bc < bw; ++bc) {
      int32_t largest = -1, largest_size = 0;
      for (int r = br * block; r < std::min(h, (br + 1) * block); ++r) {
        for (int c = bc * block; c < std::min(w, (bc + 1) * block); ++c) {
          const auto v = static_cast<size_t>(r) * w + c;
          if (!free[v] || piece[v] >= 0) continue;
          const int32_t id = places++;
          int32_t size = 0;
          piece[v] = id;
          stack.assign(1, static_cast<int32_t>(v));
          while (!stack.empty()) {
            const int32_t u = stack.back();
            stack.pop_back();
            ++size;
            for (int64_t a = out->graph.begin(u); a < out->graph.end(u); ++a) {
              const int32_t x = out->graph.head(a);
              const int xr = x / w, xc = x % w;
              if (piece[static_cast<size_t>(x)] >= 0 || xr / block != br || xc / block != bc)
                continue;
              piece[static_cast<size_t>(x)] = id;
              stack.push_back(x);
            }
          }
          if (size > largest_size) {
            largest_size = size;
            largest = id;
          }
        }
      }
      if (largest < 0) largest = places++;  // a square with no free cell: one place of walls
      for (int r = br * block; r < std::min(h, (br + 1) * block); ++r) {
        for (int c = bc * block; c < std::min(w, (bc + 1) * block); ++c) {
          const auto v = static_cast<size_t>(r) * w + c;
          if (piece[v] < 0) piece[v] = largest;
        }
      }
    }
  }
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      out->graph.x[static_cast<size_t>(r) * w + c] = c;
      out->graph.y[static_cast<size_t>(r) * w + c] = r;
    }
  }
  out->place_of = std::move(piece);
  out->num_places = places;
  out->name = map_path;
  if (width_out != nullptr) *width_out = w;
  return exec::Status::Ok();
}

exec::Status WriteDimacs(const PlaceGraph& g, const std::string& stem) {
  std::ofstream gr(stem + ".gr"), co(stem + ".co"), pl(stem + ".places.txt");
  if (!gr || !co || !pl) return exec::Status::Error(stem + ": cannot write graph files");
  gr << "c toponav gen-graph\np sp " << g.graph.num_nodes() << " " << g.graph.num_arcs() << "\n";
  // Costs in millimetres (DIMACS costs are integers).
  for (int32_t u = 0; u < g.graph.num_nodes(); ++u) {
    for (int64_t a = g.graph.begin(u); a < g.graph.end(u); ++a) {
      gr << "a " << u + 1 << " " << g.graph.head(a) + 1 << " " << std::llround(g.graph.cost(a))
         << "\n";
    }
  }
  co << "c coordinates in millimetres\np aux sp co " << g.graph.num_nodes() << "\n";
  for (int32_t u = 0; u < g.graph.num_nodes(); ++u) {
    co << "v " << u + 1 << " " << std::llround(g.graph.x[static_cast<size_t>(u)]) << " "
       << std::llround(g.graph.y[static_cast<size_t>(u)]) << "\n";
  }
  for (int32_t u = 0; u < g.graph.num_nodes(); ++u)
    pl << u + 1 << " " << g.place_of[static_cast<size_t>(u)] << "\n";
  return exec::Status::Ok();
}

namespace {
PlaceGraph GenerateRooms(int rooms, uint64_t seed);
}  // namespace

PlaceGraph GenerateIndoorGraph(int32_t target_nodes, uint64_t seed) {
  // Size the building from a two-room sample: nodes grow linearly with the number of rooms.
  const int32_t two = GenerateRooms(2, seed).graph.num_nodes();
  const int32_t four = GenerateRooms(4, seed).graph.num_nodes();
  const double per_room = (four - two) / 2.0;
  const int rooms = std::max(2, static_cast<int>(std::lround(2 + (target_nodes - two) / per_room)));
  return GenerateRooms(rooms, seed);
}

namespace {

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
  // Arcs between nodes within `radius`, through a spatial hash.
  const auto n = static_cast<int32_t>(xs.size());
  std::unordered_map<int64_t, std::vector<int32_t>> cells;
  auto key = [](int64_t cx, int64_t cy) { return cx * 1'000'003 + cy; };
  const double cell = radius * 1000.0;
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

}  // namespace toponav::app::datasets
