// The URG-04LX backend of hal::Laser over any byte stream (serial port, pty, simulator pipe,
// replayed log). A small state machine that never blocks:
//   start:  send "SCIP2.0" (units boot in SCIP 1.1), accept status 00 or 0E
//   BM:     laser on, accept 00 or 02
//   MD:     stream steps 44..725 continuously; then every reply with status 99 is a scan
// Each scan's echo must match the MD command; more than 4 consecutive bad replies (sum, echo or
// status), or no reply within `timeout_polls`, send QT, drop what is buffered and start again.
// Range values below 20 are error codes: 0 -> +inf, others -> NaN, never 0.
#pragma once

#include <string>

#include "exec/byte_stream.h"
#include "hal/laser.h"
#include "hal/urg/scip_protocol.h"

namespace toponav::hal::urg {

class UrgLaser final : public Laser {
 public:
  // `timeout_polls`: polls without a complete reply before the link counts as lost (10 at 10 Hz
  // = 1 s, about urg_c's 16 scan periods).
  // `mount_*`: the sensor's pose in base_link, reported with every scan.
  explicit UrgLaser(exec::ByteStream* port, int timeout_polls = 10, double mount_x_m = 0.0,
                    double mount_y_m = 0.0, double mount_yaw_rad = 0.0);

  bool Poll(LaserScan* latest) override;
  LaserHealth health() const override { return health_; }

 private:
  enum class State { kStart, kWaitScip, kWaitBm, kWaitMd, kStreaming };
  void Send(const std::string& command);
  void Restart();
  void HandleReply(LaserScan* latest, bool* got);
  void Fault(uint64_t* counter);

  exec::ByteStream* port_;
  int timeout_polls_;
  double mount_x_m_, mount_y_m_, mount_yaw_rad_;
  State state_ = State::kStart;
  ReplyParser parser_;
  ScipReply reply_;
  ScipScan scan_;
  std::string md_command_;
  std::string md_prefix_;
  LaserHealth health_;
  int consecutive_errors_ = 0;
  int idle_polls_ = 0;
  uint64_t connection_id_ = 0;
  std::array<uint8_t, 4096> read_buf_{};
};

}  // namespace toponav::hal::urg
