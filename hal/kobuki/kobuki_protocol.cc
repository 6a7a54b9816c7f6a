#include "hal/kobuki/kobuki_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace toponav::hal::kobuki {
namespace {

constexpr uint8_t kHeader0 = 0xAA;
constexpr uint8_t kHeader1 = 0x55;
constexpr double kHalfWheelBaseMm = kWheelBaseM * 1000.0 / 2.0;  // 115 mm

uint16_t U16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
int16_t S16(const uint8_t* p) { return static_cast<int16_t>(U16(p)); }
uint32_t U32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

int16_t ClampI16(double v) {
  const double lo = std::numeric_limits<int16_t>::min();
  const double hi = std::numeric_limits<int16_t>::max();
  if (!(v == v)) return 0;
  return static_cast<int16_t>(std::clamp(v, lo, hi));
}

void DecodeBasic(const uint8_t* d, BaseFeedback* b) {
  b->device_time_ms = U16(d);
  b->bumper = d[2];
  b->wheel_drop = d[3];
  b->cliff = d[4];
  b->left_encoder = U16(d + 5);
  b->right_encoder = U16(d + 7);
  b->left_pwm = static_cast<int8_t>(d[9]);
  b->right_pwm = static_cast<int8_t>(d[10]);
  b->buttons = d[11];
  b->charger = d[12];
  b->battery_v = d[13] * 0.1;
  b->overcurrent = d[14];
}

bool DecodeGyro(const uint8_t* d, uint8_t len, Feedback* out) {
  if (len < 2) return false;
  const int words = d[1];
  if (words % 3 != 0 || 2 + 2 * words != len || words / 3 > 3) return false;
  out->gyro_frame_id = d[0];
  out->gyro_samples = words / 3;
  for (int s = 0; s < out->gyro_samples; ++s) {
    const uint8_t* p = d + 2 + 6 * s;
    const double x = S16(p) * kGyroDpsPerDigit;
    const double y = S16(p + 2) * kGyroDpsPerDigit;
    const double z = S16(p + 4) * kGyroDpsPerDigit;
    out->gyro_dps[static_cast<size_t>(s)] = {-y, x, z};  // sensor to robot frame
  }
  out->has_gyro = true;
  return true;
}

// Decodes one sub-payload; false when its length is wrong for its id.
bool DecodeSubPayload(uint8_t id, const uint8_t* d, uint8_t len, Feedback* out) {
  BaseFeedback& b = out->base;
  switch (id) {
    case 1:
      if (len != 15) return false;
      DecodeBasic(d, &b);
      out->has_basic = true;
      return true;
    case 3:
      if (len != 3) return false;
      out->dock_ir = {d[0], d[1], d[2]};
      out->has_dock_ir = true;
      return true;
    case 4:
      if (len != 7) return false;
      out->raw_angle_cdeg = U16(d);
      out->raw_rate_cdps = S16(d + 2);
      b.has_inertial = true;
      b.gyro_angle_rad = S16(d) * 0.01 * M_PI / 180.0;
      b.gyro_rate_radps = S16(d + 2) * 0.01 * M_PI / 180.0;
      out->has_inertial = true;
      return true;
    case 5:
      if (len != 6) return false;
      b.cliff_adc = {U16(d), U16(d + 2), U16(d + 4)};
      out->has_cliff = true;
      return true;
    case 6:
      if (len != 2) return false;
      b.current_a = {d[0] * 0.01, d[1] * 0.01};
      out->has_current = true;
      return true;
    case 10:
    case 11: {
      if (len != 4 && len != 2) return false;
      const uint32_t v = len == 4 ? U32(d) : U16(d);
      (id == 10 ? out->hardware_version : out->firmware_version) = v;
      return true;
    }
    case 13:
      return DecodeGyro(d, len, out);
    case 16:
      if (len != 16) return false;
      out->gp_digital_in = U16(d);
      for (size_t i = 0; i < 4; ++i) out->gp_analog_in[i] = U16(d + 2 + 2 * i);
      out->has_gp_input = true;
      return true;
    default:
      ++out->unknown_subpayloads;  // UDID (19), controller info (21), future ids
      return true;
  }
}

}  // namespace

bool DecodeFeedback(std::span<const uint8_t> payload, Feedback* out) {
  *out = Feedback{};
  size_t i = 0;
  while (i < payload.size()) {
    if (payload.size() - i < 2) return false;
    const uint8_t id = payload[i];
    const uint8_t len = payload[i + 1];
    if (len > payload.size() - i - 2) return false;  // "Malformed sub-payload"
    if (!DecodeSubPayload(id, payload.data() + i + 2, len, out)) return false;
    i += 2U + len;
  }
  return true;
}

bool DecodeCommands(std::span<const uint8_t> payload, std::vector<Command>* out) {
  size_t i = 0;
  while (i < payload.size()) {
    if (payload.size() - i < 2) return false;
    const uint8_t id = payload[i];
    const uint8_t len = payload[i + 1];
    if (len > payload.size() - i - 2) return false;
    const uint8_t* d = payload.data() + i + 2;
    Command c;
    c.id = id;
    if (id == 1 && len == 4) {
      c.kind = Command::Kind::kBaseControl;
      c.speed_mm_s = S16(d);
      c.radius_mm = S16(d + 2);
    } else if (id == 3 && len == 3) {
      c.kind = Command::Kind::kSound;
      c.word = U16(d);
    } else if (id == 4 && len == 1) {
      c.kind = Command::Kind::kSoundSequence;
      c.word = d[0];
    } else if (id == 9 && len == 2) {
      c.kind = Command::Kind::kRequestExtra;
      c.word = U16(d);
    } else if (id == 12 && len == 2) {
      c.kind = Command::Kind::kGpOutput;
      c.word = U16(d);
    }
    out->push_back(c);
    i += 2U + len;
  }
  return true;
}

