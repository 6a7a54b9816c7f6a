#include "algorithms/navigation/obstacle_memory.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

namespace {
constexpr double kToleranceM = 0.05;  // range noise allowance of the "seen through" test
}  // namespace

ObstacleMemory::ObstacleMemory(size_t capacity, double horizon_s)
    : disks_(capacity), scratch_(capacity), horizon_ns_(static_cast<int64_t>(horizon_s * 1e9)) {}

void ObstacleMemory::Update(const Pose2d& robot, std::span<const Disk> scan_disks,
                            const PolarScan& polar, int64_t now_ns) {
  const double c = std::cos(robot.yaw_rad), s = std::sin(robot.yaw_rad);
  // New disks first, so that when the memory is full the oldest remembered ones are lost.
  size_t n = 0;
  for (const Disk& d : scan_disks) {
    if (n == scratch_.size()) break;
    Disk w = d;
    w.x_m = robot.x_m + c * d.x_m - s * d.y_m;
    w.y_m = robot.y_m + s * d.x_m + c * d.y_m;
    w.stamp_ns = now_ns;
    scratch_[n++] = w;
  }
  const size_t fresh = n;
  for (size_t k = 0; k < count_ && n < scratch_.size(); ++k) {
    const Disk& d = disks_[k];
    if (now_ns - d.stamp_ns > horizon_ns_) continue;
    const double dx = d.x_m - robot.x_m, dy = d.y_m - robot.y_m;
    const double bx = c * dx + s * dy, by = -s * dx + c * dy;  // base_link
    const double dist = std::hypot(bx, by);
    const double reading = polar.RangeAt(std::atan2(by, bx));
    // Seen through or seen as the current disks: the scan covers it.
    if (std::isfinite(reading) && reading >= dist - d.r_m - kToleranceM) continue;
    bool covered = false;
    for (size_t j = 0; j < fresh && !covered; ++j) {
      const double ex = scratch_[j].x_m - d.x_m, ey = scratch_[j].y_m - d.y_m;
      covered = ex * ex + ey * ey < scratch_[j].r_m * scratch_[j].r_m;
    }
    if (covered) continue;
    scratch_[n++] = d;
  }
  std::swap(disks_, scratch_);
  count_ = n;
}

}  // namespace toponav::algorithms
