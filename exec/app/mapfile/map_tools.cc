#include "exec/app/mapfile/map_tools.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "algorithms/exploration/scan_grid.h"
#include "algorithms/topomap/hierarchy_check.h"
#include "algorithms/topomap/slink_hierarchy.h"
#include "algorithms/topomap/topo_map_build.h"
#include "exec/app/datasets/floor_labels.h"
#include "exec/app/report/canvas.h"
#include "exec/app/report/hierarchy_png.h"
#include "exec/atomic_file.h"

namespace toponav::app::mapfile {
namespace {

using algorithms::Pose2d;
using algorithms::TopoMap;

// Every scan point in the map frame, and the nodes, grown into b.
report::Bounds Extent(const TopoMap& map, bool with_scans) {
  report::Bounds b;
  for (const algorithms::TopoNode& n : map.nodes) {
    b.Grow(n.pose.x_m, n.pose.y_m);
    if (!with_scans) continue;
    const double c = std::cos(n.pose.yaw_rad), s = std::sin(n.pose.yaw_rad);
    for (size_t i = 0; i < n.xs.size(); ++i) {
      b.Grow(n.pose.x_m + c * n.xs[i] - s * n.ys[i], n.pose.y_m + s * n.xs[i] + c * n.ys[i]);
    }
  }
  return b;
}

std::string Fixed(double v, int digits = 2) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

}  // namespace

std::string MapInfoText(const TopoMap& map, const std::string& name) {
  std::ostringstream out;
  size_t points = 0, described = 0;
  for (const algorithms::TopoNode& n : map.nodes) {
    points += n.xs.size();
    described += n.descriptor.empty() ? 0 : 1;
  }
  out << name << ": toponav map, frame '" << map.frame << "'\n";
  out << "nodes " << map.nodes.size() << " (" << points << " scan points, " << described
      << " with an appearance descriptor), edges " << map.edges.size() << "\n";
  const report::Bounds nodes = Extent(map, false), scans = Extent(map, true);
  if (!nodes.empty()) {
    out << "extent (nodes) x [" << Fixed(nodes.min_x) << ", " << Fixed(nodes.max_x) << "] y ["
        << Fixed(nodes.min_y) << ", " << Fixed(nodes.max_y) << "] m; (scans) x ["
        << Fixed(scans.min_x) << ", " << Fixed(scans.max_x) << "] y [" << Fixed(scans.min_y) << ", "
        << Fixed(scans.max_y) << "] m\n";
  }
  double length_m = 0.0;
  for (const algorithms::TopoEdge& e : map.edges) length_m += e.cost_m;
  out << "edge length " << Fixed(length_m, 1) << " m\n";
  out << "places " << map.places.size() << " (place memory: " << map.memory.means.size()
      << " entries of " << map.memory.dims << " features)\n";
  for (size_t p = 0; p < map.places.size(); ++p) {
    const algorithms::TopoPlace& pl = map.places[p];
    out << "  place " << p << ": " << pl.nodes << " nodes, centroid (" << Fixed(pl.centroid_x_m)
        << ", " << Fixed(pl.centroid_y_m) << ") m, memory entry " << pl.memory << "\n";
  }
  out << "levels " << map.levels.size() << ":";
  for (size_t i = 0; i < map.levels.size(); ++i) {
    out << (i == 0 ? " " : ", ") << map.levels[i].size << " at " << Fixed(map.levels[i].height_m)
        << " m";
  }
  out << "\n";
  const algorithms::HierarchyCheck h =
      algorithms::CheckHierarchyRoutes(map, algorithms::LevelCriterion::kThird);
  if (h.ran) {
    out << "hierarchy routes (" << h.pairs << " node pairs, " << h.levels
        << " overlay levels): exact search max gap " << Fixed(100.0 * h.exact_gap_max, 3)
        << " %, optimistic place search mean gap " << Fixed(100.0 * h.optimistic_gap_mean, 2)
        << " %, max " << Fixed(100.0 * h.optimistic_gap_max, 2)
        << " %, within 1 %: " << h.optimistic_within_1pct << "\n";
  }
  if (map.has_world_origin) {
    out << "world origin (simulation) (" << Fixed(map.world_origin.x_m) << ", "
        << Fixed(map.world_origin.y_m) << ", " << Fixed(map.world_origin.yaw_rad, 3) << ")\n";
  }
  return out.str();
}

namespace {

// The rooms' outlines, light, with their names at their first vertex (thinned where crowded).
void DrawRooms(const std::vector<algorithms::RoomPolygon>& rooms, report::Canvas* c) {
  for (const algorithms::RoomPolygon& r : rooms) {
    const size_t n = r.vertices_m.size();
    for (size_t i = 0; i < n; ++i) {
      const auto& [x0, y0] = r.vertices_m[i];
      const auto& [x1, y1] = r.vertices_m[(i + 1) % n];
      c->Line(x0, y0, x1, y1, cv::Scalar(120, 190, 230), 1);
    }
    if (n == 0) continue;
    const cv::Point at = c->Px(r.vertices_m[0].first, r.vertices_m[0].second);
    if (c->ClaimLabel(at, 40)) {
      cv::putText(c->img(), r.name, at + cv::Point(3, 12), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                  cv::Scalar(60, 130, 190), 1, cv::LINE_AA);
    }
  }
}

}  // namespace

exec::Status RoomsInMapFrame(const TopoMap& map, const std::string& labels_path,
                             std::vector<algorithms::RoomPolygon>* rooms) {
  if (!map.has_world_origin) {
    return exec::Status::Error(labels_path +
                               ": the map has no world origin (not from a simulated run) to "
                               "place the labels' rooms on it");
  }
  if (exec::Status s = datasets::LoadFloorLabels(labels_path, rooms); !s.ok()) return s;
  for (algorithms::RoomPolygon& r : *rooms) {
    for (auto& [x, y] : r.vertices_m) {
      const Pose2d m = algorithms::Between(map.world_origin, {x, y, 0.0});
      x = m.x_m;
      y = m.y_m;
    }
  }
  return exec::Status::Ok();
}

exec::Status WriteMapPng(const TopoMap& map, const std::string& png,
                         const std::vector<algorithms::RoomPolygon>& rooms) {
  report::Bounds b = Extent(map, true);
  if (b.empty()) b.Grow(0.0, 0.0);
  report::Canvas c(b.min_x - 0.5, b.max_x + 0.5, b.min_y - 0.5, b.max_y + 0.5);
  c.Grid();
  DrawRooms(rooms, &c);
  cv::Mat& img = c.img();
  for (const algorithms::TopoNode& n : map.nodes) {
    const double co = std::cos(n.pose.yaw_rad), si = std::sin(n.pose.yaw_rad);
    for (size_t i = 0; i < n.xs.size(); ++i) {
      const cv::Point p =
          c.Px(n.pose.x_m + co * n.xs[i] - si * n.ys[i], n.pose.y_m + si * n.xs[i] + co * n.ys[i]);
      if (p.x >= 0 && p.y >= 0 && p.x < img.cols && p.y < img.rows) {
        img.at<cv::Vec3b>(p) = cv::Vec3b(150, 150, 150);
      }
    }
  }
  for (const algorithms::TopoEdge& e : map.edges) {
    const Pose2d &a = map.nodes[e.from].pose, &d = map.nodes[e.to].pose;
    c.Line(a.x_m, a.y_m, d.x_m, d.y_m, cv::Scalar(60, 60, 60), 1);
  }
  for (const algorithms::TopoNode& n : map.nodes) {
    const cv::Scalar colour = n.place < 0 ? cv::Scalar(0, 0, 0) : report::CategoryColour(n.place);
    cv::circle(img, c.Px(n.pose.x_m, n.pose.y_m), 5, colour, cv::FILLED, cv::LINE_AA);
  }
  for (size_t p = 0; p < map.places.size(); ++p) {
    const algorithms::TopoPlace& pl = map.places[p];
    const cv::Point at = c.Px(pl.centroid_x_m, pl.centroid_y_m);
    cv::drawMarker(img, at, report::CategoryColour(static_cast<int32_t>(p)), cv::MARKER_CROSS, 16,
                   2);
    if (!c.ClaimLabel(at)) continue;
    cv::putText(img, "P" + std::to_string(p), at + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  c.Axes();
  c.Title("toponav map (its own frame: odom at the mission's start): " +
          std::to_string(map.nodes.size()) + " nodes, " + std::to_string(map.edges.size()) +
          " edges, " + std::to_string(map.places.size()) + " places, " +
          std::to_string(map.levels.size()) + " levels");
  c.Legend(std::string("dots: nodes coloured by place; crosses: place centroids (P k); grey: the "
                       "nodes' scans") +
           (rooms.empty() ? "" : "; light orange: the labelled rooms"));
  std::string error;
  if (!report::SavePng(png, img, &error)) return exec::Status::Error(error);
  if (map.places.size() >= 2) {
    const algorithms::SlinkHierarchy h(static_cast<int32_t>(map.places.size()),
                                       algorithms::PlaceEdges(map),
                                       algorithms::LevelCriterion::kThird);
    std::string stem = png.substr(0, png.size() - 4);
    if (!report::WriteDendrogramPng(stem + "_dendrogram.png", h, &error)) {
      return exec::Status::Error(error);
    }
  }
  return exec::Status::Ok();
}

std::unique_ptr<algorithms::ScanGrid> MapScanGrid(const TopoMap& map, double cell_m,
                                                  double max_range_m) {
  report::Bounds b = Extent(map, true);
  if (b.empty()) b.Grow(0.0, 0.0);
  for (const algorithms::TopoNode& n : map.nodes) {  // open directions reach max_range_m
    b.Grow(n.pose.x_m - max_range_m, n.pose.y_m - max_range_m);
    b.Grow(n.pose.x_m + max_range_m, n.pose.y_m + max_range_m);
  }
  const double side_m = std::max(b.max_x - b.min_x, b.max_y - b.min_y) + 2.0 * cell_m;
  algorithms::BubbleParams bubble;
  bubble.max_range_m = max_range_m;
  auto grid = std::make_unique<algorithms::ScanGrid>(side_m, cell_m, 0.5 * (b.min_x + b.max_x),
                                                     0.5 * (b.min_y + b.max_y), bubble);
  for (const algorithms::TopoNode& n : map.nodes) grid->Integrate(n.pose, n.xs, n.ys);
  return grid;
}

exec::Status MapOccupancy(const TopoMap& map, double cell_m, double max_range_m,
                          OccupancyCells* out) {
  if (map.nodes.empty()) return exec::Status::Error("the map has no nodes");
  const std::unique_ptr<algorithms::ScanGrid> g = MapScanGrid(map, cell_m, max_range_m);
  const algorithms::ScanGrid& grid = *g;
  // Crop to the cells the scans reached.
  const int w = grid.width();
  int x0 = w, x1 = -1, y0 = w, y1 = -1;
  for (int cy = 0; cy < w; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      if (grid.state(cx, cy) == algorithms::CellState::kUnknown) continue;
      x0 = std::min(x0, cx);
      x1 = std::max(x1, cx);
      y0 = std::min(y0, cy);
      y1 = std::max(y1, cy);
    }
  }
  if (x1 < 0) return exec::Status::Error("the map's scans reach no cell");
  out->width = x1 - x0 + 1;
  out->height = y1 - y0 + 1;
  out->cell_m = cell_m;
  out->origin_x_m = grid.CentreX(x0) - 0.5 * cell_m;
  out->origin_y_m = grid.CentreY(y0) - 0.5 * cell_m;
  out->cells.clear();
  out->cells.reserve(static_cast<size_t>(out->width) * static_cast<size_t>(out->height));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const algorithms::CellState s = grid.state(cx, cy);
      out->cells.push_back(s == algorithms::CellState::kOccupied ? 100
                           : s == algorithms::CellState::kFree   ? 0
                                                                 : -1);
    }
  }
  return exec::Status::Ok();
}

