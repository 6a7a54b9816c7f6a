#include "hal/sim/sim_camera.h"

#include <algorithm>
#include <cmath>

#include "exec/hash.h"
#include "hal/camera/frame_codec.h"

namespace toponav::hal::sim {

SimCamera::SimCamera(const SimCameraParams& params, uint64_t seed) : params_(params), rng_(seed) {
  encoded_.reserve(Panorama::kWidth * Panorama::kHeight + 64);
  for (int v = 0; v < Panorama::kHeight; ++v) {
    const double phi = params_.phi_top_rad -
                       (params_.phi_top_rad - params_.phi_bottom_rad) * v / (Panorama::kHeight - 1);
    tan_phi_[static_cast<size_t>(v)] = std::tan(phi);
  }
  for (float& n : noise_) n = static_cast<float>(rng_.Normal(0.0, params_.noise_stddev));
}

void SimCamera::Render(const algorithms::OccupancyGrid& world, double x, double y, double yaw,
                       Panorama* out) {
  constexpr int W = Panorama::kWidth, H = Panorama::kHeight;
  // Pixel noise comes from a seeded table of Gaussian values, read from a fresh random offset
  // each frame: per-pixel draws would cost more than the rendering.
  const size_t offset = static_cast<size_t>(rng_.NextU64() % kNoise);
  for (int u = 0; u < W; ++u) {
    const double theta = yaw + 2.0 * M_PI * u / W - M_PI;
    const double d = world.CastRay(x, y, theta, 12.0);
    // The wall block the beam hits: its texture does not change with the viewpoint.
    const double hx = x + (d + 0.01) * std::cos(theta), hy = y + (d + 0.01) * std::sin(theta);
    exec::Hasher block;
    block.Add(static_cast<int32_t>(std::floor(hx / 0.2)));
    block.Add(static_cast<int32_t>(std::floor(hy / 0.2)));
    Paint p;  // unpainted: the texture as it is, the default floor and ceiling
    if (rooms_ != nullptr) {
      const double back = std::max(0.0, d - 0.1);
      const int32_t room = rooms_->RoomAt(x + back * std::cos(theta), y + back * std::sin(theta));
      if (room >= 0 && static_cast<size_t>(room) < paint_.size())
        p = paint_[static_cast<size_t>(room)];
    }
    const double texture = 70.0 + static_cast<double>(block.digest() % 150);
    const double wall_grey =
        std::clamp(145.0 + p.wall_offset + p.contrast * (texture - 145.0), 0.0, 255.0);
    const double dim = 1.0 / (1.0 + 0.08 * d);
    const double wall = wall_grey * dim + 20.0, band = 30.0 * dim + 20.0;
    for (int v = 0; v < H; ++v) {
      const double z = params_.camera_height_m + d * tan_phi_[static_cast<size_t>(v)];
      double g = 0.0;
      if (d >= 12.0 || z > 2.0) {
        g = p.ceiling_grey;
      } else if (z < 0.0) {
        g = p.floor_grey + 20.0 * std::min(1.0, -z);  // floor
      } else {
        g = std::abs(z - 1.0) < 0.05 ? band : wall;
      }
      g += noise_[(offset + static_cast<size_t>(u * 131 + v * 7)) % kNoise];
      out->gray[static_cast<size_t>(v * W + u)] = static_cast<uint8_t>(std::clamp(g, 0.0, 255.0));
    }
  }
}

void SimCamera::SetRoomPaint(const algorithms::RoomMap* rooms, uint64_t paint_seed) {
  rooms_ = rooms;
  paint_.clear();
  if (rooms == nullptr) return;
  for (size_t r = 0; r < rooms->rooms().size(); ++r) {
    exec::Rng rng(paint_seed * 0x9e3779b97f4a7c15ull + r + 1);
    Paint p;
    p.wall_offset = -50.0 + 100.0 * rng.Uniform();
    p.contrast = 0.4 + 0.9 * rng.Uniform();
    p.floor_grey = 25.0 + 70.0 * rng.Uniform();
    p.ceiling_grey = 170.0 + 80.0 * rng.Uniform();
    paint_.push_back(p);
  }
}

void SimCamera::Advance(int64_t frame, const algorithms::OccupancyGrid& world, double x, double y,
                        double yaw) {
  if (frame % params_.every_frames != 0) return;
  Render(world, x, y, yaw, &image_);
  image_.device_seq = seq_;
  encoded_.clear();
  camera::EncodeFrame(Panorama::kWidth, Panorama::kHeight, seq_++, image_.gray, &encoded_);
  if (!silent_) pipe_.Push(encoded_);
}

}  // namespace toponav::hal::sim
