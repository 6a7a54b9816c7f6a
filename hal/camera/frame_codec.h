// The camera's frames as a byte stream, so that the OpenCV backend, the simulated camera and
// replay all reach the same decoder and the recorder can log camera input like any device:
//   'T' 'C' 'A' 'M' | u16 width | u16 height | u32 seq | width*height grey bytes | u64 FNV-1a
// (little-endian; the check covers everything before it).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "exec/byte_stream.h"
#include "hal/camera.h"

namespace toponav::hal::camera {

inline constexpr size_t kHeaderBytes = 12;
inline constexpr size_t kMaxPixels = 1920 * 1080;

// Appends one encoded frame to *out.
void EncodeFrame(int width, int height, uint32_t seq, std::span<const uint8_t> gray,
                 std::vector<uint8_t>* out);

// hal::Camera over a byte stream of encoded frames; frames that are not kWidth x kHeight or fail
// their check are counted as bad and skipped (resynchronising on the next magic).
class StreamCamera final : public Camera {
 public:
  explicit StreamCamera(exec::ByteStream* port, int timeout_polls = 30);
  bool Poll(Panorama* latest) override;
  CameraHealth health() const override { return health_; }

 private:
  exec::ByteStream* port_;
  int timeout_polls_;
  int idle_polls_ = 0;
  std::vector<uint8_t> buf_;
  size_t len_ = 0;
  std::array<uint8_t, 1 << 15> read_buf_{};
  CameraHealth health_;
};

}  // namespace toponav::hal::camera
