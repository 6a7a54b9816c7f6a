#include "exec/app/report/canvas.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "exec/atomic_file.h"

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

bool Canvas::ClaimLabel(cv::Point p, int spacing_px) {
  for (const cv::Point& q : labels_) {
    if (std::abs(q.x - p.x) < spacing_px && std::abs(q.y - p.y) < spacing_px / 2 + 4) return false;
  }
  labels_.push_back(p);
  return true;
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

namespace {

// `text` within `max_width_px`: the font shrinks from `scale` to `min_scale`, and what still does
// not fit is wrapped at spaces onto the next line (at most `max_lines`; the last is cut with
// "..."). Draws the lines from `first_baseline` down, `line_px` apart.
void PutFitted(cv::Mat* img, const std::string& text, cv::Point first_baseline, int max_width_px,
               double scale, double min_scale, int line_px, int max_lines, const cv::Scalar& ink) {
  int baseline = 0;
  auto width = [&](const std::string& t, double sc) {
    return cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, sc, 1, &baseline).width;
  };
  while (scale > min_scale && width(text, scale) > max_width_px) scale -= 0.02;
  std::vector<std::string> lines(1);
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    const std::string joined = lines.back().empty() ? word : lines.back() + " " + word;
    if (!lines.back().empty() && width(joined, scale) > max_width_px) {
      if (static_cast<int>(lines.size()) == max_lines) {
        lines.back() += " ...";
        break;
      }
      lines.push_back(word);
    } else {
      lines.back() = joined;
    }
    start = end + 1;
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    cv::putText(*img, lines[i], first_baseline + cv::Point(0, static_cast<int>(i) * line_px),
                cv::FONT_HERSHEY_SIMPLEX, scale, ink, 1, cv::LINE_AA);
  }
}

}  // namespace

void Canvas::Title(const std::string& text) {
  PutFitted(&img_, text, cv::Point(10, 16), img_.cols - 20, 0.55, 0.4, 16, 2, cv::Scalar(0, 0, 0));
}

void Canvas::Legend(const std::string& text) {
  PutFitted(&img_, text, cv::Point(10, img_.rows - 18), img_.cols - 20, 0.42, 0.32, 13, 2,
            cv::Scalar(60, 60, 60));
}

cv::Scalar CategoryColour(int32_t k) {
  static const cv::Scalar palette[] = {{200, 90, 30},  {60, 170, 60},  {40, 40, 220}, {0, 140, 255},
                                       {160, 60, 160}, {30, 160, 200}, {120, 120, 0}, {90, 90, 90}};
  return palette[static_cast<size_t>(k) % 8];
}

void DrawWalls(const algorithms::OccupancyGrid& g, const Bounds& crop, Canvas* c) {
  const double r = g.resolution_m();
  const int x0 = std::max(0, static_cast<int>(std::floor((crop.min_x - g.origin_x_m()) / r)));
  const int y0 = std::max(0, static_cast<int>(std::floor((crop.min_y - g.origin_y_m()) / r)));
  const int x1 =
      std::min(g.width() - 1, static_cast<int>(std::ceil((crop.max_x - g.origin_x_m()) / r)));
  const int y1 =
      std::min(g.height() - 1, static_cast<int>(std::ceil((crop.max_y - g.origin_y_m()) / r)));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (!g.Occupied(cx, cy)) continue;
      const double x = g.origin_x_m() + cx * r;
      const double y = g.origin_y_m() + cy * r;
      if (x < crop.min_x || x > crop.max_x || y < crop.min_y || y > crop.max_y) continue;
      cv::rectangle(c->img(), c->Px(x, y + r), c->Px(x + r, y), cv::Scalar(70, 70, 70), cv::FILLED);
    }
  }
}

bool SavePng(const std::string& path, const cv::Mat& img, std::string* error) {
  std::vector<uint8_t> png;
  try {
    if (!cv::imencode(".png", img, png)) {
      *error = path + ": cannot encode PNG";
      return false;
    }
  } catch (const cv::Exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
  const exec::Status s = exec::WriteFileAtomically(path, png, "picture");
  if (!s.ok()) *error = s.message();
  return s.ok();
}

}  // namespace toponav::app::report
