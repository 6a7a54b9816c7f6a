#include "exec/app/datasets/dimacs.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "exec/app/datasets/line_fields.h"
#include "exec/input_file.h"

namespace toponav::app::datasets {
namespace {

// The .gr file: the node count and the arcs (ids from 0).
exec::Status ReadArcs(const std::string& gr, int64_t* nodes,
                      std::vector<algorithms::Arc>* out_arcs) {
  if (exec::Status s = exec::CheckInputFile(gr, "graph"); !s.ok()) return s;
  std::ifstream in(gr);
  if (!in) return exec::Status::Error(gr + ": cannot read graph");
  int64_t n = -1, m = -1;
  std::vector<algorithms::Arc>& arcs = *out_arcs;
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
      // DIMACS costs are integers; below 2^53 they are exact in the searches' doubles.
      if (!(w >= 0) || !std::isfinite(w) || w != std::floor(w) || w > 9.0e15)
        return LineError(gr, no, "arc cost must be an integer in [0, 9e15]");
      arcs.push_back({static_cast<int32_t>(u - 1), static_cast<int32_t>(v - 1), w});
    } else {
      return LineError(gr, no, "unknown line type '" + Printable(kind) + "'");
    }
  }
  if (n < 0) return exec::Status::Error(gr + ": no 'p sp' line");
  if (static_cast<int64_t>(arcs.size()) != m) {
    return exec::Status::Error(gr + ": the 'p sp' line announces " + std::to_string(m) +
                               " arcs, the file has " + std::to_string(arcs.size()));
  }
  *nodes = n;
  return exec::Status::Ok();
}

// The .co file: every node's coordinates.
exec::Status ReadCoordinates(const std::string& co, int64_t n, algorithms::Graph* graph) {
  std::string line;
  if (exec::Status s = exec::CheckInputFile(co, "coordinates"); !s.ok()) return s;
  std::ifstream cin(co);
  if (!cin) return exec::Status::Error(co + ": cannot read coordinates");
  graph->x.assign(static_cast<size_t>(n), 0.0);
  graph->y.assign(static_cast<size_t>(n), 0.0);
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
    graph->x[static_cast<size_t>(id - 1)] = x;
    graph->y[static_cast<size_t>(id - 1)] = y;
    seen[static_cast<size_t>(id - 1)] = 1;
  }
  for (int64_t i = 0; i < n; ++i) {
    if (seen[static_cast<size_t>(i)] == 0) {
      return exec::Status::Error(co + ": node " + std::to_string(i + 1) + " has no coordinates");
    }
  }
  return exec::Status::Ok();
}

// The place file: a place id for every node (made dense, in order of first appearance).
exec::Status ReadPlaces(const std::string& places, int64_t n, PlaceGraph* out) {
  std::string line;
  if (exec::Status s = exec::CheckInputFile(places, "places"); !s.ok()) return s;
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
  return exec::Status::Ok();
}

}  // namespace

exec::Status LoadDimacs(const std::string& gr, const std::string& co, const std::string& places,
                        PlaceGraph* out) {
  int64_t n = 0;
  std::vector<algorithms::Arc> arcs;
  if (exec::Status s = ReadArcs(gr, &n, &arcs); !s.ok()) return s;
  out->graph = algorithms::Graph(static_cast<int32_t>(n), arcs);
  out->name = gr;
  if (!co.empty()) {
    if (exec::Status s = ReadCoordinates(co, n, &out->graph); !s.ok()) return s;
  }
  out->place_of.assign(static_cast<size_t>(n), 0);
  out->num_places = 1;
  if (places.empty()) return exec::Status::Ok();
  return ReadPlaces(places, n, out);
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

}  // namespace toponav::app::datasets
