#include "hal/urg/urg_laser.h"

#include <cmath>

namespace toponav::hal::urg {

UrgLaser::UrgLaser(exec::ByteStream* port, int timeout_polls, double mount_x_m, double mount_y_m,
                   double mount_yaw_rad)
    : port_(port),
      timeout_polls_(timeout_polls),
      mount_x_m_(mount_x_m),
      mount_y_m_(mount_y_m),
      mount_yaw_rad_(mount_yaw_rad),
      md_command_(MdCommand(kUrgFirstStep, kUrgLastStep, 0, 0, 0)),
      md_prefix_(md_command_.substr(0, 13)) {
  scan_.values.reserve(LaserScan::kMaxReadings);
  scan_.joined.reserve(4096);
  reply_.lines.reserve(64);
}

void UrgLaser::Send(const std::string& command) {
  port_->Write({reinterpret_cast<const uint8_t*>(command.data()), command.size()});
}

void UrgLaser::Restart() {
  ++health_.restarts;
  Send("QT\n");
  parser_.Reset();
  consecutive_errors_ = 0;
  idle_polls_ = 0;
  state_ = State::kStart;
}

void UrgLaser::Fault(uint64_t* counter) {
  ++*counter;
  if (++consecutive_errors_ > 4) Restart();
}

void UrgLaser::HandleReply(LaserScan* latest, bool* got) {
  if (reply_.error == ScipReply::Error::kSum || reply_.error == ScipReply::Error::kFormat) {
    return Fault(&health_.sum_errors);
  }
  if (reply_.error == ScipReply::Error::kEcho) return Fault(&health_.echo_errors);
  const std::string& echo = reply_.echo;
  const std::string& status = reply_.status;
  switch (state_) {
    case State::kWaitScip:
      if (echo != "SCIP2.0") return Fault(&health_.echo_errors);
      if (status != "00" && status != "0E") return Fault(&health_.status_errors);
      Send("BM\n");
      state_ = State::kWaitBm;
      break;
    case State::kWaitBm:
      if (echo != "BM") return Fault(&health_.echo_errors);
      if (status != "00" && status != "02") return Fault(&health_.status_errors);
      Send(md_command_);
      state_ = State::kWaitMd;
      break;
    case State::kWaitMd:
      if (echo.rfind(md_prefix_, 0) != 0) return Fault(&health_.echo_errors);
      if (status != "00") return Fault(&health_.status_errors);
      state_ = State::kStreaming;
      break;
    case State::kStreaming: {
      if (echo.rfind(md_prefix_, 0) != 0) return Fault(&health_.echo_errors);
      if (status != "99") return Fault(&health_.status_errors);
      if (!DecodeScan(reply_, &scan_)) return Fault(&health_.sum_errors);
      const int n =
          static_cast<int>(std::min<size_t>(scan_.values.size(), LaserScan::kMaxReadings));
      latest->device_time_ms = scan_.timestamp_ms;
      latest->count = n;
      latest->angle_min_rad = (scan_.start_step - kUrgFrontStep) * 2.0 * M_PI / kUrgStepsPerRev;
      latest->angle_increment_rad = scan_.cluster * 2.0 * M_PI / kUrgStepsPerRev;
      latest->time_increment_s = scan_.cluster * kUrgStepTimeS;
      latest->time_to_first_s = scan_.start_step * kUrgStepTimeS;
      latest->range_min_m = 0.02;
      latest->range_max_m = 5.6;
      latest->mount_x_m = mount_x_m_;
      latest->mount_y_m = mount_y_m_;
      latest->mount_yaw_rad = mount_yaw_rad_;
      for (int i = 0; i < n; ++i) {
        latest->ranges_m[static_cast<size_t>(i)] =
            ScipRangeToMetres(scan_.values[static_cast<size_t>(i)]);
      }
      ++health_.scans_ok;
      consecutive_errors_ = 0;
      *got = true;
      break;
    }
    case State::kStart:
      break;
  }
}

bool UrgLaser::Poll(LaserScan* latest) {
  if (port_->connection_id() != connection_id_) {
    // The port was reopened (the laser was unplugged and came back): a new SCIP session.
    connection_id_ = port_->connection_id();
    parser_.Reset();
    consecutive_errors_ = 0;
    state_ = State::kStart;
  }
  if (state_ == State::kStart) {
    Send("SCIP2.0\n");
    state_ = State::kWaitScip;
    idle_polls_ = 0;
  }
  health_.dropped_bytes = exec::ReadInto(port_, read_buf_, 8, &parser_);
  bool got = false;
  bool any = false;
  while (parser_.Next(&reply_)) {
    any = true;
    HandleReply(latest, &got);
  }
  if (any) {
    idle_polls_ = 0;
  } else if (++idle_polls_ >= timeout_polls_) {
    ++health_.timeouts;
    Restart();
  }
  health_.connected = state_ == State::kStreaming && idle_polls_ < timeout_polls_;
  return got;
}

}  // namespace toponav::hal::urg
