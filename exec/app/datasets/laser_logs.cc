#include "exec/app/datasets/laser_logs.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "exec/input_file.h"

namespace toponav::app::datasets {

namespace {

// Reads a whole file, inflating it when it is gzip (zlib reads plain files as they are).
bool ReadMaybeGzip(const std::string& path, std::string* text) {
  if (!exec::CheckInputFile(path, "log").ok()) return false;
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) text->append(buf, static_cast<size_t>(n));
  const bool ok = n == 0;
  gzclose(f);
  return ok;
}

exec::Status LineError(const std::string& path, size_t line, const std::string& what) {
  return exec::Status::Error(path + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

exec::Status LoadCarmenLog(const std::string& path, std::vector<LogScan>* scans) {
  std::string text;
  if (!ReadMaybeGzip(path, &text)) return exec::Status::Error(path + ": cannot read log");
  std::istringstream in(text);
  std::string line;
  size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.starts_with("FLASER ")) continue;  // comments, PARAM, ODOM, ... are skipped
    std::istringstream ls(line.substr(7));
    int n = 0;
    if (!(ls >> n) || n <= 0 || n > 4096) return LineError(path, line_no, "bad FLASER count");
    std::vector<double> ranges(static_cast<size_t>(n));
    for (double& r : ranges) {
      if (!(ls >> r) || !std::isfinite(r)) return LineError(path, line_no, "bad FLASER range");
    }
    LogScan s;
    double ox, oy, ot;
    std::string host;
    double ipc_ts;
    if (!(ls >> s.pose.x_m >> s.pose.y_m >> s.pose.yaw_rad >> ox >> oy >> ot >> ipc_ts >> host >>
          s.stamp_s)) {
      return LineError(path, line_no, "FLASER needs x y theta odom_x odom_y odom_theta ts host ts");
    }
    // 180 degrees from -90 degrees; pi/n for 180 or 360 readings, pi/(n-1) for 181 or 361.
    const double step = (n % 2 == 1) ? M_PI / (n - 1) : M_PI / n;
    double max_r = 0.0;
    for (double r : ranges) max_r = std::max(max_r, r);
    for (int i = 0; i < n; ++i) {
      const double r = ranges[static_cast<size_t>(i)];
      // Readings at the maximum are "no return".
      if (r <= 0.01 || r >= 0.999 * max_r || r >= 49.9) continue;
      const double a = -M_PI / 2 + i * step;
      s.xs.push_back(r * std::cos(a));
      s.ys.push_back(r * std::sin(a));
    }
    scans->push_back(std::move(s));
  }
  if (scans->empty()) return exec::Status::Error(path + ": no FLASER line");
  return exec::Status::Ok();
}

exec::Status LoadBreezySlamLog(const std::string& path, std::vector<LogScan>* scans) {
  std::string text;
  if (!ReadMaybeGzip(path, &text)) return exec::Status::Error(path + ": cannot read log");
  std::istringstream in(text);
  std::string line;
  size_t line_no = 0;
  // The robot (README): wheel radius 77 mm, half axle 165 mm, 2000 ticks per 180 degrees of
  // wheel, laser 145 mm ahead of the axle; URG-04LX steps 44..725, 1024 steps per turn.
  constexpr double kMPerTick = 0.077 * M_PI / 2000.0;
  constexpr double kAxle = 2.0 * 0.165;
  constexpr double kLaserX = 0.145;
  double x = 0.0, y = 0.0, yaw = 0.0;
  long last_l = 0, last_r = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::vector<double> v;  // integers, except a few sensor fields printed with decimals
    double value;
    while (ls >> value) v.push_back(value);
    if (v.size() < 706) return LineError(path, line_no, "needs 706 numbers");
    if (!std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); })) {
      return LineError(path, line_no, "a value is not a number");
    }
    const long l = std::lround(v[2]), r = std::lround(v[3]);
    if (!first) {
      const double dl = static_cast<double>(l - last_l) * kMPerTick;
      const double dr = static_cast<double>(r - last_r) * kMPerTick;
      const double ds = 0.5 * (dl + dr), dyaw = (dr - dl) / kAxle;
      x += ds * std::cos(yaw + 0.5 * dyaw);
      y += ds * std::sin(yaw + 0.5 * dyaw);
      yaw = algorithms::WrapAngle(yaw + dyaw);
    }
    first = false;
    last_l = l;
    last_r = r;
    LogScan s;
    s.stamp_s = v[0] * 1e-6;
    s.pose = {x + kLaserX * std::cos(yaw), y + kLaserX * std::sin(yaw), yaw};
    for (int k = 0; k < 682; ++k) {
      const double mm = v[static_cast<size_t>(24 + k)];
      if (mm < 20) continue;  // 0: no return; below 20: URG error codes
      const double a = (44 + k - 384) * 2.0 * M_PI / 1024.0;
      s.xs.push_back(mm * 1e-3 * std::cos(a));
      s.ys.push_back(mm * 1e-3 * std::sin(a));
    }
    scans->push_back(std::move(s));
  }
  if (scans->empty()) return exec::Status::Error(path + ": no scan line");
  return exec::Status::Ok();
}

}  // namespace toponav::app::datasets
