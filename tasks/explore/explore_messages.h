// The exploration channel: where exploration stands (read by telemetry, the session's meters
// and the benchmarks; hashed into the run hash like every channel).
#pragma once

#include <cstdint>

#include "exec/channel.h"
#include "exec/hash.h"

namespace toponav::tasks {

struct ExploreStatusMsg {
  uint8_t method = 0;  // 0 vantage points, 1 frontier
  uint8_t state = 0;   // algorithms::ExploreState
  uint8_t end = 0;     // algorithms::ExploreEnd
  bool finished = false;
  uint32_t bases = 0;                     // vantage: base points; frontier: goals sent
  uint32_t nodes = 0;                     // map nodes
  uint32_t unexplored = 0;                // vantage: |U_k|; frontier: frontiers
  uint32_t route_id = 0;                  // the last goal (or stop) handed to nav
  double goal_x_m = 0.0, goal_y_m = 0.0;  // odom frame
  double node_x_m = 0.0, node_y_m = 0.0, node_yaw_rad = 0.0;  // the last node's estimate
  uint32_t fault_steps = 0;                                   // steps held for a stale scan
  uint32_t loop_closures = 0;  // constraints to a node other than the parent
  uint32_t optimizations = 0;  // pose graph results applied to the map
  uint32_t frames = 0;         // appearance frames recorded for place detection
  // The places learned online (place_job.h) as of the last result taken: places of the
  // hierarchy, its SLINK levels, places detected and of them recognized, the nodes placed, and a
  // digest of the places and levels (replay must give the same).
  uint32_t places = 0;
  uint32_t place_levels = 0;
  uint32_t places_detected = 0;
  uint32_t places_recognized = 0;
  uint32_t nodes_placed = 0;
  uint64_t places_digest = 0;

  void HashInto(exec::Hasher& h) const {
    h.Add(method);
    h.Add(state);
    h.Add(end);
    h.Add(finished);
    h.Add(bases);
    h.Add(nodes);
    h.Add(unexplored);
    h.Add(route_id);
    h.Add(goal_x_m);
    h.Add(goal_y_m);
    h.Add(node_x_m);
    h.Add(node_y_m);
    h.Add(node_yaw_rad);
    h.Add(fault_steps);
    h.Add(loop_closures);
    h.Add(optimizations);
    h.Add(frames);
    h.Add(places);
    h.Add(place_levels);
    h.Add(places_detected);
    h.Add(places_recognized);
    h.Add(nodes_placed);
    h.Add(places_digest);
  }
};
inline constexpr const char* kChannelExplore = "explore";

}  // namespace toponav::tasks
