// A test fixture: a w x h grid graph (nodes at integer coordinates, id = y * w + x) cut into
// block x block squares as places, for the hierarchical route search's tests. The tests choose
// the arcs (random, asymmetric, one-way).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/topomap/graph.h"

namespace toponav::testing {

struct PlaceGrid {
  algorithms::Graph graph;
  std::vector<int32_t> place_of;
  int32_t num_places = 0;
};

inline PlaceGrid GridWithPlaces(int w, int h, int block, const std::vector<algorithms::Arc>& arcs) {
  PlaceGrid g;
  g.graph = algorithms::Graph(w * h, arcs);
  const int across = (w + block - 1) / block;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      g.graph.x.push_back(x);
      g.graph.y.push_back(y);
      g.place_of.push_back((y / block) * across + x / block);
    }
  }
  g.num_places = across * ((h + block - 1) / block);
  return g;
}

}  // namespace toponav::testing
