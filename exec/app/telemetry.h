// Telemetry of a run: at 10 Hz it writes /odom, /cmd_vel and /tf to the log (if recording) and
// keeps the track (odometry and, in simulation, ground truth) for the run picture.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exec/executive.h"
#include "exec/recorder.h"
#include "hal/sim/sim_kobuki.h"
#include "tasks/messages.h"

namespace toponav::app {

struct TrackPoint {
  double t_s = 0.0;
  double odom_x_m = 0.0;
  double odom_y_m = 0.0;
  double truth_x_m = 0.0;
  double truth_y_m = 0.0;
  uint8_t stop_reason = 0;
};

class Telemetry final : public exec::FrameObserver {
 public:
  // `recorder` and `truth` may be null. `every_frames` sets the rate (5 = 10 Hz at 20 ms).
  Telemetry(const exec::ChannelBus& bus, exec::Recorder* recorder, const hal::sim::SimKobuki* truth,
            int every_frames, size_t expected_points);
  void OnFrameEnd(int64_t frame, exec::Duration now, const std::vector<uint64_t>& hashes) override;

  const std::vector<TrackPoint>& track() const { return track_; }
  int64_t stop_frames() const { return stop_frames_; }

 private:
  exec::Reader<tasks::OdometryMsg> odom_;
  exec::Reader<tasks::VelocityMsg> safe_cmd_;
  exec::Recorder* recorder_;
  const hal::sim::SimKobuki* truth_;
  int every_frames_;
  std::vector<TrackPoint> track_;
  std::vector<uint8_t> buffer_;
  int64_t stop_frames_ = 0;
};

// Draws the track (odometry blue, ground truth green, safety stops red) with a 1 m grid.
bool WriteTrackPng(const std::string& path, const std::vector<TrackPoint>& track,
                   const std::string& title, std::string* error);

}  // namespace toponav::app
