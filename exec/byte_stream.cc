#include "exec/byte_stream.h"

#include <algorithm>
#include <cstring>

namespace toponav::exec {

size_t BytePipe::Push(std::span<const uint8_t> bytes) {
  const size_t cap = buffer_.size();
  const size_t n = std::min(bytes.size(), cap - size_);
  // At most two contiguous pieces: up to the end of the ring, then from its start.
  const size_t tail = (head_ + size_) % std::max<size_t>(cap, 1);
  const size_t first = std::min(n, cap - tail);
  if (first > 0) std::memcpy(buffer_.data() + tail, bytes.data(), first);
  if (n > first) std::memcpy(buffer_.data(), bytes.data() + first, n - first);
  size_ += n;
  dropped_ += bytes.size() - n;
  return n;
}

size_t BytePipe::Pop(std::span<uint8_t> out) {
  const size_t cap = buffer_.size();
  const size_t n = std::min(out.size(), size_);
  const size_t first = std::min(n, cap - head_);
  if (first > 0) std::memcpy(out.data(), buffer_.data() + head_, first);
  if (n > first) std::memcpy(out.data() + first, buffer_.data(), n - first);
  head_ = (head_ + n) % std::max<size_t>(cap, 1);
  size_ -= n;
  return n;
}

}  // namespace toponav::exec
