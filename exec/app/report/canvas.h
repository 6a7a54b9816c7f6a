// A drawing area in metres for the run pictures (run.png, map.png): metres to pixels with y up,
// a margin with the axes' labels in metres, a strip for the legend, and a 1 m grid.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"

namespace toponav::app::report {

// The extent of what a picture draws, grown point by point.
struct Bounds {
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  void Grow(double x, double y) {
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  bool empty() const { return min_x > max_x; }
};

class Canvas {
 public:
  static constexpr int kSizePx = 900, kMarginPx = 40, kLegendPx = 30;

  Canvas(double min_x, double max_x, double min_y, double max_y);
  cv::Point Px(double x, double y) const {
    return cv::Point(kMarginPx + static_cast<int>((x - min_x_) * ppm_),
                     img_.rows - kLegendPx - kMarginPx - static_cast<int>((y - min_y_) * ppm_));
  }
  double ppm() const { return ppm_; }
  void Line(double x0, double y0, double x1, double y1, const cv::Scalar& c, int width);
  void Ring(const std::array<double, 3>& c, const cv::Scalar& colour, int width);
  // Grey lines every metre.
  void Grid();
  // Tick labels in metres along the bottom and the left edge, every `step_m` (0: chosen).
  void Axes(double step_m = 0.0);
  void Title(const std::string& text);
  void Legend(const std::string& text);
  cv::Mat& img() { return img_; }
  // True (and the spot taken) when no label was placed within `spacing_px` of `p`: where nodes
  // crowd, only some are labelled.
  bool ClaimLabel(cv::Point p, int spacing_px = 22);

 private:
  double min_x_, max_x_, min_y_, max_y_;
  double ppm_ = 1.0;
  cv::Mat img_;
  std::vector<cv::Point> labels_;
};

// The k-th of 8 distinct colours (BGR), for places, clusters and levels.
cv::Scalar CategoryColour(int32_t k);

// The occupied cells of `g` whose corner lies inside `crop`, dark grey.
void DrawWalls(const algorithms::OccupancyGrid& g, const Bounds& crop, Canvas* c);

// Writes `img` as PNG; false with *error naming the file.
bool SavePng(const std::string& path, const cv::Mat& img, std::string* error);

}  // namespace toponav::app::report
