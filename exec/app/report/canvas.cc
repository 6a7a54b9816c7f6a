#include "exec/app/report/canvas.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace toponav::app::report {

Canvas::Canvas(double min_x, double max_x, double min_y, double max_y)
    : min_x_(min_x), max_x_(max_x), min_y_(min_y), max_y_(max_y) {
  const double span = std::max({max_x - min_x, max_y - min_y, 1.0});
  ppm_ = (kSizePx - 2 * kMarginPx) / span;
  const int w = static_cast<int>((max_x - min_x) * ppm_) + 2 * kMarginPx;
  const int h = static_cast<int>((max_y - min_y) * ppm_) + 2 * kMarginPx + kLegendPx;
  img_ = cv::Mat(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
}

void Canvas::Line(double x0, double y0, double x1, double y1, const cv::Scalar& c, int width) {
  cv::line(img_, Px(x0, y0), Px(x1, y1), c, width, cv::LINE_AA);
}

void Canvas::Ring(const std::array<double, 3>& c, const cv::Scalar& colour, int width) {
  cv::circle(img_, Px(c[0], c[1]), std::max(1, static_cast<int>(c[2] * ppm_)), colour, width,
             cv::LINE_AA);
}

void Canvas::Grid() {
  const cv::Scalar grey(232, 232, 232);
  for (double gx = std::floor(min_x_); gx <= max_x_; gx += 1.0)
    cv::line(img_, Px(gx, min_y_), Px(gx, max_y_), grey, 1);
  for (double gy = std::floor(min_y_); gy <= max_y_; gy += 1.0)
    cv::line(img_, Px(min_x_, gy), Px(max_x_, gy), grey, 1);
}

void Canvas::Axes(double step_m) {
  if (step_m <= 0.0) {
    const double span = std::max(max_x_ - min_x_, max_y_ - min_y_);
    step_m = span > 60 ? 10.0 : span > 25 ? 5.0 : span > 10 ? 2.0 : 1.0;
  }
  const cv::Scalar ink(90, 90, 90);
  char text[32];
  for (double x = std::ceil(min_x_ / step_m) * step_m; x <= max_x_; x += step_m) {
    std::snprintf(text, sizeof(text), "%g", std::abs(x) < 1e-9 ? 0.0 : x);
    cv::putText(img_, text, Px(x, min_y_) + cv::Point(-8, 16), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink,
                1, cv::LINE_AA);
  }
  for (double y = std::ceil(min_y_ / step_m) * step_m; y <= max_y_; y += step_m) {
    std::snprintf(text, sizeof(text), "%g", std::abs(y) < 1e-9 ? 0.0 : y);
    cv::putText(img_, text, Px(min_x_, y) + cv::Point(-36, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink,
                1, cv::LINE_AA);
  }
  cv::putText(img_, "m", Px(max_x_, min_y_) + cv::Point(4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink,
              1, cv::LINE_AA);
}

void Canvas::Title(const std::string& text) {
  cv::putText(img_, text, cv::Point(10, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

void Canvas::Legend(const std::string& text) {
  // Shrink the font until the legend fits the picture's width.
  double scale = 0.42;
  int baseline = 0;
  while (scale > 0.25 &&
         cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width >
             img_.cols - 20) {
    scale -= 0.02;
  }
  cv::putText(img_, text, cv::Point(10, img_.rows - 10), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
}

bool SavePng(const std::string& path, const cv::Mat& img, std::string* error) {
  try {
    if (cv::imwrite(path, img)) return true;
    *error = path + ": cannot write PNG";
  } catch (const cv::Exception& e) {
    *error = path + ": " + e.what();
  }
  return false;
}

}  // namespace toponav::app::report
