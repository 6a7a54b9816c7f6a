// The operator's commands as bytes: what arrives from outside the executive (a ROS goal from
// RViz, an initial pose) enters it as a device stream would, so the recorder keeps every byte and
// replay feeds the same bytes back (design.md, "Logs and replay"). One command is a fixed
// 64-byte frame, little endian:
//
//   offset  size  field
//        0     2  magic 'T' 'O'
//        2     1  version (1)
//        3     1  kind (1 goal, 2 initial pose, 3 velocity)
//        4     4  sequence number, counted by the sender
//        8    48  x_m, y_m, yaw_rad, var_x, var_y, var_yaw (IEEE 754 doubles; map frame); a
//                 velocity puts its m/s in x_m and its rad/s in yaw_rad
//       56     4  reserved (0)
//       60     4  CRC-32 (IEEE 802.3) of bytes 0-59
//
// The decoder resynchronizes on the magic after garbage, refuses a frame whose CRC, version or
// kind is wrong, and keeps partial frames between pushes. Nothing here allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace toponav::tasks {

enum class OperatorKind : uint8_t { kGoal = 1, kInitialPose = 2, kVelocity = 3 };

struct OperatorCommand {
  OperatorKind kind = OperatorKind::kGoal;
  uint32_t seq = 0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double var_x = 0.0, var_y = 0.0, var_yaw = 0.0;  // initial pose only
};

inline constexpr size_t kOperatorFrameBytes = 64;
inline constexpr uint8_t kOperatorWireVersion = 1;

std::array<uint8_t, kOperatorFrameBytes> EncodeOperatorCommand(const OperatorCommand& c);
uint32_t Crc32(std::span<const uint8_t> bytes);

class OperatorDecoder {
 public:
  // Appends bytes (at most a frame's worth is kept while resynchronizing).
  void Push(std::span<const uint8_t> bytes);
  // The next complete, valid command; false when none is buffered.
  bool Next(OperatorCommand* out);
  uint64_t bad_frames() const { return bad_frames_; }        // CRC, version or kind wrong
  uint64_t skipped_bytes() const { return skipped_bytes_; }  // garbage before a magic
  uint64_t dropped_bytes() const { return dropped_bytes_; }  // pushed beyond the buffer

 private:
  static constexpr size_t kBufferBytes = 4 * kOperatorFrameBytes;
  std::array<uint8_t, kBufferBytes> buffer_{};
  size_t size_ = 0;
  uint64_t bad_frames_ = 0, skipped_bytes_ = 0, dropped_bytes_ = 0;

  void Consume(size_t n);
};

}  // namespace toponav::tasks
