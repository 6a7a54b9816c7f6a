#include "exec/byte_stream.h"

#include <algorithm>

namespace toponav::exec {

size_t BytePipe::Push(std::span<const uint8_t> bytes) {
  const size_t n = std::min(bytes.size(), buffer_.size() - size_);
  for (size_t i = 0; i < n; ++i) {
    buffer_[(head_ + size_ + i) % buffer_.size()] = bytes[i];
  }
  size_ += n;
  dropped_ += bytes.size() - n;
  return n;
}

size_t BytePipe::Pop(std::span<uint8_t> out) {
  const size_t n = std::min(out.size(), size_);
  for (size_t i = 0; i < n; ++i) {
    out[i] = buffer_[(head_ + i) % buffer_.size()];
  }
  head_ = (head_ + n) % std::max<size_t>(buffer_.size(), 1);
  size_ -= n;
  return n;
}

}  // namespace toponav::exec
