// A simulated Hokuyo URG-04LX that speaks SCIP 2.0 (protocols.md section 2) into the driver's
// byte pipe: it answers SCIP2.0, VV, PP, II, BM, QT, RS, TM, GD and MD, and while an MD stream
// is on it emits one scan every 100 ms with the real step timing (step s measured at the
// latched timestamp + s * 97.66 us), millimetre quantisation, seeded Gaussian range noise and
// the device's error codes (0 beyond 5.6 m, 1 below 2 cm).
#pragma once

#include <cstdint>
#include <string>

#include "exec/byte_stream.h"
#include "exec/rng.h"
#include "exec/time.h"

namespace toponav::hal::sim {

// Where the simulated beams land: the range along a ray at a time.
class RangeSource {
 public:
  virtual ~RangeSource() = default;
  // Range in metres at time t_s (seconds since start) along the beam at `angle_rad` in the
  // sensor frame; max_range_m when nothing is hit.
  virtual double Range(double t_s, double angle_rad, double max_range_m) = 0;
};

struct SimUrgParams {
  double noise_stddev_m = 0.005;
  int scan_every_frames = 5;  // 100 ms at the 20 ms frame
  int phase_frames = 0;       // spreads the two lasers' scans over different frames
};

class SimUrg {
 public:
  SimUrg(const SimUrgParams& params, uint64_t seed, RangeSource* source);

  exec::ByteStream* driver_port() { return &driver_port_; }
  // Handles the commands the driver wrote and emits what is due at frame time `now`.
  void Advance(int64_t frame, exec::Duration now);

  // Fault injection.
  void set_silent(bool silent) { silent_ = silent; }  // dropout / unplug: emit nothing
  void InjectGarbage(int bytes);
  bool streaming() const { return streaming_; }
  uint64_t scans_sent() const { return scans_sent_; }

 private:
  void HandleCommand(const std::string& cmd, exec::Duration now);
  void Reply(const std::string& echo, const std::string& status, const std::string& body = "");
  void EmitScan(const std::string& echo, exec::Duration now, const std::string& status);
  uint32_t DeviceMs(exec::Duration t) const;

  SimUrgParams params_;
  exec::Rng rng_;
  RangeSource* source_;
  exec::BytePipe to_driver_{1 << 16};
  exec::BytePipe from_driver_{4096};
  exec::PipeStream driver_port_{&to_driver_, &from_driver_};
  std::string command_buf_;
  std::string out_;
  std::string body_;  // scan buffers, reused so that streaming does not allocate
  std::string data_;
  std::string ts_;
  bool scip2_ = false;
  bool laser_on_ = false;
  bool streaming_ = false;
  bool silent_ = false;
  int md_start_ = 44, md_end_ = 725, md_cluster_ = 1, md_remaining_ = 0;
  bool md_unlimited_ = true;
  std::string md_echo_;
  exec::Duration timer_origin_{0};
  uint64_t scans_sent_ = 0;
};

}  // namespace toponav::hal::sim
