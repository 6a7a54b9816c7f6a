#include "exec/app/report/explore_png.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "exec/app/report/canvas.h"

namespace toponav::app::report {

bool WriteExplorePng(const std::string& path, const ExplorePicture& in, std::string* error) {
  Bounds box;
  auto grow = [&](double x, double y) { box.Grow(x, y); };
  const auto cell_x = [&](int cx) { return in.origin_x_m + cx * in.cell_m; };
  const auto cell_y = [&](int cy) { return in.origin_y_m + cy * in.cell_m; };
  if (in.cover != nullptr) {
    for (int cy = 0; cy < in.height; ++cy)
      for (int cx = 0; cx < in.width; ++cx)
        if ((*in.cover)[static_cast<size_t>(cy) * in.width + cx]) grow(cell_x(cx), cell_y(cy));
  }
  for (const auto& p : in.track) grow(p.x_m, p.y_m);
  for (const auto& p : in.nodes) grow(p.x_m, p.y_m);
  if (box.min_x > box.max_x) box.min_x = box.min_y = -1.0, box.max_x = box.max_y = 1.0;
  Canvas c(box.min_x - 1.0, box.max_x + 1.0, box.min_y - 1.0, box.max_y + 1.0);
  uint16_t most = 1;
  if (in.overlap != nullptr) {
    for (uint16_t v : *in.overlap) most = std::max(most, v);
  }
  if (in.cover != nullptr) {
    for (int cy = 0; cy < in.height; ++cy) {
      for (int cx = 0; cx < in.width; ++cx) {
        const size_t i = static_cast<size_t>(cy) * in.width + cx;
        const uint8_t v = (*in.cover)[i];
        if (v == 0) continue;
        cv::Scalar colour(200, 200, 255);  // seeable, never seen: pink
        if (v == 2) {
          // Seen: blue, lighter the more nodes' views hold the cell (figure 3.4).
          const double k = in.overlap != nullptr
                               ? static_cast<double>((*in.overlap)[i]) / static_cast<double>(most)
                               : 0.0;
          colour = cv::Scalar(200 + 55 * k, 150 + 100 * k, 110 + 140 * k);
          if (in.overlap != nullptr && (*in.overlap)[i] == 0) colour = cv::Scalar(235, 225, 215);
        }
        cv::rectangle(c.img(), c.Px(cell_x(cx), cell_y(cy) + in.cell_m),
                      c.Px(cell_x(cx) + in.cell_m, cell_y(cy)), colour, cv::FILLED);
      }
    }
  }
  if (in.world != nullptr) {
    DrawWalls(*in.world, {box.min_x - 1.0, box.max_x + 1.0, box.min_y - 1.0, box.max_y + 1.0}, &c);
  }
  c.Grid();
  for (size_t i = 1; i < in.track.size(); ++i) {
    c.Line(in.track[i - 1].x_m, in.track[i - 1].y_m, in.track[i].x_m, in.track[i].y_m,
           cv::Scalar(60, 170, 60), 1);
  }
  for (const auto& [a, b] : in.edges) {
    if (a >= in.nodes.size() || b >= in.nodes.size()) continue;
    c.Line(in.nodes[a].x_m, in.nodes[a].y_m, in.nodes[b].x_m, in.nodes[b].y_m,
           cv::Scalar(40, 40, 40), 2);
  }
  for (size_t i = 0; i < in.nodes.size(); ++i) {
    const cv::Point p = c.Px(in.nodes[i].x_m, in.nodes[i].y_m);
    cv::circle(c.img(), p, 5, cv::Scalar(160, 40, 20), cv::FILLED, cv::LINE_AA);
    if (!c.ClaimLabel(p)) continue;  // crowded: this node goes unlabelled
    cv::putText(c.img(), std::to_string(i), p + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(120, 30, 10), 1, cv::LINE_AA);
  }
  c.Axes();
  c.Title(in.title);
  c.Legend(
      "nodes blue (estimated poses), edges black, view shaded by overlap (lighter: more nodes), "
      "seen by the track only light grey, unseen pink, walls dark, true track green");
  return SavePng(path, c.img(), error);
}

}  // namespace toponav::app::report
