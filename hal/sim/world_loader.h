// Worlds for the simulator, from three public formats (../shared/data/README.md):
//   - ROS map_server maps: a YAML (image, resolution, origin, negate, occupied_thresh,
//     free_thresh) and its PGM (P5 or P2). Cells at or above occupied_thresh are walls; unknown
//     cells (between the thresholds) are treated as walls too, so the robot never drives into
//     what the map does not know.
//   - Moving AI `.map` grids (`.`, `G`, `S` passable; `@`, `O`, `T`, `W` blocked) at a given
//     resolution, row 0 at the top.
//   - BARN `.world` (Gazebo SDF): the `unit_cylinder_<k>` models (radius 0.075 m), the first pose
//     per name, rasterised at 2.5 cm with a 2 m free margin; the grid's edge is a wall.
// Errors name the file and the line (or byte offset).
#pragma once

#include <string>

#include "algorithms/geometry/occupancy_grid.h"
#include "exec/status.h"

namespace toponav::hal::sim {

struct World {
  algorithms::OccupancyGrid grid;
  std::string source;
};

// The default world when none is given: an empty square room with walls, centred on the origin.
World EmptyRoom(double side_m = 12.0, double resolution_m = 0.05);

// Picks the format by extension: .yaml/.yml, .map, .world.
exec::Status LoadWorld(const std::string& path, double movingai_resolution_m, World* world);

exec::Status LoadMapServer(const std::string& yaml_path, World* world);
exec::Status LoadMovingAi(const std::string& path, double resolution_m, World* world);
exec::Status LoadBarn(const std::string& path, World* world);
// A PGM image (P5 binary or P2 text), 8-bit, scaled to 0..255 by its max value. Read here, not
// by OpenCV (which reads every other format, LoadImage): OpenCV 4.6 scales P2 by the max value
// but not P5, and names no byte offset in its errors (tests/hal/sim/pgm_test.cc pins both).
exec::Status LoadPgm(const std::string& path, int* width, int* height,
                     std::vector<uint8_t>* pixels);

}  // namespace toponav::hal::sim
