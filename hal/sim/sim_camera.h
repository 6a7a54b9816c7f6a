// A simulated omnidirectional camera: renders the 640 x 142 panorama the unwrapped mirror image
// would give, from the world grid and the robot's pose, and emits it as encoded frames
// (camera/frame_codec.h) at `every_frames`.
//
// Column u looks at azimuth theta = 2 pi u / W - pi relative to the robot's heading; row v at
// elevation phi = phi_top - (phi_top - phi_bottom) v / (H - 1). A beam hits the first wall at
// distance d; its height there is z = camera_height + d tan(phi). Walls (0 <= z <= 2 m) show a
// texture fixed to the wall cell (a grey level per 0.2 m block plus a band at 1 m), dimmed with
// distance; above is ceiling, below is floor. Seeded pixel noise.
// With rooms (SetRoomPaint), each room is painted its own way, drawn from a seed per room (not per
// room class, as real rooms differ): a wall grey offset, a texture contrast, a floor grey and a
// ceiling grey (its lighting). A beam takes the paint of the room its wall faces (the room just
// before the hit), floor and ceiling along it too, so a view through a door shows the next
// room's colours and a door is crossed gradually.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/room_map.h"
#include "exec/byte_stream.h"
#include "exec/rng.h"
#include "hal/camera.h"

namespace toponav::hal::sim {

struct SimCameraParams {
  int every_frames = 25;  // 2 Hz at the 20 ms frame
  double camera_height_m = 0.45;
  double phi_top_rad = 0.55;
  double phi_bottom_rad = -0.35;
  double noise_stddev = 2.0;  // grey levels
};

class SimCamera {
 public:
  SimCamera(const SimCameraParams& params, uint64_t seed);
  exec::ByteStream* driver_port() { return &port_; }
  void Render(const algorithms::OccupancyGrid& world, double x_m, double y_m, double yaw_rad,
              Panorama* out);
  // Renders and emits a frame when one is due.
  void Advance(int64_t frame, const algorithms::OccupancyGrid& world, double x_m, double y_m,
               double yaw_rad);
  void set_silent(bool silent) { silent_ = silent; }
  // Paints each room of `rooms` (kept by pointer; nullptr: no rooms) from `paint_seed`.
  void SetRoomPaint(const algorithms::RoomMap* rooms, uint64_t paint_seed);

 private:
  SimCameraParams params_;
  exec::Rng rng_;
  exec::BytePipe pipe_{2 * (Panorama::kWidth * Panorama::kHeight + 64)};
  exec::PipeStream port_{&pipe_, nullptr};
  Panorama image_;
  std::array<double, Panorama::kHeight> tan_phi_{};
  static constexpr size_t kNoise = 4099;  // prime, so rows and columns do not repeat in step
  std::array<float, kNoise> noise_{};
  std::vector<uint8_t> encoded_;
  uint32_t seq_ = 0;
  bool silent_ = false;
  struct Paint {
    double wall_offset = 0.0, contrast = 1.0, floor_grey = 45.0, ceiling_grey = 235.0;
  };
  const algorithms::RoomMap* rooms_ = nullptr;
  std::vector<Paint> paint_;
};

}  // namespace toponav::hal::sim
