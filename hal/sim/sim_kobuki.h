// A simulated Kobuki base that speaks the real byte protocol (design.md, "Simulation").
//
// Each frame it decodes the BaseControl commands the driver wrote, moves the robot 20 ms with
// the base's speed and acceleration limits (a unicycle: x' = x + v cos(yaw) dt, y' = y +
// v sin(yaw) dt, yaw' = yaw + omega dt), turns wheel travel into quantised encoder ticks with
// seeded wheel slip, integrates a gyro with seeded noise and bias, and emits one feedback frame
// (basic, inertial, cliff, current) into the driver's pipe.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "exec/byte_stream.h"
#include "exec/rng.h"
#include "exec/task.h"
#include "hal/kobuki/kobuki_protocol.h"

namespace toponav::hal::sim {

struct SimKobukiParams {
  double max_speed_mps = 0.7;
  double max_yaw_rate_radps = 3.14159;
  double max_accel_mps2 = 0.5;
  double max_yaw_accel_radps2 = 3.5;
  double wheel_base_m = kobuki::kWheelBaseM;
  double wheel_radius_m = 0.035;
  double ticks_per_rev = kobuki::kTicksPerRev;
  double wheel_slip_stddev = 0.01;
  double gyro_noise_stddev_dps = 0.1;
  double gyro_bias_dps = 0.05;
  double battery_v = 16.2;
  double frame_s = 0.020;  // the executive's minor frame
};

struct SimPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

class SimKobuki final : public exec::Environment {
 public:
  SimKobuki(const SimKobukiParams& params, uint64_t seed, SimPose start);

  // The driver's end of the serial link.
  exec::ByteStream* driver_port() { return &driver_port_; }
  // Step, then Emit: as a stand-alone environment.
  void Advance(int64_t frame, exec::Duration now) override;
  // Decodes the driver's commands and moves the robot to frame `frame`.
  void Step(int64_t frame);
  // Undoes the last Step's motion (the robot hit something) and stops the wheels.
  void Revert();
  // Emits the feedback frame for time `now` (nothing while silent).
  void Emit(exec::Duration now);
  // Fault injection: a silent base sends nothing and loses the commands it is sent.
  void set_silent(bool silent) { silent_ = silent; }
  void InjectGarbage(int bytes);

  const SimPose& pose() const { return pose_; }
  double v_mps() const { return v_; }
  double omega_radps() const { return omega_; }
  // The velocity the last BaseControl command asked for.
  double commanded_v_mps() const { return target_v_; }
  double commanded_omega_radps() const { return target_omega_; }
  // BaseControl commands decoded so far, and how many of them asked for a non-zero speed.
  uint64_t base_controls() const { return base_controls_; }
  uint64_t moving_base_controls() const { return moving_base_controls_; }
  // Bumper bits to report from the next frame on (scripted contact).
  void set_bumper(uint8_t bits) { bumper_ = bits; }

 private:
  void ApplyCommands();
  void Integrate(double dt_s);
  void EmitFeedback(exec::Duration now);

  SimKobukiParams params_;
  exec::Rng rng_;
  exec::BytePipe to_driver_{8192};
  exec::BytePipe from_driver_{8192};
  exec::PipeStream driver_port_{&to_driver_, &from_driver_};
  kobuki::FrameParser command_parser_;
  std::vector<kobuki::Command> commands_;
  std::array<uint8_t, 512> scratch_{};
  SimPose pose_;
  double v_ = 0.0;
  double omega_ = 0.0;
  double target_v_ = 0.0;
  double target_omega_ = 0.0;
  double left_ticks_ = 0.0;
  double right_ticks_ = 0.0;
  double gyro_yaw_rad_ = 0.0;
  uint8_t bumper_ = 0;
  uint64_t base_controls_ = 0;
  uint64_t moving_base_controls_ = 0;
  int64_t last_frame_ = -1;
  bool silent_ = false;
  struct Saved {
    SimPose pose;
    double left_ticks = 0, right_ticks = 0, gyro_yaw_rad = 0;
  } saved_;
};

}  // namespace toponav::hal::sim
