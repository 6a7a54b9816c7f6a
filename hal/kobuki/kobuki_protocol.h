// The Kobuki serial protocol (../shared/docs/protocols.md section 1): frames `AA 55 L payload
// checksum`, where the payload is a list of sub-payloads `id len data` and the checksum is the
// XOR of the length byte and the payload. Shared by every backend (serial, pty, sim, replay).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hal/base.h"

namespace toponav::hal::kobuki {

inline constexpr double kWheelBaseM = 0.230;
inline constexpr double kTicksPerRev = 2578.33;
inline constexpr double kGyroDpsPerDigit = 0.00875;
inline constexpr size_t kMaxFrameBytes = 3 + 255 + 1;

// Everything a feedback frame can carry; `present` flags say which sub-payloads were in it.
struct Feedback {
  bool has_basic = false;
  bool has_inertial = false;
  bool has_cliff = false;
  bool has_current = false;
  bool has_gyro = false;
  bool has_dock_ir = false;
  bool has_gp_input = false;
  BaseFeedback base;            // basic, inertial, cliff ADC and currents in SI units
  uint16_t raw_angle_cdeg = 0;  // inertial angle, 0.01 degree (signed on the wire)
  int16_t raw_rate_cdps = 0;
  std::array<uint8_t, 3> dock_ir{};
  uint8_t gyro_frame_id = 0;
  int gyro_samples = 0;                             // 0..3
  std::array<std::array<double, 3>, 3> gyro_dps{};  // robot frame: x = -k*y, y = k*x, z = k*z
  uint16_t gp_digital_in = 0;
  std::array<uint16_t, 4> gp_analog_in{};
  uint32_t hardware_version = 0;  // (major<<16 | minor<<8 | patch), 0 if not sent
  uint32_t firmware_version = 0;
  int unknown_subpayloads = 0;
};

// Decodes the payload of one feedback frame (without AA 55 L and checksum). Unknown ids are
// skipped by their length. False when a sub-payload overruns the payload or has a wrong length.
bool DecodeFeedback(std::span<const uint8_t> payload, Feedback* out);

// One command sub-payload found in a frame (for the sim base and `toponav decode`).
struct Command {
  enum class Kind { kBaseControl, kSound, kSoundSequence, kRequestExtra, kGpOutput, kOther };
  Kind kind = Kind::kOther;
  int16_t speed_mm_s = 0;
  int16_t radius_mm = 0;
  uint16_t word = 0;  // sound note, request flags or GP output word
  uint8_t id = 0;
};
// Decodes every command sub-payload of a frame's payload; false on overrun.
bool DecodeCommands(std::span<const uint8_t> payload, std::vector<Command>* out);

// Base control (id 1) with the straight / pure rotation / arc conventions of protocols.md.
struct BaseControl {
  int16_t speed_mm_s = 0;
  int16_t radius_mm = 0;
};
BaseControl ToBaseControl(double v_mps, double omega_radps);
// What a base does with a BaseControl (the mock's inverse): v in m/s, omega in rad/s.
void FromBaseControl(BaseControl control, double* v_mps, double* omega_radps);

// Frame builders; each returns the full frame bytes. `out` must hold kMaxFrameBytes.
size_t EncodeBaseControl(BaseControl control, std::span<uint8_t> out);
size_t EncodeRequestExtra(uint16_t flags, std::span<uint8_t> out);
size_t EncodeSoundSequence(uint8_t sequence, std::span<uint8_t> out);
// GP output keeps the power-rail bits of `word` (the driver keeps the last word, default 0x00F0).
size_t EncodeGpOutput(uint16_t word, std::span<uint8_t> out);
// Wraps arbitrary sub-payload bytes into a frame (used by the simulated base for feedback).
size_t EncodeFrame(std::span<const uint8_t> payload, std::span<uint8_t> out);

// A byte-stream parser: hunts AA 55, reads L, checks the XOR. On a bad checksum or length the
// frame is dropped and the hunt resumes at the byte after its AA, so a valid frame hidden
// behind garbage is still found. Partial frames are kept between Push calls.
class FrameParser {
 public:
  enum class Event { kNone, kFrame, kChecksumError, kLengthError };
  FrameParser() = default;

  // Appends bytes; bytes beyond the internal buffer are dropped and counted.
  void Push(std::span<const uint8_t> bytes);
  // Extracts the next event. For kFrame, payload() holds the frame's payload. `offset` (if not
  // null) receives the stream offset of the frame's first byte.
  Event Next(uint64_t* offset = nullptr);
  std::span<const uint8_t> payload() const { return {payload_.data(), payload_len_}; }
  uint64_t dropped_bytes() const { return dropped_; }

 private:
  void Consume(size_t n);
  std::array<uint8_t, 4 * kMaxFrameBytes> buf_{};
  size_t len_ = 0;
  uint64_t consumed_ = 0;  // stream offset of buf_[0]
  std::array<uint8_t, 255> payload_{};
  size_t payload_len_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace toponav::hal::kobuki
