// The omnidirectional camera as the tasks see it: panoramic grey images (the thesis's camera
// gives 640 x 142 after unwrapping), whatever the backend.
#pragma once

#include <array>
#include <cstdint>

namespace toponav::hal {

struct Panorama {
  static constexpr int kWidth = 640;   // azimuth: column u looks at 2 pi u / kWidth - pi (CCW)
  static constexpr int kHeight = 142;  // elevation, top row highest
  uint32_t device_seq = 0;
  std::array<uint8_t, kWidth * kHeight> gray{};
};

struct CameraHealth {
  bool connected = false;
  uint64_t frames_ok = 0;
  uint64_t bad_frames = 0;  // wrong size or failed check
  uint64_t timeouts = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;
  // True and *latest filled when a new complete panorama arrived since the last call.
  virtual bool Poll(Panorama* latest) = 0;
  virtual CameraHealth health() const = 0;
};

}  // namespace toponav::hal
