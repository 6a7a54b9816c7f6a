#include "hal/sim/sim_urg.h"

#include <cmath>
#include <cstdio>

#include "hal/urg/scip_protocol.h"

namespace toponav::hal::sim {

using urg::AppendLineWithSum;
using urg::ScipEncode;

SimUrg::SimUrg(const SimUrgParams& params, uint64_t seed, RangeSource* source)
    : params_(params), rng_(seed), source_(source) {
  command_buf_.reserve(256);
  out_.reserve(1 << 13);
  body_.reserve(1 << 12);
  data_.reserve(1 << 12);
  ts_.reserve(8);
}

uint32_t SimUrg::DeviceMs(exec::Duration t) const {
  return static_cast<uint32_t>(((t - timer_origin_).count() / 1'000'000) & 0xFFFFFF);
}

void SimUrg::InjectGarbage(int bytes) {
  for (int i = 0; i < bytes; ++i) {
    const auto b = static_cast<uint8_t>(rng_.NextU64() & 0xFF);
    to_driver_.Push({&b, 1});
  }
}

void SimUrg::Reply(const std::string& echo, const std::string& status, const std::string& body) {
  out_.clear();
  out_ += echo;
  out_ += '\n';
  AppendLineWithSum(status, &out_);
  out_ += body;
  out_ += '\n';
  if (!silent_) to_driver_.Push({reinterpret_cast<const uint8_t*>(out_.data()), out_.size()});
}

void SimUrg::EmitScan(const std::string& echo, exec::Duration now, const std::string& status) {
  // The scan ends at `now`; step 0 was latched 1024 steps (100 ms) earlier.
  const exec::Duration latched = now - exec::Milliseconds(100);
  std::string& body = body_;
  body.clear();
  ts_.clear();
  ScipEncode(DeviceMs(latched), 4, &ts_);
  AppendLineWithSum(ts_, &body);
  std::string& data = data_;
  data.clear();
  for (int s = md_start_; s <= md_end_; s += md_cluster_) {
    const double angle = (s - urg::kUrgFrontStep) * 2.0 * M_PI / urg::kUrgStepsPerRev;
    const double t = exec::ToSeconds(latched) + s * urg::kUrgStepTimeS;
    const double r = source_->Range(t, angle, 6.0) + rng_.Normal(0.0, params_.noise_stddev_m);
    // Too close gives error code 1, nothing within range gives 0, as the device reports.
    const uint32_t mm = r < 0.02  ? 1U
                        : r > 5.6 ? 0U
                                  : static_cast<uint32_t>(std::lround(r * 1000.0));
    ScipEncode(mm, 3, &data);
  }
  for (size_t i = 0; i < data.size(); i += 64) {
    AppendLineWithSum(std::string_view(data).substr(i, 64), &body);
  }
  Reply(echo, status, body);
  ++scans_sent_;
}

void SimUrg::HandleCommand(const std::string& cmd, exec::Duration now) {
  if (cmd == "SCIP2.0") {
    Reply(cmd, scip2_ ? "0E" : "00");
    scip2_ = true;
    return;
  }
  if (!scip2_) return;  // SCIP 1.1 mode: a real 04LX answers in the old format; we stay quiet
  const std::string sym = cmd.substr(0, 2);
  if (cmd == "BM") {
    Reply(cmd, laser_on_ ? "02" : "00");
    laser_on_ = true;
  } else if (cmd == "QT") {
    laser_on_ = false;
    streaming_ = false;
    Reply(cmd, "00");
  } else if (cmd == "RS") {
    laser_on_ = false;
    streaming_ = false;
    timer_origin_ = now;
    Reply(cmd, "00");
  } else if (cmd == "VV") {
    std::string b;
    for (const char* kv : {"VEND:Hokuyo Automatic Co.,Ltd.", "PROD:SOKUIKI Sensor URG-04LX",
                           "FIRM:3.4.03(toponav sim)", "PROT:SCIP 2.0", "SERI:SIM00001"}) {
      AppendLineWithSum(std::string(kv), &b);
      b.insert(b.size() - 2, ";");
    }
    Reply(cmd, "00", b);
  } else if (cmd == "PP") {
    std::string b;
    for (const char* kv : {"MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.)", "DMIN:20", "DMAX:5600",
                           "ARES:1024", "AMIN:44", "AMAX:725", "AFRT:384", "SCAN:600"}) {
      AppendLineWithSum(std::string(kv), &b);
      b.insert(b.size() - 2, ";");
    }
    Reply(cmd, "00", b);
  } else if ((sym == "MD" || sym == "GD") && cmd.size() >= 12) {
    int start = 0, end = 0, cluster = 0, interval = 0, scans = 0;
    const int got =
        std::sscanf(cmd.c_str() + 2, "%4d%4d%2d%1d%2d", &start, &end, &cluster, &interval, &scans);
    if (got < 3 || start < urg::kUrgFirstStep || end > urg::kUrgLastStep || end < start ||
        (sym == "MD" && got < 5)) {
      Reply(cmd, "01");  // parameter error
      return;
    }
    md_start_ = start;
    md_end_ = end;
    md_cluster_ = cluster < 1 ? 1 : cluster;
    if (sym == "GD") {
      if (!laser_on_) return Reply(cmd, "10");
      EmitScan(cmd, now, "00");
      return;
    }
    Reply(cmd, "00");
    laser_on_ = true;
    streaming_ = true;
    md_unlimited_ = scans == 0;
    md_remaining_ = scans;
    md_echo_ = cmd.substr(0, 13);
  } else {
    Reply(cmd, "0E");  // undefined command
  }
}

void SimUrg::Advance(int64_t frame, exec::Duration now) {
  uint8_t b = 0;
  while (from_driver_.Pop({&b, 1}) == 1) {
    if (b == '\n' || b == '\r') {
      if (!command_buf_.empty()) HandleCommand(command_buf_, now);
      command_buf_.clear();
    } else if (command_buf_.size() < 64) {
      command_buf_.push_back(static_cast<char>(b));
    }
  }
  if (!streaming_ || (frame - params_.phase_frames) % params_.scan_every_frames != 0) return;
  if (!md_unlimited_ && md_remaining_ <= 0) {
    streaming_ = false;
    return;
  }
  if (!md_unlimited_) --md_remaining_;
  char rem[12];
  std::snprintf(rem, sizeof(rem), "%02d", md_unlimited_ ? 0 : md_remaining_ % 100);
  EmitScan(md_echo_ + rem, now, "99");
}

}  // namespace toponav::hal::sim
