#include "exec/app/bench/bench_ekf.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "algorithms/localization/pose_ekf.h"
#include "exec/clock.h"
#include "exec/log/bag_reader.h"
#include "exec/log/ros_wire.h"

namespace toponav::app::bench {

namespace {

bool SkipHeader(exec::log::RosCursor* c, double* stamp_s) {
  uint32_t seq, sec, nsec;
  std::string frame;
  if (!c->U32(&seq) || !c->U32(&sec) || !c->U32(&nsec) || !c->String(&frame)) return false;
  *stamp_s = sec + nsec * 1e-9;
  return true;
}

struct Sample {
  double t_s = 0.0;
  bool imu = false;
  double v_mps = 0.0;        // odometry
  double omega_radps = 0.0;  // imu
  double yaw_rad = 0.0;      // imu orientation
  double yaw_var = -1.0;     // its variance (< 0: none given)
  double pitch_rad = 0.0;    // imu orientation
};

// nav_msgs/Odometry: header, child_frame_id, pose (7 + 36 doubles), twist (6 + 36 doubles).
bool ParseOdometry(const std::vector<uint8_t>& data, Sample* s) {
  exec::log::RosCursor c(data.data(), data.size());
  std::string child;
  if (!SkipHeader(&c, &s->t_s) || !c.String(&child) || !c.Skip(8 * (7 + 36))) return false;
  return c.F64(&s->v_mps);
}

// sensor_msgs/Imu: header, orientation (4) + covariance (9), angular_velocity (3) + ...
bool ParseImu(const std::vector<uint8_t>& data, Sample* s) {
  exec::log::RosCursor c(data.data(), data.size());
  double qx, qy, qz, qw, cov[9], wx, wy;
  if (!SkipHeader(&c, &s->t_s) || !c.F64(&qx) || !c.F64(&qy) || !c.F64(&qz) || !c.F64(&qw)) {
    return false;
  }
  for (double& v : cov) {
    if (!c.F64(&v)) return false;
  }
  s->yaw_rad = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
  s->yaw_var = cov[8];
  s->pitch_rad = std::asin(std::clamp(2.0 * (qw * qy - qz * qx), -1.0, 1.0));
  if (!c.F64(&wx) || !c.F64(&wy)) return false;
  s->imu = true;
  return c.F64(&s->omega_radps);
}

// This thread's CPU time, the clock the executive's statistics use.
double ThreadCpuUs() { return exec::ToMicroseconds(exec::ThreadCpuNow()); }

// The odometry and IMU samples of the bag's first topic of each type, in time order.
struct BagSamples {
  std::vector<Sample> samples;
  std::string odom_topic, imu_topic;
  size_t bad = 0;  // messages of those topics that did not parse
};
exec::Status ReadSamples(const std::string& bag, BagSamples* out) {
  exec::log::BagReader reader;
  if (exec::Status s = reader.Open(bag); !s.ok()) return s;
  exec::log::BagMessage m;
  while (reader.Next(&m)) {
    if (m.connection == nullptr) continue;
    const bool odom = m.connection->datatype == "nav_msgs/Odometry";
    const bool imu = m.connection->datatype == "sensor_msgs/Imu";
    if (!odom && !imu) continue;
    std::string& topic = odom ? out->odom_topic : out->imu_topic;
    if (topic.empty()) topic = m.topic;
    if (m.topic != topic) continue;
    Sample s;
    if (!(odom ? ParseOdometry(m.data, &s) : ParseImu(m.data, &s))) {
      ++out->bad;
      continue;
    }
    out->samples.push_back(s);
  }
  if (!reader.status().ok()) return reader.status();
  if (out->odom_topic.empty() || out->imu_topic.empty()) {
    return exec::Status::Error(bag + ": needs a nav_msgs/Odometry and a sensor_msgs/Imu topic");
  }
  std::stable_sort(out->samples.begin(), out->samples.end(),
                   [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
  return exec::Status::Ok();
}

// The EKF over the samples: predicted at each IMU sample with the latest odometry speed, the
// IMU's absolute yaw fused when it carries a variance.
struct EkfRun {
  explicit EkfRun(const algorithms::PoseEkfParams& params) : ekf(params) {}
  algorithms::PoseEkf ekf;
  std::vector<double> step_us;
  size_t steps = 0;
  size_t yaw_updates = 0;
};
void RunEkf(const std::vector<Sample>& samples, EkfRun* run) {
  algorithms::PoseEkf& ekf = run->ekf;
  ekf.Reset({}, Eigen::Matrix3d::Identity() * 1e-9);
  double v = 0.0, last_t = -1.0;
  bool have_v = false, started = false;
  for (const Sample& s : samples) {
    if (s.imu && !started) {
      // The IMU's orientation is absolute (robot_localization fuses it so): start from it, with
      // its own variance when it gives one.
      Eigen::Matrix3d p0 = Eigen::Matrix3d::Identity() * 1e-9;
      if (s.yaw_var > 0.0) p0(2, 2) = s.yaw_var;
      ekf.Reset({0.0, 0.0, s.yaw_rad}, p0);
      started = true;
    }
    if (!s.imu) {
      v = s.v_mps;
      have_v = true;
      continue;
    }
    if (last_t >= 0.0 && have_v) {
      const double t0 = ThreadCpuUs();
      // On a slope the wheels' speed is along the ground: its horizontal part drives the 2D
      // state (the bag's robot climbs about 0.74 m).
      ekf.Predict(v * std::cos(s.pitch_rad), s.omega_radps, s.t_s - last_t);
      if (s.yaw_var > 0.0 &&
          ekf.UpdateYaw(s.yaw_rad, s.yaw_var) == algorithms::EkfInput::kAccepted) {
        ++run->yaw_updates;
      }
      run->step_us.push_back(ThreadCpuUs() - t0);
      ++run->steps;
    }
    last_t = s.t_s;
  }
}

}  // namespace

int BenchEkf(const BenchEkfArgs& args, nlohmann::json* out) {
  BagSamples in;
  if (exec::Status s = ReadSamples(args.bag, &in); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  algorithms::PoseEkfParams params = args.ekf;
  params.reacquire_after = args.reacquire_after;
  EkfRun run(params);
  RunEkf(in.samples, &run);
  std::vector<double>& step_us = run.step_us;
  std::sort(step_us.begin(), step_us.end());
  const auto q = [&](double f) {
    return step_us.empty()
               ? 0.0
               : step_us[static_cast<size_t>(f * static_cast<double>(step_us.size() - 1))];
  };
  const algorithms::Pose2d p = run.ekf.pose();
  *out = {{"bag", args.bag},
          {"odometry_topic", in.odom_topic},
          {"imu_topic", in.imu_topic},
          {"unreadable_messages", in.bad},
          {"final_x_m", p.x_m},
          {"final_y_m", p.y_m},
          {"final_yaw_rad", p.yaw_rad},
          {"steps", run.steps},
          {"refused_inputs", run.ekf.invalid()},
          {"gated_inputs", run.ekf.gated()},
          {"imu_yaw_updates", run.yaw_updates},
          {"reacquire_after", args.reacquire_after},
          {"process_noise",
           {{"q_xy_per_m", params.q_xy_per_m},
            {"q_xy_per_s", params.q_xy_per_s},
            {"q_yaw_per_rad", params.q_yaw_per_rad},
            {"q_yaw_per_s", params.q_yaw_per_s},
            {"gate_chi2", params.gate_chi2}}},
          {"reacquisitions", run.ekf.reacquisitions()},
          {"step_us_p50", q(0.5)},
          {"step_us_p99", q(0.99)}};
  if (args.expect.size() >= 2) {
    (*out)["expect_x_m"] = args.expect[0];
    (*out)["expect_y_m"] = args.expect[1];
    (*out)["distance_to_expected_m"] = std::hypot(p.x_m - args.expect[0], p.y_m - args.expect[1]);
  }
  return 0;
}

}  // namespace toponav::app::bench
