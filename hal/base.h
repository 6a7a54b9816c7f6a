// The mobile base as the tasks see it (design.md, "HAL"): feedback in SI units, a velocity
// command, and health counters. Polling never blocks the frame.
#pragma once

#include <array>
#include <cstdint>

namespace toponav::hal {

struct BaseFeedback {
  uint16_t device_time_ms = 0;  // the base's own millisecond counter (wraps at 65536)
  uint8_t bumper = 0;           // bits: 1 right, 2 centre, 4 left
  uint8_t wheel_drop = 0;       // bits: 1 right, 2 left
  uint8_t cliff = 0;            // bits: 1 right, 2 centre, 4 left
  uint16_t left_encoder = 0;    // ticks, wraps at 65536
  uint16_t right_encoder = 0;
  int8_t left_pwm = 0;
  int8_t right_pwm = 0;
  uint8_t buttons = 0;
  uint8_t charger = 0;
  double battery_v = 0.0;
  uint8_t overcurrent = 0;  // bits: 1 left, 2 right
  bool has_inertial = false;
  double gyro_angle_rad = 0.0;  // the base's integrated heading, CCW positive
  double gyro_rate_radps = 0.0;
  std::array<uint16_t, 3> cliff_adc{};  // right, centre, left
  std::array<double, 2> current_a{};    // left, right
};

struct BaseHealth {
  bool connected = false;
  uint64_t frames_ok = 0;
  uint64_t checksum_errors = 0;
  uint64_t malformed = 0;
  uint64_t timeouts = 0;
  uint64_t dropped_bytes = 0;  // read but dropped: the parser's buffer was full
};

class Base {
 public:
  virtual ~Base() = default;
  // Reads what the port has; returns true and fills *latest when at least one complete feedback
  // frame arrived since the last call (the newest one wins).
  virtual bool Poll(BaseFeedback* latest) = 0;
  // Sends a velocity command (m/s, rad/s, REP-103). False when the device is gone.
  virtual bool SendVelocity(double v_mps, double omega_radps) = 0;
  // LEDs: bits 0x01 LED1 red, 0x02 LED1 green, 0x04 LED2 red, 0x08 LED2 green.
  virtual bool SetLeds(uint8_t leds) = 0;
  // A built-in sound sequence (Kobuki: 0 on, 1 off, 2 recharge, 3 button, 4 error, 5 clean
  // start, 6 clean end).
  virtual bool PlaySound(uint8_t sequence) = 0;
  virtual BaseHealth health() const = 0;
};

}  // namespace toponav::hal
