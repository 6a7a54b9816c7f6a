// The Kobuki backend of hal::Base over any byte stream: a serial port (libserial), a
// pseudo-terminal, the simulated base's in-memory pipe, or a replayed log. Reads are bounded and
// never block; partial frames stay in the parser between polls.
#pragma once

#include <array>
#include <cstdint>

#include "exec/byte_stream.h"
#include "hal/base.h"
#include "hal/kobuki/kobuki_protocol.h"

namespace toponav::hal::kobuki {

class KobukiBase final : public Base {
 public:
  // With no valid frame in `timeout_polls` consecutive polls the base counts as disconnected
  // (kobuki_core's 0.1 s: the stack derives the count from its frame length).
  explicit KobukiBase(exec::ByteStream* port, int timeout_polls = 5)
      : port_(port), timeout_polls_(timeout_polls) {}

  bool Poll(BaseFeedback* latest) override;
  bool SendVelocity(double v_mps, double omega_radps) override;
  // GP output is one word: the LED bits are overlaid on the last word sent, so the power rails
  // (0x00F0, on by default) stay on; sending 0 would cut the accessory power.
  bool SetLeds(uint8_t leds) override;
  bool PlaySound(uint8_t sequence) override;
  uint16_t gp_output_word() const { return gp_word_; }
  BaseHealth health() const override { return health_; }

 private:
  exec::ByteStream* port_;
  FrameParser parser_;
  Feedback feedback_;
  BaseHealth health_;
  int timeout_polls_;
  int empty_polls_ = 0;
  uint16_t gp_word_ = 0x00F0;
  std::array<uint8_t, 512> read_buf_{};
  std::array<uint8_t, kMaxFrameBytes> write_buf_{};
};

}  // namespace toponav::hal::kobuki
