#include "exec/app/session/explore_meter.h"

#include <algorithm>
#include <cmath>

namespace toponav::app {
namespace {

constexpr double kSeeableStepM = 1.0;  // seeable: view sampled from reachable cells this far apart

}  // namespace

ExploreMeter::ExploreMeter(const exec::ChannelBus& bus, const hal::sim::SimEnvironment* sim,
                           const algorithms::OccupancyGrid& world, const algorithms::Pose2d& start,
                           double range_m, double robot_radius_m, int frame_ms)
    : explore_(bus.Peek<tasks::ExploreStatusMsg>(tasks::kChannelExplore)),
      sim_(sim),
      world_(world),
      start_(start),
      range_m_(range_m),
      robot_radius_m_(robot_radius_m),
      every_frames_(std::max(1, 200 / std::max(1, frame_ms))),
      frame_s_(frame_ms * 1e-3) {
  cell_m_ = std::max(0.1, world.resolution_m());
  origin_x_ = world.origin_x_m();
  origin_y_ = world.origin_y_m();
  width_ = std::max(1, static_cast<int>(std::ceil(world.width() * world.resolution_m() / cell_m_)));
  height_ =
      std::max(1, static_cast<int>(std::ceil(world.height() * world.resolution_m() / cell_m_)));
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  free_.assign(n, 0);
  for (int cy = 0; cy < height_; ++cy) {
    for (int cx = 0; cx < width_; ++cx) {
      free_[Index(cx, cy)] =
          !world.OccupiedAt(origin_x_ + (cx + 0.5) * cell_m_, origin_y_ + (cy + 0.5) * cell_m_);
    }
  }
  seen_.assign(n, 0);
  last_x_ = sim->pose().x_m;
  last_y_ = sim->pose().y_m;
  samples_.reserve(1 << 16);
}

size_t ExploreMeter::MarkView(double x_m, double y_m, int rays, std::vector<uint8_t>* cells,
                              uint8_t mark) {
  size_t added = 0;
  const double step = 0.5 * cell_m_;
  for (int i = 0; i < rays; ++i) {
    const double a = i * 2.0 * M_PI / rays;
    const double r = world_.CastRay(x_m, y_m, a, range_m_);
    const double c = std::cos(a), s = std::sin(a);
    for (double d = 0.0; d < r; d += step) {
      const int cx = static_cast<int>(std::floor((x_m + d * c - origin_x_) / cell_m_));
      const int cy = static_cast<int>(std::floor((y_m + d * s - origin_y_) / cell_m_));
      if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) break;
      uint8_t& v = (*cells)[Index(cx, cy)];
      if (v != mark && free_[Index(cx, cy)]) {
        if (v == 0) ++added;
        v = mark;
      }
    }
  }
  return added;
}

void ExploreMeter::OnFrameEnd(int64_t frame, exec::Duration now, const std::vector<uint64_t>&) {
  const hal::sim::SimPose& p = sim_->pose();
  path_m_ += std::hypot(p.x_m - last_x_, p.y_m - last_y_);
  last_x_ = p.x_m;
  last_y_ = p.y_m;
  if (explore_.has_value()) {
    const tasks::ExploreStatusMsg& st = explore_.value();
    const uint32_t count = st.method == 0 ? st.nodes : st.bases;
    while (last_count_ < count) {
      node_truth_.push_back({p.x_m, p.y_m, p.yaw_rad});
      ++last_count_;
    }
    while (frame_truth_.size() < st.frames) frame_truth_.push_back({p.x_m, p.y_m, p.yaw_rad});
  }
  if (frame % every_frames_ != 0) return;
  seen_count_ += MarkView(p.x_m, p.y_m, 360, &seen_, 1);
  samples_.push_back({exec::ToSeconds(now), path_m_, seen_count_});
  if (frame % (5 * every_frames_) == 0) track_.push_back({p.x_m, p.y_m, p.yaw_rad});
}

namespace {

struct NodeErrors {
  double sum = 0.0, max = 0.0, odom_sum = 0.0, odom_max = 0.0;
  size_t n = 0;
};

// The nodes' position error against the truth after aligning the first node, and the same for
// the nodes' odometry alone (what laser pose correction is measured against).
NodeErrors MeasureNodeErrors(const algorithms::ExploredMap* map,
                             const std::vector<algorithms::Pose2d>& truth) {
  NodeErrors e;
  if (map == nullptr || map->nodes().empty() || truth.empty()) return e;
  const auto& nodes = map->nodes();
  const algorithms::Pose2d align =
      algorithms::Compose(truth[0], algorithms::Between(nodes[0].pose, algorithms::Pose2d{}));
  const algorithms::Pose2d align_odom =
      algorithms::Compose(truth[0], algorithms::Between(nodes[0].odom, {}));
  for (size_t i = 0; i < nodes.size() && i < truth.size(); ++i) {
    const algorithms::Pose2d p = algorithms::Compose(align, nodes[i].pose);
    const double d = std::hypot(p.x_m - truth[i].x_m, p.y_m - truth[i].y_m);
    e.sum += d;
    e.max = std::max(e.max, d);
    ++e.n;
    const algorithms::Pose2d o = algorithms::Compose(align_odom, nodes[i].odom);
    const double od = std::hypot(o.x_m - truth[i].x_m, o.y_m - truth[i].y_m);
    e.odom_sum += od;
    e.odom_max = std::max(e.odom_max, od);
  }
  return e;
}

}  // namespace

