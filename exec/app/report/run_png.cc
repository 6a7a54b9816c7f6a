#include "exec/app/report/run_png.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace toponav::app::report {

bool WriteRunPng(const std::string& path, const PictureInput& in, std::string* error) {
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  auto grow = [&](double x, double y) {
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  };
  if (in.world != nullptr && !in.world->empty()) {
    grow(in.world->origin_x_m(), in.world->origin_y_m());
    grow(in.world->origin_x_m() + in.world->width() * in.world->resolution_m(),
         in.world->origin_y_m() + in.world->height() * in.world->resolution_m());
  }
  if (in.track != nullptr) {
    for (const TrackPoint& p : *in.track) {
      grow(p.odom_x_m, p.odom_y_m);
      if (in.has_truth) grow(p.truth_x_m, p.truth_y_m);
    }
  }
  for (const auto& g : in.goals) grow(g.x_m, g.y_m);
  if (min_x > max_x) {
    min_x = min_y = -1;
    max_x = max_y = 1;
  }
  const int size_px = 900, margin_px = 40;
  const double span = std::max({max_x - min_x, max_y - min_y, 1.0});
  const double ppm = (size_px - 2 * margin_px) / span;
  const int w = static_cast<int>((max_x - min_x) * ppm) + 2 * margin_px;
  const int h = static_cast<int>((max_y - min_y) * ppm) + 2 * margin_px + 30;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x, double y) {
    return cv::Point(margin_px + static_cast<int>((x - min_x) * ppm),
                     h - 30 - margin_px - static_cast<int>((y - min_y) * ppm));
  };
  if (in.world != nullptr) {
    const auto& g = *in.world;
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        if (!g.Occupied(cx, cy)) continue;
        const double x = g.origin_x_m() + cx * g.resolution_m();
        const double y = g.origin_y_m() + cy * g.resolution_m();
        cv::rectangle(img, px(x, y + g.resolution_m()), px(x + g.resolution_m(), y),
                      cv::Scalar(70, 70, 70), cv::FILLED);
      }
    }
  }
  for (double gx = std::floor(min_x); gx <= max_x; gx += 1.0) {
    cv::line(img, px(gx, min_y), px(gx, max_y), cv::Scalar(232, 232, 232), 1);
  }
  for (double gy = std::floor(min_y); gy <= max_y; gy += 1.0) {
    cv::line(img, px(min_x, gy), px(max_x, gy), cv::Scalar(232, 232, 232), 1);
  }
  if (in.laser_points != nullptr) {
    for (const auto& [x, y] : *in.laser_points) {
      cv::circle(img, px(x, y), 1, cv::Scalar(60, 60, 230), cv::FILLED);
    }
  }
  if (in.track != nullptr) {
    const auto& t = *in.track;
    for (size_t i = 1; i < t.size(); ++i) {
      if (in.has_truth) {
        cv::line(img, px(t[i - 1].truth_x_m, t[i - 1].truth_y_m),
                 px(t[i].truth_x_m, t[i].truth_y_m), cv::Scalar(60, 170, 60), 3, cv::LINE_AA);
      }
      cv::line(img, px(t[i - 1].odom_x_m, t[i - 1].odom_y_m), px(t[i].odom_x_m, t[i].odom_y_m),
               t[i].stop_reason != 0 ? cv::Scalar(30, 30, 150) : cv::Scalar(200, 90, 30), 1,
               cv::LINE_AA);
    }
    if (!t.empty())
      cv::circle(img, px(t.front().odom_x_m, t.front().odom_y_m), 6, cv::Scalar(0, 0, 0), 2);
  }
  const auto ring = [&](const std::array<double, 3>& c, const cv::Scalar& colour, int width) {
    cv::circle(img, px(c[0], c[1]), std::max(1, static_cast<int>(c[2] * ppm)), colour, width,
               cv::LINE_AA);
  };
  for (const auto& d : in.disks) ring(d, cv::Scalar(200, 60, 160), 1);
  for (const auto& o : in.appeared) ring(o, cv::Scalar(30, 30, 220), 2);
  for (size_t i = 1; i < in.path.size(); ++i) {
    cv::line(img, px(in.path[i - 1].x_m, in.path[i - 1].y_m), px(in.path[i].x_m, in.path[i].y_m),
             cv::Scalar(160, 160, 0), 1, cv::LINE_AA);
  }
  for (size_t i = 0; i < in.goals.size(); ++i) {
    const auto& g = in.goals[i];
    const cv::Point a = px(g.x_m, g.y_m);
    const cv::Point b = px(g.x_m + 0.35 * std::cos(g.yaw_rad), g.y_m + 0.35 * std::sin(g.yaw_rad));
    cv::arrowedLine(img, a, b, cv::Scalar(0, 140, 255), 2, cv::LINE_AA, 0, 0.3);
    cv::putText(img, std::to_string(i + 1), a + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 110, 230), 1, cv::LINE_AA);
  }
  cv::putText(img, in.title, cv::Point(10, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0),
              1, cv::LINE_AA);
  cv::putText(img,
              "walls dark, laser red, truth green, odometry blue (dark red: safety hold), goals "
              "orange, appeared obstacles red rings, disks purple, A* path teal, grid 1 m",
              cv::Point(10, h - 10), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(60, 60, 60), 1,
              cv::LINE_AA);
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

bool WritePanoramaPng(const std::string& path, const tasks::PanoramaMsg& pano, std::string* error) {
  const cv::Mat gray(tasks::PanoramaMsg::kHeight, tasks::PanoramaMsg::kWidth, CV_8UC1,
                     const_cast<uint8_t*>(pano.gray.data()));
  cv::Mat big;
  cv::resize(gray, big, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
  try {
    if (cv::imwrite(path, big)) return true;
  } catch (const cv::Exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
  *error = path + ": cannot write PNG";
  return false;
}

}  // namespace toponav::app::report
