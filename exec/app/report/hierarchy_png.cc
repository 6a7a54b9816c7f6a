#include "exec/app/report/hierarchy_png.h"

#include <cstdio>

#include "exec/app/report/canvas.h"

#include <algorithm>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace toponav::app::report {
namespace {}  // namespace

namespace {

// The dendrogram's height scale (eq. 5.4's distance, metres) on the left and its leaves' place
// numbers along the bottom (thinned to one label per 14 px where leaves crowd).
template <typename Px>
void DrawDendrogramScale(cv::Mat& img, int32_t n, const std::vector<double>& x_of, double top,
                         int W, int H, int margin, int head, Px px) {
  const cv::Scalar ink(90, 90, 90);
  cv::line(img, {margin - 8, H - margin}, {margin - 8, head}, ink, 1);
  for (int t = 0; t <= 4; ++t) {
    const double d = top * t / 4.0;
    const int y = px(0.0, d).y;
    cv::line(img, {margin - 12, y}, {margin - 8, y}, ink, 1);
    char text[24];
    std::snprintf(text, sizeof(text), "%.1f", d);
    cv::putText(img, text, {2, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1, cv::LINE_AA);
  }
  cv::putText(img, "m", {2, head - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1, cv::LINE_AA);
  std::vector<int32_t> leaves(static_cast<size_t>(n));
  for (int32_t leaf = 0; leaf < n; ++leaf) leaves[static_cast<size_t>(leaf)] = leaf;
  std::sort(leaves.begin(), leaves.end(), [&](int32_t a, int32_t b) {
    return x_of[static_cast<size_t>(a)] < x_of[static_cast<size_t>(b)];
  });
  int last_x = -100;
  for (int32_t leaf : leaves) {
    const int x = px(x_of[static_cast<size_t>(leaf)], 0.0).x;
    if (x - last_x < 14 || x > W - 8) continue;
    last_x = x;
    cv::putText(img, std::to_string(leaf), {x - 4, H - margin + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.3,
                ink, 1, cv::LINE_AA);
  }
  cv::putText(img, "place", {W / 2 - 16, H - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1,
              cv::LINE_AA);
}

}  // namespace

bool WriteDendrogramPng(const std::string& path, const algorithms::SlinkHierarchy& h,
                        std::string* error) {
  const int32_t n = h.num_places();
  const auto& merges = h.merges();
  const int W = std::max(600, std::min(4000, 12 * n + 80)), H = 520, margin = 40, head = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  // Leaf order: depth-first through the merge tree, so that branches do not cross.
  std::vector<int32_t> left(merges.size()), right(merges.size());
  for (size_t k = 0; k < merges.size(); ++k) {
    left[k] = merges[k].left;
    right[k] = merges[k].right;
  }
  std::vector<double> x_of(static_cast<size_t>(n) + merges.size(), 0.0), y_of(x_of.size(), 0.0);
  double next_leaf = 0;
  const double top = merges.empty() ? 1.0 : std::max(1e-9, merges.back().distance);
  std::function<void(int32_t)> place = [&](int32_t c) {
    if (c < n) {
      x_of[static_cast<size_t>(c)] = next_leaf++;
      return;
    }
    const auto k = static_cast<size_t>(c - n);
    place(left[k]);
    place(right[k]);
    x_of[static_cast<size_t>(c)] =
        0.5 * (x_of[static_cast<size_t>(left[k])] + x_of[static_cast<size_t>(right[k])]);
    y_of[static_cast<size_t>(c)] = merges[k].distance;
  };
  std::vector<uint8_t> is_child(x_of.size(), 0);
  for (size_t k = 0; k < merges.size(); ++k)
    is_child[static_cast<size_t>(left[k])] = is_child[static_cast<size_t>(right[k])] = 1;
  for (size_t c = 0; c < x_of.size(); ++c) {
    if (is_child[c] == 0) place(static_cast<int32_t>(c));  // roots (one per component)
  }
  const double sx = (W - 2 * margin) / std::max(1.0, next_leaf - 1);
  auto px = [&](double x, double y) {
    return cv::Point(margin + static_cast<int>(x * sx),
                     H - margin - static_cast<int>(y / top * (H - margin - head)));
  };
  for (size_t k = 0; k < merges.size(); ++k) {
    const auto c = static_cast<size_t>(n) + k;
    for (int32_t child : {left[k], right[k]}) {
      const auto ch = static_cast<size_t>(child);
      cv::line(img, px(x_of[ch], y_of[ch]), px(x_of[ch], y_of[c]), cv::Scalar(60, 60, 60), 1);
    }
    cv::line(img, px(x_of[static_cast<size_t>(left[k])], y_of[c]),
             px(x_of[static_cast<size_t>(right[k])], y_of[c]), cv::Scalar(60, 60, 60), 1);
  }
  // The level cuts: a dashed line at each level's height h(L^i), labelled with its size.
  for (int l = 1; l < h.num_levels(); ++l) {
    const int y = px(0.0, h.level_height(l)).y;
    for (int x = margin; x < W - margin; x += 12)
      cv::line(img, {x, y}, {std::min(x + 6, W - margin), y}, CategoryColour(l - 1), 1);
    // Named as in the thesis: L^1 are the places, so SLINK level l is L^(l+1). Labels are
    // staggered so that levels cut at nearly the same height stay readable.
    cv::putText(img, "L" + std::to_string(l + 1) + ": " + std::to_string(h.level_size(l)),
                cv::Point(W - margin - 70 * l, y - 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                CategoryColour(l - 1), 1, cv::LINE_AA);
  }
  DrawDendrogramScale(img, n, x_of, top, W, H, margin, head,
                      [&](double x, double y) { return px(x, y); });
  std::string sizes;
  for (int l = 0; l < h.num_levels(); ++l)
    sizes += (l ? "/" : "") + std::to_string(h.level_size(l));
  cv::putText(img, "SLINK dendrogram of " + std::to_string(n) + " places, levels " + sizes,
              cv::Point(10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(img, "height: eq. 5.4 distance between place centroids; dashed: level cuts",
              cv::Point(10, 36), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(90, 90, 90), 1,
              cv::LINE_AA);
  return SavePng(path, img, error);
}

bool WriteLevelsPng(const std::string& path, const datasets::PlaceGraph& g,
                    const algorithms::SlinkHierarchy& h,
                    const std::vector<algorithms::PlaceEdge>& edges, std::string* error) {
  if (!g.graph.has_coordinates()) {
    *error = path + ": the graph has no coordinates";
    return false;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int32_t v = 0; v < g.graph.num_nodes(); ++v) {
    x0 = std::min(x0, g.graph.x[static_cast<size_t>(v)]);
    x1 = std::max(x1, g.graph.x[static_cast<size_t>(v)]);
    y0 = std::min(y0, g.graph.y[static_cast<size_t>(v)]);
    y1 = std::max(y1, g.graph.y[static_cast<size_t>(v)]);
  }
  // One panel per level (figures E.1-E.3): the ground nodes, faint, in their cluster's colour;
  // each cluster's centroid; the edges between clusters that the place edges induce.
  const int W = 1000, margin = 30, caption = 24;
  const double scale = (W - 2 * margin) / std::max({x1 - x0, y1 - y0, 1e-9});
  const int panel = static_cast<int>((y1 - y0) * scale) + 2 * margin + caption;
  const int levels = h.num_levels();
  cv::Mat img(panel * levels, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const int32_t mapped = h.num_places();
  for (int l = 0; l < levels; ++l) {
    const int top = l * panel;
    auto px = [&](double x, double y) {
      return cv::Point(margin + static_cast<int>((x - x0) * scale),
                       top + panel - caption - margin - static_cast<int>((y - y0) * scale));
    };
    const std::vector<int32_t>& cluster = h.levels()[static_cast<size_t>(l)];
    const auto k = static_cast<size_t>(h.level_size(l));
    std::vector<double> cx(k, 0), cy(k, 0), cnt(k, 0);
    const int step = std::max(1, g.graph.num_nodes() / 20000);
    for (int32_t v = 0; v < g.graph.num_nodes(); ++v) {
      const int32_t p = g.place_of[static_cast<size_t>(v)];
      if (p >= mapped) continue;
      const auto c = static_cast<size_t>(cluster[static_cast<size_t>(p)]);
      const double x = g.graph.x[static_cast<size_t>(v)], y = g.graph.y[static_cast<size_t>(v)];
      cx[c] += x;
      cy[c] += y;
      cnt[c] += 1;
      if (v % step == 0) {
        const cv::Scalar colour = CategoryColour(static_cast<int32_t>(c));
        cv::circle(img, px(x, y), 1, (colour + cv::Scalar(255, 255, 255) * 1.5) / 2.5, cv::FILLED);
      }
    }
    for (const auto& e : edges) {
      const auto a = static_cast<size_t>(cluster[static_cast<size_t>(e.a)]),
                 b = static_cast<size_t>(cluster[static_cast<size_t>(e.b)]);
      if (a == b || cnt[a] == 0 || cnt[b] == 0) continue;
      cv::line(img, px(cx[a] / cnt[a], cy[a] / cnt[a]), px(cx[b] / cnt[b], cy[b] / cnt[b]),
               cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
    }
    for (size_t c = 0; c < k; ++c) {
      if (cnt[c] == 0) continue;
      cv::circle(img, px(cx[c] / cnt[c], cy[c] / cnt[c]), l == 0 ? 5 : 7,
                 CategoryColour(static_cast<int32_t>(c)), cv::FILLED, cv::LINE_AA);
    }
    const std::string what = l == 0 ? "places" : "clusters";
    cv::putText(img,
                "level " + std::to_string(l + 1) + ": " + std::to_string(k) + " " + what +
                    " (dots: centroids, lines: transition edges between them)",
                cv::Point(10, top + panel - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
    if (l > 0) cv::line(img, {0, top}, {W, top}, cv::Scalar(200, 200, 200), 1);
  }
  return SavePng(path, img, error);
}

}  // namespace toponav::app::report
