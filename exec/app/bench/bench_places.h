// `toponav bench places`: place detection, recognition and learning (thesis appendix D) along a
// real robot's node sequence through a labelled floor. At each node of the sequence (the COLD
// nodes.dat, sorted by time: where the real robot went) the simulated camera renders the panorama
// (SimCamera with one seeded paint per room) and the simulated laser the bubble (the floor's real
// geometry); the appearance streams into the PlaceDetector and each detected place into the
// PlaceMemory. The room polygons of labels.json are the ground truth: a node's room is the
// polygon holding it (else rooms.dat's, else the previous node's), and doorways (DW) are merged
// into the room the robot enters next. Scored: boundary F1 (detected place starts against true
// room changes, matched one to one within +-1 node), over- and under-segmentation, and
// recognition on revisits.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "exec/app/config/config.h"

namespace toponav::app::bench {

struct BenchPlacesArgs {
  Config config;
  std::string world;    // map_server YAML
  std::string labels;   // labels.json
  std::string topomap;  // nodes.dat (rooms.dat beside it)
  // Instead of a node sequence: the robot explores the floor from nothing (sim --mission
  // explore --labels), and the places it learned online are scored on its own appearance stream.
  bool explore = false;
  bool has_start = false;
  double start[3] = {0.0, 0.0, 0.0};         // world frame; else the world's default start
  std::string out_dir = "out/bench_places";  // the exploration's run (summary.json, run.png)
  std::string png;                           // the tour coloured by detected place, when set
  std::string frames_csv;  // per node: true room and feature steps, when set (for tuning)
  uint64_t seed = 1;       // paint and pixel noise
};

// Fills *out (docs/benchmarks/places.md); returns the exit code (2 on bad input).
int BenchPlaces(const BenchPlacesArgs& args, nlohmann::json* out);

}  // namespace toponav::app::bench
