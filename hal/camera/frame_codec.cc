#include "hal/camera/frame_codec.h"

#include <algorithm>
#include <cstring>

#include "exec/hash.h"

namespace toponav::hal::camera {
namespace {

constexpr uint8_t kMagic[4] = {'T', 'C', 'A', 'M'};

uint16_t U16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

}  // namespace

void EncodeFrame(int width, int height, uint32_t seq, std::span<const uint8_t> gray,
                 std::vector<uint8_t>* out) {
  const size_t at = out->size();
  out->insert(out->end(), kMagic, kMagic + 4);
  out->push_back(static_cast<uint8_t>(width & 0xFF));
  out->push_back(static_cast<uint8_t>(width >> 8));
  out->push_back(static_cast<uint8_t>(height & 0xFF));
  out->push_back(static_cast<uint8_t>(height >> 8));
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<uint8_t>(seq >> (8 * i)));
  out->insert(out->end(), gray.begin(), gray.end());
  exec::Hasher h;
  h.AddBytes(out->data() + at, out->size() - at);
  const uint64_t check = h.digest();
  for (int i = 0; i < 8; ++i) out->push_back(static_cast<uint8_t>(check >> (8 * i)));
}

StreamCamera::StreamCamera(exec::ByteStream* port, int timeout_polls)
    : port_(port),
      timeout_polls_(timeout_polls),
      buf_(2 * (kHeaderBytes + Panorama::kWidth * Panorama::kHeight + 8)) {}

bool StreamCamera::Poll(Panorama* latest) {
  bool got = false;
  bool any = false;
  while (true) {
    const size_t room = buf_.size() - len_;
    const size_t n = port_->Read({read_buf_.data(), std::min(room, read_buf_.size())});
    if (n > 0) {
      std::memcpy(buf_.data() + len_, read_buf_.data(), n);
      len_ += n;
      any = true;
    }
    // Parse what is buffered.
    while (len_ >= kHeaderBytes) {
      if (std::memcmp(buf_.data(), kMagic, 4) != 0) {
        // Hunt for the next magic.
        size_t skip = 1;
        while (skip + 4 <= len_ && std::memcmp(buf_.data() + skip, kMagic, 4) != 0) ++skip;
        if (skip + 4 > len_) skip = len_ >= 3 ? len_ - 3 : 0;
        if (skip == 0) break;
        std::memmove(buf_.data(), buf_.data() + skip, len_ - skip);
        len_ -= skip;
        continue;
      }
      const size_t w = U16(buf_.data() + 4), h = U16(buf_.data() + 6);
      const size_t total = kHeaderBytes + w * h + 8;
      if (w * h > kMaxPixels || total > buf_.size()) {
        ++health_.bad_frames;  // a frame we could not hold: skip its magic and hunt on
        std::memmove(buf_.data(), buf_.data() + 1, len_ - 1);
        --len_;
        continue;
      }
      if (len_ < total) break;
      exec::Hasher check;
      check.AddBytes(buf_.data(), total - 8);
      uint64_t sent = 0;
      std::memcpy(&sent, buf_.data() + total - 8, 8);
      if (sent != check.digest() || w != Panorama::kWidth || h != Panorama::kHeight) {
        ++health_.bad_frames;
      } else {
        std::memcpy(&latest->device_seq, buf_.data() + 8, 4);
        std::memcpy(latest->gray.data(), buf_.data() + kHeaderBytes, w * h);
        ++health_.frames_ok;
        got = true;
      }
      std::memmove(buf_.data(), buf_.data() + total, len_ - total);
      len_ -= total;
    }
    if (n == 0 || len_ == buf_.size()) break;
  }
  if (any) {
    idle_polls_ = 0;
    health_.connected = true;
  } else if (++idle_polls_ == timeout_polls_) {
    ++health_.timeouts;
    health_.connected = false;
  }
  return got;
}

}  // namespace toponav::hal::camera
