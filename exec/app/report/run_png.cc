#include "exec/app/report/run_png.h"

#include "exec/app/report/canvas.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace toponav::app::report {

namespace {

// The world's extent and everything drawn in it; a 2 m square when there is nothing. A world over
// 40 m a side (a building's SLAM map) is cut to the track and the goals, 4 m around them.
Canvas CanvasFor(const PictureInput& in) {
  Bounds box;
  auto grow = [&](double x, double y) { box.Grow(x, y); };
  const bool large =
      in.world != nullptr && !in.world->empty() &&
      std::max(in.world->width(), in.world->height()) * in.world->resolution_m() > 40.0 &&
      (!in.goals.empty() || (in.track != nullptr && !in.track->empty()));
  if (in.world != nullptr && !in.world->empty() && !large) {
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
  if (box.min_x > box.max_x) return Canvas(-1, 1, -1, 1);
  if (large) return Canvas(box.min_x - 4.0, box.max_x + 4.0, box.min_y - 4.0, box.max_y + 4.0);
  return Canvas(box.min_x, box.max_x, box.min_y, box.max_y);
}

// Ground truth (green) and odometry (blue, dark red where the safety task held the robot).
void DrawTrack(const std::vector<TrackPoint>& t, bool has_truth, Canvas* c) {
  for (size_t i = 1; i < t.size(); ++i) {
    if (has_truth) {
      c->Line(t[i - 1].truth_x_m, t[i - 1].truth_y_m, t[i].truth_x_m, t[i].truth_y_m,
              cv::Scalar(60, 170, 60), 3);
    }
    c->Line(t[i - 1].odom_x_m, t[i - 1].odom_y_m, t[i].odom_x_m, t[i].odom_y_m,
            t[i].stop_reason != 0 ? cv::Scalar(30, 30, 150) : cv::Scalar(200, 90, 30), 1);
  }
  if (!t.empty()) {
    cv::circle(c->img(), c->Px(t.front().odom_x_m, t.front().odom_y_m), 6, cv::Scalar(0, 0, 0), 2);
  }
}

void DrawGoals(const std::vector<algorithms::Pose2d>& goals, Canvas* c) {
  for (size_t i = 0; i < goals.size(); ++i) {
    const auto& g = goals[i];
    const cv::Point a = c->Px(g.x_m, g.y_m);
    const cv::Point b =
        c->Px(g.x_m + 0.35 * std::cos(g.yaw_rad), g.y_m + 0.35 * std::sin(g.yaw_rad));
    cv::arrowedLine(c->img(), a, b, cv::Scalar(0, 140, 255), 2, cv::LINE_AA, 0, 0.3);
    if (!c->ClaimLabel(a)) continue;  // crowded goals: some unlabelled
    cv::putText(c->img(), std::to_string(i + 1), a + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(0, 110, 230), 1, cv::LINE_AA);
  }
}

}  // namespace

bool WriteRunPng(const std::string& path, const PictureInput& in, std::string* error) {
  Canvas c = CanvasFor(in);
  if (in.world != nullptr) {
    const algorithms::OccupancyGrid& g = *in.world;
    Bounds all;  // every cell
    all.Grow(g.origin_x_m(), g.origin_y_m());
    all.Grow(g.origin_x_m() + g.width() * g.resolution_m(),
             g.origin_y_m() + g.height() * g.resolution_m());
    DrawWalls(g, all, &c);
  }
  c.Grid();
  if (in.laser_points != nullptr) {
    for (const auto& [x, y] : *in.laser_points) {
      cv::circle(c.img(), c.Px(x, y), 1, cv::Scalar(60, 60, 230), cv::FILLED);
    }
  }
  if (in.track != nullptr) DrawTrack(*in.track, in.has_truth, &c);
  for (const auto& d : in.disks) c.Ring(d, cv::Scalar(200, 60, 160), 1);
  for (const auto& o : in.appeared) c.Ring(o, cv::Scalar(30, 30, 220), 2);
  for (size_t i = 1; i < in.path.size(); ++i) {
    c.Line(in.path[i - 1].x_m, in.path[i - 1].y_m, in.path[i].x_m, in.path[i].y_m,
           cv::Scalar(160, 160, 0), 1);
  }
  DrawGoals(in.goals, &c);
  c.Axes();
  c.Title(in.title);
  c.Legend(
      "walls dark, laser red, truth green, odometry blue (dark red: safety hold), goals orange, "
      "appeared obstacles red rings, disks purple, A* path teal, grid 1 m");
  return SavePng(path, c.img(), error);
}

bool WritePanoramaPng(const std::string& path, const tasks::PanoramaMsg& pano,
                      const std::string& caption, std::string* error) {
  const cv::Mat gray(tasks::PanoramaMsg::kHeight, tasks::PanoramaMsg::kWidth, CV_8UC1,
                     const_cast<uint8_t*>(pano.gray.data()));
  cv::Mat big;
  cv::resize(gray, big, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
  // A caption strip above (where and when), a bearing axis below (the columns' bearing).
  constexpr int kCaptionPx = 24, kAxisPx = 22;
  cv::Mat img(big.rows + kCaptionPx + kAxisPx, big.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::cvtColor(big, img(cv::Rect(0, kCaptionPx, big.cols, big.rows)), cv::COLOR_GRAY2BGR);
  cv::putText(
      img, caption + "; camera frame " + std::to_string(pano.frames) + "; below: bearing, deg",
      cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const int y = kCaptionPx + big.rows;
  for (int deg = 0; deg <= 360; deg += 45) {
    const int x = std::min(big.cols - 1, deg * big.cols / 360);
    cv::line(img, {x, y}, {x, y + 5}, cv::Scalar(60, 60, 60), 1);
    cv::putText(img, std::to_string(deg),
                cv::Point(std::max(0, std::min(x - 8, big.cols - 24)), y + 18),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  return SavePng(path, img, error);
}

}  // namespace toponav::app::report
