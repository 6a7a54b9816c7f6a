// ROS 1 wire encoding (little-endian scalars, uint32 length-prefixed strings and arrays): a
// bounds-checked reader for untrusted log bytes and an appending writer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace toponav::exec::log {

// Little-endian cursor over a serialized ROS message with bounds checks.
class RosCursor {
 public:
  RosCursor(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool U32(uint32_t* v);
  bool U64(uint64_t* v);
  bool I64(int64_t* v);
  bool F64(double* v);
  bool String(std::string* s);
  template <typename T>
  bool Vector(std::vector<T>* v);
  bool Skip(size_t n);
  size_t remaining() const { return size_ - pos_; }

 private:
  bool Bytes(void* out, size_t n);
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

template <typename T>
bool RosCursor::Vector(std::vector<T>* v) {
  uint32_t n = 0;
  if (!U32(&n) || static_cast<size_t>(n) * sizeof(T) > remaining()) return false;
  v->resize(n);
  return Bytes(v->data(), n * sizeof(T));
}

class RosWriter {
 public:
  explicit RosWriter(std::vector<uint8_t>* out) : out_(out) {}
  template <typename T>
  void Scalar(T v) {
    const size_t at = out_->size();
    out_->resize(at + sizeof(T));
    std::memcpy(out_->data() + at, &v, sizeof(T));
  }
  void String(std::string_view s) {
    Scalar(static_cast<uint32_t>(s.size()));
    out_->insert(out_->end(), s.begin(), s.end());
  }
  template <typename T>
  void Vector(const std::vector<T>& v) {
    Scalar(static_cast<uint32_t>(v.size()));
    const size_t at = out_->size();
    out_->resize(at + v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(out_->data() + at, v.data(), v.size() * sizeof(T));
  }

 private:
  std::vector<uint8_t>* out_;
};

}  // namespace toponav::exec::log
