// Readers for the real laser logs the localization benchmark uses (../shared/data/README.md):
// CARMEN logs (FLASER lines, plain or gzip) with their SLAM-corrected laser poses, and the
// BreezySLAM URG-04LX log with wheel encoder ticks. Bad lines are errors naming file and line.
#pragma once

#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "exec/status.h"

namespace toponav::app::datasets {

struct LogScan {
  double stamp_s = 0.0;        // the log's own clock
  algorithms::Pose2d pose;     // laser pose: corrected (CARMEN) or wheel odometry (BreezySLAM)
  std::vector<double> xs, ys;  // returns in the laser frame (no-return readings dropped)
};

exec::Status LoadCarmenLog(const std::string& path, std::vector<LogScan>* scans);
exec::Status LoadBreezySlamLog(const std::string& path, std::vector<LogScan>* scans);

}  // namespace toponav::app::datasets
