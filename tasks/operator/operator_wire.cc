#include "tasks/operator/operator_wire.h"

#include <algorithm>
#include <cstring>

namespace toponav::tasks {
namespace {

constexpr uint8_t kMagic0 = 'T', kMagic1 = 'O';

void PutU32(uint32_t v, uint8_t* p) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t GetU32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}
void PutF64(double d, uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, &d, sizeof v);
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
double GetF64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  double d;
  std::memcpy(&d, &v, sizeof d);
  return d;
}

}  // namespace

uint32_t Crc32(std::span<const uint8_t> bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (uint8_t b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::array<uint8_t, kOperatorFrameBytes> EncodeOperatorCommand(const OperatorCommand& c) {
  std::array<uint8_t, kOperatorFrameBytes> f{};
  f[0] = kMagic0;
  f[1] = kMagic1;
  f[2] = kOperatorWireVersion;
  f[3] = static_cast<uint8_t>(c.kind);
  PutU32(c.seq, &f[4]);
  const double values[6] = {c.x_m, c.y_m, c.yaw_rad, c.var_x, c.var_y, c.var_yaw};
  for (int i = 0; i < 6; ++i) PutF64(values[i], &f[8 + 8 * static_cast<size_t>(i)]);
  PutU32(Crc32(std::span<const uint8_t>(f.data(), 60)), &f[60]);
  return f;
}

void OperatorDecoder::Push(std::span<const uint8_t> bytes) {
  const size_t room = kBufferBytes - size_;
  const size_t n = std::min(room, bytes.size());
  std::copy_n(bytes.begin(), n, buffer_.begin() + static_cast<std::ptrdiff_t>(size_));
  size_ += n;
  dropped_bytes_ += bytes.size() - n;
}

void OperatorDecoder::Consume(size_t n) {
  std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(n),
            buffer_.begin() + static_cast<std::ptrdiff_t>(size_), buffer_.begin());
  size_ -= n;
}

bool OperatorDecoder::Next(OperatorCommand* out) {
  while (size_ > 0) {
    // Resynchronize on the magic.
    size_t start = 0;
    while (start < size_ &&
           !(buffer_[start] == kMagic0 && (start + 1 == size_ || buffer_[start + 1] == kMagic1))) {
      ++start;
    }
    if (start > 0) {
      skipped_bytes_ += start;
      Consume(start);
    }
    if (size_ < kOperatorFrameBytes) return false;
    const uint8_t* f = buffer_.data();
    const bool crc_ok =
        GetU32(f + 60) == Crc32(std::span<const uint8_t>(f, 60)) && f[2] == kOperatorWireVersion;
    const bool kind_ok = f[3] >= static_cast<uint8_t>(OperatorKind::kGoal) &&
                         f[3] <= static_cast<uint8_t>(OperatorKind::kVelocity);
    if (!crc_ok || !kind_ok) {
      ++bad_frames_;
      Consume(1);  // look for the next magic inside this frame
      continue;
    }
    out->kind = static_cast<OperatorKind>(f[3]);
    out->seq = GetU32(f + 4);
    double* fields[6] = {&out->x_m,   &out->y_m,   &out->yaw_rad,
                         &out->var_x, &out->var_y, &out->var_yaw};
    for (size_t i = 0; i < 6; ++i) *fields[i] = GetF64(f + 8 + 8 * i);
    Consume(kOperatorFrameBytes);
    return true;
  }
  return false;
}

}  // namespace toponav::tasks