std::vector<size_t> ExploreMeter::Reachable() const {
  // Reachable: cells whose centre holds the robot's disk, connected to the start.
  std::vector<uint8_t> reach(free_.size(), 0);
  std::vector<size_t> queue;
  const int sx = static_cast<int>(std::floor((start_.x_m - origin_x_) / cell_m_));
  const int sy = static_cast<int>(std::floor((start_.y_m - origin_y_) / cell_m_));
  auto fits = [&](int cx, int cy) {
    return !world_.DiskOverlaps(origin_x_ + (cx + 0.5) * cell_m_, origin_y_ + (cy + 0.5) * cell_m_,
                                robot_radius_m_);
  };
  if (sx >= 0 && sy >= 0 && sx < width_ && sy < height_) {
    reach[Index(sx, sy)] = 1;
    queue.push_back(Index(sx, sy));
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int cx = static_cast<int>(queue[head] % static_cast<size_t>(width_));
    const int cy = static_cast<int>(queue[head] / static_cast<size_t>(width_));
    constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const size_t j = Index(nx, ny);
      if (reach[j] || !free_[j] || !fits(nx, ny)) continue;
      reach[j] = 1;
      queue.push_back(j);
    }
  }
  return queue;
}

nlohmann::json ExploreMeter::Finish(const algorithms::ExploredMap* map) {
  const size_t n = free_.size();
  const std::vector<size_t> queue = Reachable();
  // Seeable: the view from reachable cells every kSeeableStepM, joined with what was seen.
  std::vector<uint8_t> seeable(seen_);
  const int stride = std::max(1, static_cast<int>(std::lround(kSeeableStepM / cell_m_)));
  for (size_t j : queue) {
    const int cx = static_cast<int>(j % static_cast<size_t>(width_));
    const int cy = static_cast<int>(j / static_cast<size_t>(width_));
    if (cx % stride != 0 || cy % stride != 0) continue;
    MarkView(origin_x_ + (cx + 0.5) * cell_m_, origin_y_ + (cy + 0.5) * cell_m_, 180, &seeable, 1);
  }
  size_t seeable_count = 0;
  cover_.assign(n, 0);
  for (size_t j = 0; j < n; ++j) {
    if (!seeable[j]) continue;
    ++seeable_count;
    cover_[j] = seen_[j] ? 2 : 1;
  }
  const double area = static_cast<double>(seeable_count);
  const double coverage = area > 0 ? static_cast<double>(seen_count_) / area : 0.0;
  // Overlap: the nodes' views summed.
  double view_cells = 0.0;
  std::vector<uint8_t> one(n, 0);
  overlap_.assign(n, 0);
  for (const algorithms::Pose2d& t : node_truth_) {
    std::fill(one.begin(), one.end(), 0);
    view_cells += static_cast<double>(MarkView(t.x_m, t.y_m, 360, &one, 1));
    for (size_t j = 0; j < n; ++j) overlap_[j] = static_cast<uint16_t>(overlap_[j] + one[j]);
  }
  nlohmann::json t90 = nullptr, t99 = nullptr, path95 = nullptr;
  for (const Sample& s : samples_) {
    const double c = area > 0 ? static_cast<double>(s.seen) / area : 0.0;
    if (t90.is_null() && c >= 0.90) t90 = s.t_s;
    if (path95.is_null() && c >= 0.95) path95 = s.path_m;
    if (t99.is_null() && c >= 0.99) t99 = s.t_s;
  }
  const NodeErrors e = MeasureNodeErrors(map, node_truth_);
  const double err_sum = e.sum, err_max = e.max, odom_sum = e.odom_sum, odom_max = e.odom_max;
  const size_t err_n = e.n;
  nlohmann::json truth = nlohmann::json::array();
  for (const algorithms::Pose2d& t : node_truth_) truth.push_back({t.x_m, t.y_m, t.yaw_rad});
  return {{"nodes_truth", truth},
          {"free_area_m2", area * cell_m_ * cell_m_},
          {"seen_area_m2", static_cast<double>(seen_count_) * cell_m_ * cell_m_},
          {"coverage", coverage},
          {"overlap", area > 0 ? view_cells / area : 0.0},
          {"t90_s", t90},
          {"t99_s", t99},
          {"path_to_95_m", path95},
          {"path_length_m", path_m_},
          {"node_error_m_mean", err_n > 0 ? err_sum / static_cast<double>(err_n) : 0.0},
          {"node_error_m_max", err_max},
          {"node_error_odom_m_mean", err_n > 0 ? odom_sum / static_cast<double>(err_n) : 0.0},
          {"node_error_odom_m_max", odom_max}};
}

}  // namespace toponav::app
