// The simulated robot in its world: the Kobuki base, two URG-04LX (front and rear, together
// 360 degrees), obstacles that appear on schedule, injected device faults and collision
// detection. Each frame: obstacles and faults update, the base moves (a move that would overlap a
// wall is undone and presses the bumper), the base emits feedback, the lasers answer commands and
// emit their scans. The lasers sample the robot's pose at each step's own time (interpolated
// between frames), so the scan distortion of a moving robot is real.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "exec/task.h"
#include "hal/sim/scenario.h"
#include "hal/sim/sim_camera.h"
#include "hal/sim/sim_kobuki.h"
#include "hal/sim/sim_urg.h"

namespace toponav::hal::sim {

struct LaserMount {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct SimEnvironmentParams {
  SimKobukiParams base;
  SimUrgParams laser;
  SimCameraParams camera;
  double robot_radius_m = 0.177;
  LaserMount front{0.10, 0.0, 0.0};
  LaserMount rear{-0.10, 0.0, M_PI};
};

class SimEnvironment final : public exec::Environment {
 public:
  SimEnvironment(const SimEnvironmentParams& params, algorithms::OccupancyGrid world,
                 const Scenario& scenario, uint64_t seed);
  ~SimEnvironment() override;

  exec::ByteStream* base_port() { return kobuki_.driver_port(); }
  exec::ByteStream* front_laser_port() { return front_->driver_port(); }
  exec::ByteStream* rear_laser_port() { return rear_->driver_port(); }
  exec::ByteStream* camera_port() { return camera_.driver_port(); }
  // Paints each room its own way for the camera (sim_camera.h); `rooms` outlives the run.
  void SetRoomPaint(const algorithms::RoomMap* rooms, uint64_t paint_seed) {
    camera_.SetRoomPaint(rooms, paint_seed);
  }
  void Advance(int64_t frame, exec::Duration now) override;

  const SimPose& pose() const { return kobuki_.pose(); }
  const SimKobuki& base() const { return kobuki_; }
  SimKobuki& base() { return kobuki_; }
  const algorithms::OccupancyGrid& world() const { return world_; }
  int collisions() const { return collisions_; }
  // Bumper bits pressed regardless of contact (scripted contact for tests), OR-ed with contact.
  void set_scripted_bumper(uint8_t bits) { scripted_bumper_ = bits; }
  int obstacles_appeared() const { return obstacles_appeared_; }

 private:
  class Beam;
  SimPose PoseAt(double t_s) const;
  void ApplyFaults(double t_s, double dt_s);

  SimEnvironmentParams params_;
  algorithms::OccupancyGrid world_;
  Scenario scenario_;
  SimKobuki kobuki_;
  std::unique_ptr<Beam> front_beam_;
  std::unique_ptr<Beam> rear_beam_;
  std::unique_ptr<SimUrg> front_;
  std::unique_ptr<SimUrg> rear_;
  SimCamera camera_;
  std::vector<unsigned char> appeared_;
  // Robot poses of the last frames, for step-timed laser sampling.
  static constexpr size_t kHistory = 16;
  std::array<std::pair<double, SimPose>, kHistory> history_{};
  size_t history_len_ = 0;
  size_t history_head_ = 0;
  bool in_contact_ = false;
  uint8_t scripted_bumper_ = 0;
  int collisions_ = 0;
  int obstacles_appeared_ = 0;
  double last_t_s_ = 0.0;
};

}  // namespace toponav::hal::sim