BaseControl ToBaseControl(double v_mps, double omega_radps) {
  if (!std::isfinite(v_mps) || !std::isfinite(omega_radps)) return {};
  if (std::abs(omega_radps) < 1e-4) return {ClampI16(1000.0 * v_mps), 0};
  const double radius_mm = 1000.0 * v_mps / omega_radps;
  if (std::abs(v_mps) < 1e-9 || std::abs(radius_mm) <= 1.0) {
    return {ClampI16(kHalfWheelBaseMm * omega_radps), 1};
  }
  const double outer = radius_mm > 0 ? radius_mm + kHalfWheelBaseMm : radius_mm - kHalfWheelBaseMm;
  return {ClampI16(outer * omega_radps), ClampI16(radius_mm)};
}

void FromBaseControl(BaseControl control, double* v_mps, double* omega_radps) {
  const double speed = control.speed_mm_s;
  if (control.radius_mm == 0) {
    *v_mps = speed / 1000.0;
    *omega_radps = 0.0;
    return;
  }
  if (control.radius_mm == 1 || control.radius_mm == -1) {
    *v_mps = 0.0;
    *omega_radps = 2.0 * speed / (kWheelBaseM * 1000.0);
    return;
  }
  const double r = control.radius_mm;
  const double omega = speed / (r > 0 ? r + kHalfWheelBaseMm : r - kHalfWheelBaseMm);
  *omega_radps = omega;
  *v_mps = omega * r / 1000.0;
}

size_t EncodeFrame(std::span<const uint8_t> payload, std::span<uint8_t> out) {
  const size_t n = std::min<size_t>(payload.size(), 255);
  if (out.size() < n + 4) return 0;
  out[0] = kHeader0;
  out[1] = kHeader1;
  out[2] = static_cast<uint8_t>(n);
  uint8_t cs = out[2];
  for (size_t i = 0; i < n; ++i) {
    out[3 + i] = payload[i];
    cs ^= payload[i];
  }
  out[3 + n] = cs;
  return n + 4;
}

size_t EncodeBaseControl(BaseControl control, std::span<uint8_t> out) {
  const auto s = static_cast<uint16_t>(control.speed_mm_s);
  const auto r = static_cast<uint16_t>(control.radius_mm);
  const std::array<uint8_t, 6> payload = {1,
                                          4,
                                          static_cast<uint8_t>(s & 0xFF),
                                          static_cast<uint8_t>(s >> 8),
                                          static_cast<uint8_t>(r & 0xFF),
                                          static_cast<uint8_t>(r >> 8)};
  return EncodeFrame(payload, out);
}

size_t EncodeRequestExtra(uint16_t flags, std::span<uint8_t> out) {
  const std::array<uint8_t, 4> payload = {9, 2, static_cast<uint8_t>(flags & 0xFF),
                                          static_cast<uint8_t>(flags >> 8)};
  return EncodeFrame(payload, out);
}

size_t EncodeSoundSequence(uint8_t sequence, std::span<uint8_t> out) {
  const std::array<uint8_t, 3> payload = {4, 1, sequence};
  return EncodeFrame(payload, out);
}

size_t EncodeGpOutput(uint16_t word, std::span<uint8_t> out) {
  const std::array<uint8_t, 4> payload = {12, 2, static_cast<uint8_t>(word & 0xFF),
                                          static_cast<uint8_t>(word >> 8)};
  return EncodeFrame(payload, out);
}

void FrameParser::Push(std::span<const uint8_t> bytes) {
  const size_t n = std::min(bytes.size(), buf_.size() - len_);
  std::memcpy(buf_.data() + len_, bytes.data(), n);
  len_ += n;
  dropped_ += bytes.size() - n;
}

void FrameParser::Consume(size_t n) {
  std::memmove(buf_.data(), buf_.data() + n, len_ - n);
  len_ -= n;
  consumed_ += n;
}

FrameParser::Event FrameParser::Next(uint64_t* offset) {
  // Hunt for AA 55; keep a trailing AA that may start a header.
  size_t start = 0;
  while (start + 1 < len_ && !(buf_[start] == kHeader0 && buf_[start + 1] == kHeader1)) ++start;
  if (start + 1 >= len_ && len_ > 0 && buf_[len_ - 1] != kHeader0) start = len_;
  if (start > 0) Consume(std::min(start, len_));
  if (len_ < 3) return Event::kNone;
  if (offset != nullptr) *offset = consumed_;
  const size_t payload_len = buf_[2];
  if (payload_len < 3) {
    Consume(1);
    return Event::kLengthError;
  }
  if (len_ < payload_len + 4) return Event::kNone;
  uint8_t cs = 0;
  for (size_t i = 2; i < payload_len + 4; ++i) cs ^= buf_[i];
  if (cs != 0) {
    Consume(1);  // resume the hunt right after this AA
    return Event::kChecksumError;
  }
  std::memcpy(payload_.data(), buf_.data() + 3, payload_len);
  payload_len_ = payload_len;
  Consume(payload_len + 4);
  return Event::kFrame;
}

}  // namespace toponav::hal::kobuki