exec::Status ExportPgm(const TopoMap& map, const std::string& stem, double cell_m,
                       double max_range_m) {
  OccupancyCells grid;
  if (exec::Status s = MapOccupancy(map, cell_m, max_range_m, &grid); !s.ok()) {
    return exec::Status::Error(stem + ": " + s.message() + " to export");
  }
  const std::string pgm = stem + ".pgm", yaml = stem + ".yaml";
  std::ostringstream out;
  out << "P5\n# toponav map export\n" << grid.width << " " << grid.height << "\n255\n";
  for (int row = grid.height - 1; row >= 0; --row) {  // the image's first row is the map's top
    for (int col = 0; col < grid.width; ++col) {
      const int8_t c = grid.cells[static_cast<size_t>(row) * static_cast<size_t>(grid.width) +
                                  static_cast<size_t>(col)];
      out.put(static_cast<char>(c == 100 ? 0 : c == 0 ? 254 : 205));
    }
  }
  if (exec::Status s = exec::WriteFileAtomically(pgm, out.str(), "grid image"); !s.ok()) return s;
  std::ostringstream y;
  y << "image: " << std::filesystem::path(pgm).filename().string() << "\nresolution: " << cell_m
    << "\norigin: [" << grid.origin_x_m << ", " << grid.origin_y_m
    << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n";
  return exec::WriteFileAtomically(yaml, y.str(), "grid YAML");
}

}  // namespace toponav::app::mapfile
