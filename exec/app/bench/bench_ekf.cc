#include "exec/app/bench/bench_ekf.h"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "algorithms/localization/pose_ekf.h"
#include "exec/app/bench/ros_decode.h"
#include "exec/clock.h"
#include "exec/log/bag_reader.h"

namespace toponav::app::bench {

namespace {

struct Sample {
  double t_s = 0.0;
  bool imu = false;
  double v_mps = 0.0;  // odometry: forward speed in the base frame
  // IMU, in its own frame: the orientation (of that frame in the world), whether it is given
  // (sensor_msgs/Imu: element 0 of its covariance is -1 when not), its covariance, the rate.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  bool has_orientation = false;
  Eigen::Matrix3d orientation_cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rate_radps = Eigen::Vector3d::Zero();
};

// nav_msgs/Odometry: the stamp, the child frame and the forward speed in it.
bool ParseOdometry(const std::vector<uint8_t>& data, Sample* s, std::string* child) {
  OdometryFields m;
  if (!DecodeOdometry(data, &m)) return false;
  s->t_s = m.t_s;
  *child = m.child_frame;
  s->v_mps = m.v_mps;
  return true;
}

// sensor_msgs/Imu: the stamp, the frame, the orientation (given when its covariance's element 0
// is not -1) with its covariance, and the rate.
bool ParseImu(const std::vector<uint8_t>& data, Sample* s, std::string* frame) {
  ImuFields m;
  if (!DecodeImu(data, &m)) return false;
  s->t_s = m.t_s;
  *frame = m.frame;
  const auto& q = m.orientation_xyzw;
  const Eigen::Quaterniond orientation(q[3], q[0], q[1], q[2]);
  const double norm = orientation.norm();
  s->has_orientation =
      m.orientation_cov[0] >= 0.0 && std::isfinite(norm) && std::abs(norm - 1.0) < 0.1;
  if (s->has_orientation) s->orientation = orientation.normalized();
  s->orientation_cov =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.orientation_cov.data());
  s->rate_radps = {m.rate_radps[0], m.rate_radps[1], m.rate_radps[2]};
  s->imu = true;
  return true;
}

// tf2_msgs/TFMessage: the transform parent -> child whose child is `child`, if the message has it.
bool FindTransform(const std::vector<uint8_t>& data, const std::string& child, std::string* parent,
                   Eigen::Quaterniond* rotation) {
  std::vector<TransformFields> transforms;
  if (!DecodeTransforms(data, &transforms)) return false;
  for (const TransformFields& t : transforms) {
    const auto& q = t.rotation_xyzw;
    const Eigen::Quaterniond r(q[3], q[0], q[1], q[2]);
    if (t.child == child && std::abs(r.norm() - 1.0) < 0.1) {
      *parent = t.parent;
      *rotation = r.normalized();
      return true;
    }
  }
  return false;
}

// This thread's CPU time, the clock the executive's statistics use.
double ThreadCpuUs() { return exec::ToMicroseconds(exec::ThreadCpuNow()); }

// The odometry and IMU samples of the bag's first topic of each type, in time order, and the
// IMU's mounting as the bag's transforms give it (base frame -> IMU frame), if they do.
struct BagSamples {
  std::vector<Sample> samples;
  std::string odom_topic, imu_topic;
  std::string base_frame, imu_frame;  // the odometry's child frame, the IMU's frame
  std::vector<std::pair<std::string, std::vector<uint8_t>>> transforms;  // (topic, message)
  size_t bad = 0;  // messages of those topics that did not parse
};
exec::Status ReadSamples(const std::string& bag, BagSamples* out) {
  exec::log::BagReader reader;
  if (exec::Status s = reader.Open(bag); !s.ok()) return s;
  exec::log::BagMessage m;
  while (reader.Next(&m)) {
    if (m.connection == nullptr) continue;
    const std::string& type = m.connection->datatype;
    if (type == "tf2_msgs/TFMessage" && out->transforms.size() < 1000) {
      out->transforms.emplace_back(m.topic, m.data);
      continue;
    }
    const bool odom = type == "nav_msgs/Odometry";
    const bool imu = type == "sensor_msgs/Imu";
    if (!odom && !imu) continue;
    std::string& topic = odom ? out->odom_topic : out->imu_topic;
    if (topic.empty()) topic = m.topic;
    if (m.topic != topic) continue;
    Sample s;
    std::string frame;
    if (!(odom ? ParseOdometry(m.data, &s, &frame) : ParseImu(m.data, &s, &frame))) {
      ++out->bad;
      continue;
    }
    std::string& first = odom ? out->base_frame : out->imu_frame;
    if (first.empty()) first = frame;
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

// Where the IMU sits on the base: the rotation of its frame in the base frame.
struct ImuMount {
  Eigen::Matrix3d base_from_imu = Eigen::Matrix3d::Identity();
  std::string source = "identity (none given, none in the bag)";
};
ImuMount MountFor(const BenchEkfArgs& args, const BagSamples& in) {
  ImuMount mount;
  if (args.imu_mount_rpy_rad.size() == 3) {
    mount.base_from_imu = (Eigen::AngleAxisd(args.imu_mount_rpy_rad[2], Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(args.imu_mount_rpy_rad[1], Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(args.imu_mount_rpy_rad[0], Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
    mount.source = "--imu-mount-rpy";
    return mount;
  }
  if (in.imu_frame.empty() || in.imu_frame == in.base_frame) return mount;
  for (const auto& [topic, data] : in.transforms) {
    std::string parent;
    Eigen::Quaterniond r;
    if (FindTransform(data, in.imu_frame, &parent, &r) && parent == in.base_frame) {
      mount.base_from_imu = r.toRotationMatrix();
      mount.source = topic + " " + parent + " -> " + in.imu_frame;
      return mount;
    }
  }
  return mount;
}

// The roll, pitch and yaw (ZYX) of a rotation.
std::array<double, 3> RollPitchYaw(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0))),
          std::atan2(r(1, 0), r(0, 0))};
}

// An IMU sample seen from the base: R_world_base = R_world_imu * R_base_imu^T, the rate
// w_base = R_base_imu * w_imu, the orientation error rotated the same way.
struct BaseImu {
  bool has_heading = false;
  double yaw_rad = 0.0, yaw_var = 0.0;
  double omega_radps = 0.0;  // yaw rate about the base's z axis
  double horizontal = 1.0;   // the horizontal part of the base's x axis (cos of its pitch)
  double roll_rad = 0.0, pitch_rad = 0.0;
};
BaseImu ToBase(const Sample& s, const Eigen::Matrix3d& base_from_imu) {
  BaseImu b;
  b.omega_radps = (base_from_imu * s.rate_radps).z();
  if (!s.has_orientation) return b;
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix() * base_from_imu.transpose();
  const std::array<double, 3> rpy = RollPitchYaw(r);
  b.roll_rad = rpy[0];
  b.pitch_rad = rpy[1];
  b.yaw_rad = rpy[2];
  b.horizontal = std::hypot(r(0, 0), r(1, 0));
  b.yaw_var = (base_from_imu * s.orientation_cov * base_from_imu.transpose())(2, 2);
  b.has_heading = std::isfinite(b.yaw_var) && b.yaw_var > 0.0;
  return b;
}

// One step of the run, for --trace-csv.
struct TraceRow {
  double t_s, v_mps;
  BaseImu imu;
  algorithms::Pose2d estimate;
  double yaw_sd_rad;
  int heading;  // 0 fused, 1 gated, 2 refused or none given
};

// How much the IMU's yaw rate and its heading each say the base turned, over 1 s windows: a
// mounting that is wrong shows as a gyro that misses the heading's turns.
struct TurnCheck {
  double gyro_rad = 0.0, heading_rad = 0.0;
  double window_gyro = 0.0, window_heading = 0.0, window_s = 0.0;
  void Add(double omega_radps, double dyaw_rad, double dt_s) {
    window_gyro += omega_radps * dt_s;
    window_heading += dyaw_rad;
    window_s += dt_s;
    if (window_s < 1.0) return;
    gyro_rad += std::abs(window_gyro);
    heading_rad += std::abs(window_heading);
    window_gyro = window_heading = window_s = 0.0;
  }
};

// The EKF over the samples: predicted at each IMU sample with the latest odometry speed and the
// IMU's yaw rate, the IMU's absolute heading fused when it carries a variance. It starts from
// the first absolute heading, with that heading's variance.
struct EkfRun {
  explicit EkfRun(const algorithms::PoseEkfParams& params) : ekf(params) {}
  algorithms::PoseEkf ekf;
  bool trace = false;
  std::vector<TraceRow> rows;
  std::vector<double> step_us;
  size_t steps = 0;
  size_t yaw_updates = 0;
  TurnCheck turns;
};
void RunEkf(const std::vector<Sample>& samples, const Eigen::Matrix3d& base_from_imu, EkfRun* run) {
  algorithms::PoseEkf& ekf = run->ekf;
  const auto first_heading = std::find_if(samples.begin(), samples.end(), [&](const Sample& s) {
    return s.imu && ToBase(s, base_from_imu).has_heading;
  });
  Eigen::Matrix3d p0 = Eigen::Matrix3d::Identity() * 1e-9;
  double yaw0_rad = 0.0;
  if (first_heading != samples.end()) {
    const BaseImu b = ToBase(*first_heading, base_from_imu);
    yaw0_rad = b.yaw_rad;
    p0(2, 2) = b.yaw_var;
  }
  ekf.Reset({0.0, 0.0, yaw0_rad}, p0);
  double v = 0.0, last_t = -1.0, last_yaw = 0.0;
  bool have_v = false, have_yaw = false;
  for (auto it = samples.begin(); it != samples.end(); ++it) {
    const Sample& s = *it;
    if (!s.imu) {
      v = s.v_mps;
      have_v = true;
      continue;
    }
    const BaseImu b = ToBase(s, base_from_imu);
    if (last_t >= 0.0 && have_v && it > first_heading) {
      const double dt_s = s.t_s - last_t;
      const double t0 = ThreadCpuUs();
      // On a slope the wheels' speed is along the ground: its horizontal part drives the 2D
      // state (the Jackal bag's robot climbs about 0.74 m).
      ekf.Predict(v * b.horizontal, b.omega_radps, dt_s);
      algorithms::EkfInput heading = algorithms::EkfInput::kInvalid;
      if (b.has_heading) heading = ekf.UpdateYaw(b.yaw_rad, b.yaw_var);
      if (heading == algorithms::EkfInput::kAccepted) ++run->yaw_updates;
      run->step_us.push_back(ThreadCpuUs() - t0);
      ++run->steps;
      if (b.has_heading && have_yaw) {
        run->turns.Add(b.omega_radps, algorithms::WrapAngle(b.yaw_rad - last_yaw), dt_s);
      }
      if (run->trace) {
        run->rows.push_back({s.t_s, v, b, ekf.pose(), std::sqrt(ekf.covariance()(2, 2)),
                             static_cast<int>(heading)});
      }
    }
    if (b.has_heading) {
      last_yaw = b.yaw_rad;
      have_yaw = true;
    }
    last_t = s.t_s;
  }
}

exec::Status WriteTrace(const std::string& path, const std::vector<TraceRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return exec::Status::Error(path + ": cannot write the trace");
  std::fprintf(f,
               "t_s,v_mps,omega_radps,imu_roll_rad,imu_pitch_rad,imu_yaw_rad,imu_yaw_var,x_m,y_m,"
               "yaw_rad,yaw_sd_rad,heading\n");
  static constexpr const char* kHeading[] = {"fused", "gated", "none"};
  for (const TraceRow& r : rows) {
    std::fprintf(f, "%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6f,%.6f,%.6f,%.6g,%s\n", r.t_s, r.v_mps,
                 r.imu.omega_radps, r.imu.roll_rad, r.imu.pitch_rad, r.imu.yaw_rad, r.imu.yaw_var,
                 r.estimate.x_m, r.estimate.y_m, r.estimate.yaw_rad, r.yaw_sd_rad,
                 kHeading[r.heading]);
  }
  if (std::fclose(f) != 0) return exec::Status::Error(path + ": cannot write the trace");
  return exec::Status::Ok();
}

}  // namespace

int BenchEkf(const BenchEkfArgs& args, nlohmann::json* out) {
  BagSamples in;
  if (exec::Status s = ReadSamples(args.bag, &in); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  for (double a : args.imu_mount_rpy_rad) {
    if (!std::isfinite(a) || std::abs(a) > 2.0 * M_PI) {
      spdlog::error("--imu-mount-rpy: {} is not an angle in [-2 pi, 2 pi] rad", a);
      return 2;
    }
  }
  algorithms::PoseEkfParams params = args.ekf;
  params.reacquire_after = args.reacquire_after;
  const ImuMount mount = MountFor(args, in);
  EkfRun run(params);
  run.trace = !args.trace_csv.empty();
  RunEkf(in.samples, mount.base_from_imu, &run);
  const TurnCheck& turns = run.turns;
  if (turns.heading_rad > 1.0 &&
      !(turns.gyro_rad > 0.5 * turns.heading_rad && turns.gyro_rad < 2.0 * turns.heading_rad)) {
    spdlog::warn(
        "{}: the IMU's yaw rate turns {:.2f} rad where its heading turns {:.2f} rad: is the "
        "mounting right ({})? Give it with --imu-mount-rpy",
        args.bag, turns.gyro_rad, turns.heading_rad, mount.source);
  }
  if (run.trace) {
    if (exec::Status s = WriteTrace(args.trace_csv, run.rows); !s.ok()) {
      spdlog::error("{}", s.message());
      return 2;
    }
  }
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
          {"base_frame", in.base_frame},
          {"imu_frame", in.imu_frame},
          {"imu_mount", {{"source", mount.source}, {"rpy_rad", RollPitchYaw(mount.base_from_imu)}}},
          {"gyro_turn_rad", turns.gyro_rad},
          {"heading_turn_rad", turns.heading_rad},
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
