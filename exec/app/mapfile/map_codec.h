// The map file's byte layout (docs/map_format.md) as the encoder and the decoder share it: the
// section tags, the header sizes, the bounds on counts, the checksum, and the little-endian writer
// and reader. Internal to exec/app/mapfile/ (map_file.cc encodes, map_file_decode.cc decodes).
#pragma once

#include <zlib.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::app::mapfile::codec {

static_assert(std::endian::native == std::endian::little, "the map file is little-endian");

// The sections, in file order; each appears exactly once in version 1.
constexpr std::array<const char*, 6> kTags = {"META", "NODE", "EDGE", "PLAC", "MEMO", "SLNK"};
constexpr size_t kHeaderBytes = 16;         // magic, version, section count
constexpr size_t kSectionHeaderBytes = 16;  // tag, crc32, length
// Bounds on counts, so that a corrupt count cannot ask for gigabytes.
constexpr uint32_t kMaxNodes = 1u << 20;
constexpr uint32_t kMaxPoints = 1u << 16;  // per node
constexpr uint32_t kMaxDims = 4096;

inline uint32_t Crc32(const uint8_t* data, size_t n) {
  return static_cast<uint32_t>(crc32(crc32(0L, Z_NULL, 0), data, static_cast<uInt>(n)));
}

class Writer {
 public:
  template <typename T>
  void Put(T v) {
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  void PutPose(const algorithms::Pose2d& p) {
    Put(p.x_m);
    Put(p.y_m);
    Put(p.yaw_rad);
  }
  void PutFloats(const std::vector<float>& v) {
    for (float f : v) Put(f);
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

// Reads a section's payload; every failure names the file and the absolute byte offset.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size, size_t base, const std::string& where)
      : data_(data), size_(size), base_(base), where_(where) {}
  template <typename T>
  bool Get(T* v, const char* what) {
    if (size_ - at_ < sizeof(T)) return Fail(std::string("truncated reading ") + what);
    std::memcpy(v, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool GetFinite(double* v, const char* what) {
    const size_t at = at_;
    if (!Get(v, what)) return false;
    if (!std::isfinite(*v)) return FailAt(at, std::string(what) + " is not finite");
    return true;
  }
  bool GetPose(algorithms::Pose2d* p, const char* what) {
    return GetFinite(&p->x_m, what) && GetFinite(&p->y_m, what) && GetFinite(&p->yaw_rad, what);
  }
  bool GetFloats(size_t n, std::vector<float>* v, const char* what) {
    if ((size_ - at_) / sizeof(float) < n) return Fail(std::string("truncated reading ") + what);
    v->resize(n);
    for (size_t i = 0; i < n; ++i) {
      const size_t at = at_;
      if (!Get(&(*v)[i], what)) return false;
      if (!std::isfinite((*v)[i])) return FailAt(at, std::string(what) + " is not finite");
    }
    return true;
  }
  // A count, refused above `max`.
  bool GetCount(uint32_t* n, uint32_t max, const char* what) {
    const size_t at = at_;
    if (!Get(n, what)) return false;
    if (*n > max) {
      return FailAt(at, std::string(what) + " " + std::to_string(*n) + " is above the limit " +
                            std::to_string(max));
    }
    return true;
  }
  bool Fail(const std::string& message) { return FailAt(at_, message); }
  bool FailAt(size_t at, const std::string& message) {
    if (error_.empty()) {
      error_ = where_ + ": byte offset " + std::to_string(base_ + at) + ": " + message;
    }
    return false;
  }
  size_t pos() const { return at_; }  // within the section
  bool AtEnd() { return at_ == size_ || Fail("unexpected bytes after the section's content"); }
  const std::string& error() const { return error_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t base_;
  size_t at_ = 0;
  std::string where_;
  std::string error_;
};

}  // namespace toponav::app::mapfile::codec
