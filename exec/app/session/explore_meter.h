// What `sim` measures of an exploration from outside the stack, against the simulator's ground
// truth (docs/benchmarks/exploration.md defines each figure):
//   coverage   the fraction of the seeable area that the robot saw. Seeable: free cells within
//              the laser's range and line of sight of some place the robot's disk can reach from
//              the start (sampled every seeable_step_m, 180 rays each), joined with what it saw.
//              Seen: the same rays from the true pose every `every_frames` frames.
//   overlap    the sum of the nodes' view areas (rays from each node's true pose) over the
//              seeable area: the thesis's "covered area with overlap" (2.72 for its 271.6 %).
//   t90, t99   simulated time to 90 % and 99 % coverage; path to 95 %: the path length then.
//   node error each map node's estimated position against the true pose where it was recorded,
//              after aligning the first node.
// A frame observer: it reads channels after each frame and never feeds anything back.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "algorithms/exploration/explored_map.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"
#include "exec/executive.h"
#include "hal/sim/sim_environment.h"
#include "tasks/explore/explore_messages.h"

namespace toponav::app {

class ExploreMeter final : public exec::FrameObserver {
 public:
  ExploreMeter(const exec::ChannelBus& bus, const hal::sim::SimEnvironment* sim,
               const algorithms::OccupancyGrid& world, const algorithms::Pose2d& start,
               double range_m, double robot_radius_m, int frame_ms);
  void OnFrameEnd(int64_t frame, exec::Duration now, const std::vector<uint64_t>&) override;

  // The figures, once the run is over; `map` gives the nodes' estimates (vantage points).
  nlohmann::json Finish(const algorithms::ExploredMap* map);

  // The coverage grid (0.1 m) for pictures: 0 unseeable, 1 seeable not seen, 2 seen; and its
  // frame. Valid after Finish.
  const std::vector<uint8_t>& coverage_cells() const { return cover_; }
  // How many nodes' views hold each cell (valid after Finish).
  const std::vector<uint16_t>& overlap_cells() const { return overlap_; }
  int cover_width() const { return width_; }
  int cover_height() const { return height_; }
  double cover_cell_m() const { return cell_m_; }
  double cover_origin_x_m() const { return origin_x_; }
  double cover_origin_y_m() const { return origin_y_; }
  // The true poses where nodes (vantage) or goals (frontier) were recorded.
  const std::vector<algorithms::Pose2d>& node_truth() const { return node_truth_; }
  const std::vector<algorithms::Pose2d>& track() const { return track_; }
  // The true pose where each appearance frame (for place detection) was recorded.
  const std::vector<algorithms::Pose2d>& frame_truth() const { return frame_truth_; }
  double path_m() const { return path_m_; }

 private:
  // Marks in *cells (value `mark`) every cell the laser sees from (x, y); returns how many were
  // newly marked.
  size_t MarkView(double x_m, double y_m, int rays, std::vector<uint8_t>* cells, uint8_t mark);
  // The cells whose centre holds the robot's disk, connected to the start (breadth first).
  std::vector<size_t> Reachable() const;
  size_t Index(int cx, int cy) const {
    return static_cast<size_t>(cy) * static_cast<size_t>(width_) + static_cast<size_t>(cx);
  }

  exec::Reader<tasks::ExploreStatusMsg> explore_;
  const hal::sim::SimEnvironment* sim_;
  const algorithms::OccupancyGrid& world_;
  algorithms::Pose2d start_;
  double range_m_, robot_radius_m_;
  int every_frames_;
  double frame_s_;
  double cell_m_ = 0.1;
  int width_ = 0, height_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  std::vector<uint8_t> free_;  // coarse cell free in the world
  std::vector<uint8_t> seen_;
  std::vector<uint8_t> cover_;
  std::vector<uint16_t> overlap_;
  size_t seen_count_ = 0;
  struct Sample {
    double t_s, path_m;
    size_t seen;
  };
  std::vector<Sample> samples_;
  std::vector<algorithms::Pose2d> node_truth_;
  std::vector<algorithms::Pose2d> track_;
  uint32_t last_count_ = 0;
  std::vector<algorithms::Pose2d> frame_truth_;
  double path_m_ = 0.0;
  double last_x_, last_y_;
  int collisions_at_start_ = 0;
};

}  // namespace toponav::app
