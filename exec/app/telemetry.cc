#include "exec/app/telemetry.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "exec/app/ros_messages.h"

namespace toponav::app {

Telemetry::Telemetry(const exec::ChannelBus& bus, exec::Recorder* recorder,
                     const hal::sim::SimKobuki* truth, int every_frames, size_t expected_points)
    : odom_(bus.Peek<tasks::OdometryMsg>(tasks::kChannelOdom)),
      safe_cmd_(bus.Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd)),
      recorder_(recorder),
      truth_(truth),
      every_frames_(std::max(1, every_frames)) {
  track_.reserve(expected_points);
  buffer_.reserve(1024);
}

void Telemetry::OnFrameEnd(int64_t frame, exec::Duration now,
                           const std::vector<uint64_t>& /*hashes*/) {
  if (safe_cmd_.has_value() && safe_cmd_.value().stop_reason != 0) ++stop_frames_;
  if (frame % every_frames_ != 0 || !odom_.has_value()) return;
  const tasks::OdometryMsg& o = odom_.value();
  TrackPoint p;
  p.t_s = exec::ToSeconds(now);
  p.odom_x_m = o.x_m;
  p.odom_y_m = o.y_m;
  if (truth_ != nullptr) {
    p.truth_x_m = truth_->pose().x_m;
    p.truth_y_m = truth_->pose().y_m;
  }
  p.stop_reason = safe_cmd_.has_value() ? safe_cmd_.value().stop_reason : 0;
  track_.push_back(p);
  if (recorder_ == nullptr) return;
  PlanarState s{exec::Recorder::BagTimeNs(now), o.x_m, o.y_m, o.yaw_rad, o.v_mps, o.omega_radps};
  SerializeOdometry(s, &buffer_);
  recorder_->WriteTelemetry("/odom", OdometryType(), now, buffer_);
  SerializeTf(s, &buffer_);
  recorder_->WriteTelemetry("/tf", TfType(), now, buffer_);
  if (safe_cmd_.has_value()) {
    SerializeTwist(safe_cmd_.value().v_mps, safe_cmd_.value().omega_radps, &buffer_);
    recorder_->WriteTelemetry("/cmd_vel", TwistType(), now, buffer_);
  }
}

bool WriteTrackPng(const std::string& path, const std::vector<TrackPoint>& track,
                   const std::string& title, std::string* error) {
  double min_x = -1.0, max_x = 1.0, min_y = -1.0, max_y = 1.0;
  for (const TrackPoint& p : track) {
    min_x = std::min({min_x, p.odom_x_m, p.truth_x_m});
    max_x = std::max({max_x, p.odom_x_m, p.truth_x_m});
    min_y = std::min({min_y, p.odom_y_m, p.truth_y_m});
    max_y = std::max({max_y, p.odom_y_m, p.truth_y_m});
  }
  const int size_px = 800;
  const int margin_px = 50;
  const double span = std::max(max_x - min_x, max_y - min_y) + 1.0;
  const double px_per_m = (size_px - 2 * margin_px) / span;
  cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar(255, 255, 255));
  auto to_px = [&](double x, double y) {
    return cv::Point(margin_px + static_cast<int>((x - min_x + 0.5) * px_per_m),
                     size_px - margin_px - static_cast<int>((y - min_y + 0.5) * px_per_m));
  };
  for (double g = std::floor(min_x - 0.5); g <= max_x + 0.5; g += 1.0) {
    cv::line(img, to_px(g, min_y - 0.5), to_px(g, max_y + 0.5), cv::Scalar(225, 225, 225), 1);
  }
  for (double g = std::floor(min_y - 0.5); g <= max_y + 0.5; g += 1.0) {
    cv::line(img, to_px(min_x - 0.5, g), to_px(max_x + 0.5, g), cv::Scalar(225, 225, 225), 1);
  }
  for (size_t i = 1; i < track.size(); ++i) {
    const TrackPoint& a = track[i - 1];
    const TrackPoint& b = track[i];
    cv::line(img, to_px(a.truth_x_m, a.truth_y_m), to_px(b.truth_x_m, b.truth_y_m),
             cv::Scalar(60, 170, 60), 2, cv::LINE_AA);
    cv::line(img, to_px(a.odom_x_m, a.odom_y_m), to_px(b.odom_x_m, b.odom_y_m),
             b.stop_reason != 0 ? cv::Scalar(40, 40, 220) : cv::Scalar(200, 90, 30), 1,
             cv::LINE_AA);
  }
  if (!track.empty()) {
    cv::circle(img, to_px(track.front().odom_x_m, track.front().odom_y_m), 6, cv::Scalar(0, 0, 0),
               2);
  }
  cv::putText(img, title, cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "blue: odometry  green: ground truth  red: safety stop  grid: 1 m",
              cv::Point(10, size_px - 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60),
              1, cv::LINE_AA);
  try {
    if (!cv::imwrite(path, img)) {
      *error = path + ": cannot write PNG";
      return false;
    }
  } catch (const cv::Exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
  return true;
}

}  // namespace toponav::app
