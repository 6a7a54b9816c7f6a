// `bench ekf` on synthetic odometry + IMU bags (issue 12, item 4): an IMU whose absolute heading
// starts far from the odometry's, an IMU mounted rotated (its mounting on /tf_static, given on
// the command line, or missing), and an IMU whose heading jumps mid-run.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "exec/app/bench/bench_ekf.h"
#include "exec/app/session/ros_messages.h"
#include "exec/log/bag_writer.h"

namespace toponav::app::bench {
namespace {

struct Synthetic {
  double imu_heading_offset_rad = 0.0;  // the IMU's world heading at the start
  Eigen::Matrix3d base_from_imu = Eigen::Matrix3d::Identity();
  bool write_tf = false;
  double jump_at_s = -1.0, jump_rad = 0.0;  // the IMU's heading re-referenced mid-run
};

struct Truth {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  // in the IMU's world frame, as the EKF integrates
  double imu_yaw_rad = 0.0;                    // the IMU's last heading (jump included)
};

constexpr double kDtS = 0.02;
constexpr int kSteps = 1500;  // 30 s
constexpr double kSpeedMps = 0.5;
double TurnRate(int k) { return k < 1000 ? 0.2 : 0.0; }  // 4 rad of turning, then straight

std::string WriteBag(const std::string& name, const Synthetic& c, Truth* truth) {
  const std::string path = testing::TempDir() + name;
  std::string error;
  auto bag = exec::log::BagWriter::Open(path, 256, &error);
  EXPECT_NE(bag, nullptr) << error;
  std::vector<uint8_t> buf;
  const int64_t t0_ns = 1'000'000'000'000;
  if (c.write_tf) {
    const Eigen::Quaterniond q(c.base_from_imu);
    const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
    SerializeRotation(t0_ns, "base_link", "imu_link", xyzw, &buf);
    EXPECT_TRUE(bag->Write("/tf_static", TfType(), t0_ns, buf.data(), buf.size(), &error));
  }
  double heading = c.imu_heading_offset_rad, x = 0.0, y = 0.0;
  for (int k = 0; k <= kSteps; ++k) {
    const int64_t t_ns = t0_ns + static_cast<int64_t>(k) * 20'000'000;
    const double omega = TurnRate(k);
    // The odometry: its own frame starts at heading 0, whatever the IMU says.
    PlanarState odom;
    odom.time_ns = t_ns;
    odom.v_mps = kSpeedMps;
    odom.omega_radps = omega;
    SerializeOdometry(odom, &buf);
    EXPECT_TRUE(bag->Write("/odom", OdometryType(), t_ns, buf.data(), buf.size(), &error));
    if (k > 0) {  // the state at step k, integrated as the EKF does (heading of the step's start)
      x += kSpeedMps * std::cos(heading) * kDtS;
      y += kSpeedMps * std::sin(heading) * kDtS;
      heading += omega * kDtS;
    }
    const double t_s = k * kDtS;
    const double imu_heading =
        heading + (c.jump_at_s >= 0.0 && t_s >= c.jump_at_s ? c.jump_rad : 0.0);
    const Eigen::Matrix3d world_from_imu =
        Eigen::AngleAxisd(imu_heading, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        c.base_from_imu;
    const Eigen::Quaterniond q(world_from_imu);
    const Eigen::Vector3d rate = c.base_from_imu.transpose() * Eigen::Vector3d(0.0, 0.0, omega);
    ImuReading r;
    r.time_ns = t_ns;
    r.frame = "imu_link";
    const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
    for (int i = 0; i < 4; ++i) r.orientation_xyzw[i] = xyzw[i];
    r.orientation_cov[0] = r.orientation_cov[4] = r.orientation_cov[8] = 1e-4;
    for (int i = 0; i < 3; ++i) r.rate_radps[i] = rate[i];
    SerializeImu(r, &buf);
    EXPECT_TRUE(bag->Write("/imu/data", ImuType(), t_ns, buf.data(), buf.size(), &error));
    truth->imu_yaw_rad = imu_heading;
  }
  EXPECT_TRUE(bag->Close(&error)) << error;
  truth->x_m = x;
  truth->y_m = y;
  truth->yaw_rad = heading;
  return path;
}

nlohmann::json RunBench(const std::string& bag, int reacquire_after = 25,
                        std::vector<double> mount_rpy = {}) {
  BenchEkfArgs args;
  args.bag = bag;
  args.reacquire_after = reacquire_after;
  args.imu_mount_rpy_rad = mount_rpy;
  nlohmann::json out;
  EXPECT_EQ(BenchEkf(args, &out), 0);
  return out;
}

double EndError(const nlohmann::json& out, const Truth& t) {
  return std::hypot(out["final_x_m"].get<double>() - t.x_m, out["final_y_m"].get<double>() - t.y_m);
}

double AngleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

TEST(BenchEkfTest, StartsFromTheImusHeadingWhenItIsFarFromTheOdometrys) {
  Synthetic c;
  c.imu_heading_offset_rad = 2.0;  // the odometry starts at 0
  Truth t;
  const nlohmann::json out = RunBench(WriteBag("/ekf_offset.bag", c, &t));
  EXPECT_LT(EndError(out, t), 0.02) << out.dump();
  EXPECT_EQ(out["gated_inputs"], 0);
  EXPECT_EQ(out["reacquisitions"], 0);
  EXPECT_EQ(out["imu_yaw_updates"], kSteps);
  // Started from the odometry's heading it would end 2 rad round the start, metres away.
  EXPECT_GT(std::hypot(t.x_m, t.y_m), 5.0);
}

TEST(BenchEkfTest, ARotatedImuIsReadThroughItsMounting) {
  Synthetic c;
  c.imu_heading_offset_rad = 0.3;
  // As robot_localization's Husky bag: rolled +90 degrees, then yawed -90 degrees.
  c.base_from_imu = (Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  Truth t;
  c.write_tf = true;
  const nlohmann::json from_tf = RunBench(WriteBag("/ekf_mount_tf.bag", c, &t));
  EXPECT_LT(EndError(from_tf, t), 0.02) << from_tf.dump();
  EXPECT_EQ(from_tf["imu_mount"]["source"], "/tf_static base_link -> imu_link");
  EXPECT_EQ(from_tf["gated_inputs"], 0);

  c.write_tf = false;
  const std::string no_tf = WriteBag("/ekf_mount_none.bag", c, &t);
  const nlohmann::json given = RunBench(no_tf, 25, {M_PI / 2, 0.0, -M_PI / 2});
  EXPECT_LT(EndError(given, t), 0.02) << given.dump();
  EXPECT_EQ(given["imu_mount"]["source"], "--imu-mount-rpy");

  // Unknown, the mounting is taken as the identity: the gyro misses the turns, which the check
  // tells, and the end is far off.
  const nlohmann::json unknown = RunBench(no_tf);
  EXPECT_GT(EndError(unknown, t), 1.0);
  EXPECT_LT(unknown["gyro_turn_rad"].get<double>(),
            0.5 * unknown["heading_turn_rad"].get<double>());
  EXPECT_NEAR(given["gyro_turn_rad"].get<double>(), given["heading_turn_rad"].get<double>(), 0.05);
}

TEST(BenchEkfTest, AHeadingThatJumpsIsReacquiredAndCounted) {
  Synthetic c;
  c.jump_at_s = 10.0;
  c.jump_rad = 1.5;
  Truth t;
  const std::string bag = WriteBag("/ekf_jump.bag", c, &t);
  const nlohmann::json never = RunBench(bag, 0);
  EXPECT_EQ(never["reacquisitions"], 0);
  EXPECT_GT(never["gated_inputs"].get<int>(), 900);  // every heading after the jump (1000)
  EXPECT_GT(AngleBetween(never["final_yaw_rad"], t.imu_yaw_rad), 1.4);

  const nlohmann::json reacquired = RunBench(bag, 25);
  EXPECT_GE(reacquired["reacquisitions"].get<int>(), 1);
  EXPECT_LT(reacquired["gated_inputs"].get<int>(), 100);
  EXPECT_LT(AngleBetween(reacquired["final_yaw_rad"], t.imu_yaw_rad), 0.02) << reacquired.dump();
}

}  // namespace
}  // namespace toponav::app::bench
