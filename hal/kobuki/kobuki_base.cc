#include "hal/kobuki/kobuki_base.h"

namespace toponav::hal::kobuki {

bool KobukiBase::Poll(BaseFeedback* latest) {
  // Bounded: at most 8 reads (4 KB, 50 frames) per poll.
  health_.dropped_bytes = exec::ReadInto(port_, read_buf_, 8, &parser_);
  bool got = false;
  while (true) {
    const FrameParser::Event event = parser_.Next();
    if (event == FrameParser::Event::kNone) break;
    if (event == FrameParser::Event::kChecksumError || event == FrameParser::Event::kLengthError) {
      ++health_.checksum_errors;
      continue;
    }
    if (!DecodeFeedback(parser_.payload(), &feedback_) || !feedback_.has_basic) {
      ++health_.malformed;
      continue;
    }
    *latest = feedback_.base;
    ++health_.frames_ok;
    got = true;
  }
  if (got) {
    empty_polls_ = 0;
    health_.connected = true;
  } else if (++empty_polls_ == timeout_polls_) {
    ++health_.timeouts;
    health_.connected = false;
  }
  return got;
}

bool KobukiBase::SendVelocity(double v_mps, double omega_radps) {
  const size_t n = EncodeBaseControl(ToBaseControl(v_mps, omega_radps), write_buf_);
  return port_->Write({write_buf_.data(), n});
}

bool KobukiBase::SetLeds(uint8_t leds) {
  gp_word_ = static_cast<uint16_t>((gp_word_ & ~0x0F00U) | ((leds & 0x0FU) << 8));
  const size_t n = EncodeGpOutput(gp_word_, write_buf_);
  return port_->Write({write_buf_.data(), n});
}

bool KobukiBase::PlaySound(uint8_t sequence) {
  if (sequence > 6) return false;
  const size_t n = EncodeSoundSequence(sequence, write_buf_);
  return port_->Write({write_buf_.data(), n});
}

}  // namespace toponav::hal::kobuki
