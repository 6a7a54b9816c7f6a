#include "hal/sim/sim_kobuki.h"

#include <algorithm>
#include <cmath>

namespace toponav::hal::sim {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

double Approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

void PutU16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}

}  // namespace

SimKobuki::SimKobuki(const SimKobukiParams& params, uint64_t seed, SimPose start)
    : params_(params), rng_(seed), pose_(start) {
  commands_.reserve(16);
}

void SimKobuki::ApplyCommands() {
  std::array<uint8_t, 256> buf{};
  while (true) {
    const size_t n = from_driver_.Pop(buf);
    if (n == 0) break;
    if (!silent_) command_parser_.Push({buf.data(), n});  // unplugged: commands are lost
  }
  while (true) {
    const kobuki::FrameParser::Event e = command_parser_.Next();
    if (e == kobuki::FrameParser::Event::kNone) break;
    if (e != kobuki::FrameParser::Event::kFrame) continue;
    commands_.clear();
    if (!kobuki::DecodeCommands(command_parser_.payload(), &commands_)) continue;
    for (const kobuki::Command& c : commands_) {
      if (c.kind != kobuki::Command::Kind::kBaseControl) continue;
      kobuki::FromBaseControl({c.speed_mm_s, c.radius_mm}, &target_v_, &target_omega_);
      ++base_controls_;
      if (c.speed_mm_s != 0) ++moving_base_controls_;
    }
  }
}

void SimKobuki::Integrate(double dt_s) {
  const double tv = std::clamp(target_v_, -params_.max_speed_mps, params_.max_speed_mps);
  const double tw =
      std::clamp(target_omega_, -params_.max_yaw_rate_radps, params_.max_yaw_rate_radps);
  v_ = Approach(v_, tv, params_.max_accel_mps2 * dt_s);
  omega_ = Approach(omega_, tw, params_.max_yaw_accel_radps2 * dt_s);
  const double mid_yaw = pose_.yaw_rad + 0.5 * omega_ * dt_s;
  pose_.x_m += v_ * std::cos(mid_yaw) * dt_s;
  pose_.y_m += v_ * std::sin(mid_yaw) * dt_s;
  pose_.yaw_rad = std::remainder(pose_.yaw_rad + omega_ * dt_s, 2.0 * M_PI);

  // Wheels slip a little: the encoders see the commanded wheel travel times (1 + noise).
  const double half_b = 0.5 * params_.wheel_base_m;
  const double m_per_tick = 2.0 * M_PI * params_.wheel_radius_m / params_.ticks_per_rev;
  const double left_m =
      (v_ - omega_ * half_b) * dt_s * (1.0 + rng_.Normal(0.0, params_.wheel_slip_stddev));
  const double right_m =
      (v_ + omega_ * half_b) * dt_s * (1.0 + rng_.Normal(0.0, params_.wheel_slip_stddev));
  left_ticks_ += left_m / m_per_tick;
  right_ticks_ += right_m / m_per_tick;

  const double rate_dps =
      omega_ * kDegPerRad + params_.gyro_bias_dps + rng_.Normal(0.0, params_.gyro_noise_stddev_dps);
  gyro_yaw_rad_ = std::remainder(gyro_yaw_rad_ + rate_dps / kDegPerRad * dt_s, 2.0 * M_PI);
}

void SimKobuki::EmitFeedback(exec::Duration now) {
  // basic (15) + inertial (7) + cliff (6) + current (2), each with its 2-byte sub-header.
  std::array<uint8_t, 17 + 9 + 8 + 4> p{};
  uint8_t* b = p.data();
  b[0] = 1;
  b[1] = 15;
  PutU16(b + 2, static_cast<uint16_t>((now.count() / 1'000'000) & 0xFFFF));
  b[4] = bumper_;
  PutU16(b + 7, static_cast<uint16_t>(static_cast<int64_t>(std::floor(left_ticks_)) & 0xFFFF));
  PutU16(b + 9, static_cast<uint16_t>(static_cast<int64_t>(std::floor(right_ticks_)) & 0xFFFF));
  b[15] = static_cast<uint8_t>(std::lround(params_.battery_v * 10.0));
  uint8_t* in = b + 17;
  in[0] = 4;
  in[1] = 7;
  PutU16(in + 2, static_cast<uint16_t>(
                     static_cast<int16_t>(std::lround(gyro_yaw_rad_ * kDegPerRad * 100.0))));
  PutU16(in + 4,
         static_cast<uint16_t>(static_cast<int16_t>(std::lround(omega_ * kDegPerRad * 100.0))));
  uint8_t* cl = in + 9;
  cl[0] = 5;
  cl[1] = 6;
  for (int i = 0; i < 3; ++i) PutU16(cl + 2 + 2 * i, 2000);
  uint8_t* cu = cl + 8;
  cu[0] = 6;
  cu[1] = 2;
  cu[2] = static_cast<uint8_t>(std::min(255.0, 5.0 + 40.0 * std::abs(v_)));
  cu[3] = cu[2];
  const size_t n = kobuki::EncodeFrame(p, scratch_);
  to_driver_.Push({scratch_.data(), n});
}

void SimKobuki::Step(int64_t frame) {
  saved_ = {pose_, left_ticks_, right_ticks_, gyro_yaw_rad_};
  if (last_frame_ >= 0) {
    ApplyCommands();
    Integrate(static_cast<double>(frame - last_frame_) * params_.frame_s);
  }
  last_frame_ = frame;
}

void SimKobuki::Revert() {
  pose_ = saved_.pose;
  left_ticks_ = saved_.left_ticks;
  right_ticks_ = saved_.right_ticks;
  gyro_yaw_rad_ = saved_.gyro_yaw_rad;
  v_ = 0.0;
  omega_ = 0.0;
}

void SimKobuki::Emit(exec::Duration now) {
  if (!silent_) EmitFeedback(now);
}

void SimKobuki::InjectGarbage(int bytes) {
  for (int i = 0; i < bytes; ++i) {
    const auto b = static_cast<uint8_t>(rng_.NextU64() & 0xFF);
    to_driver_.Push({&b, 1});
  }
}

void SimKobuki::Advance(int64_t frame, exec::Duration now) {
  Step(frame);
  Emit(now);
}

}  // namespace toponav::hal::sim
