#include "exec/app/bench/bench_places.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "algorithms/geometry/room_map.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/places/place_detector.h"
#include "algorithms/places/place_features.h"
#include "algorithms/places/place_memory.h"
#include "exec/app/datasets/floor_labels.h"
#include "exec/app/report/canvas.h"
#include "exec/app/report/sample_stats.h"
#include "exec/app/stack/task_params.h"
#include "hal/sim/sim_camera.h"
#include "hal/sim/world_loader.h"

namespace toponav::app::bench {
namespace {

using algorithms::DetectedPlace;
using Clock = std::chrono::steady_clock;

double MicrosSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// The true room of each node (indices into map.rooms(), -1 for none): the polygon holding it,
// else rooms.dat's name, else the previous node's; doorways merged into the next room entered.
std::vector<int32_t> TrueRooms(const algorithms::RoomMap& map,
                               const std::vector<datasets::TopoNode>& nodes) {
  std::map<std::string, int32_t> index;
  for (size_t r = 0; r < map.rooms().size(); ++r)
    index[map.rooms()[r].name] = static_cast<int32_t>(r);
  std::vector<int32_t> truth(nodes.size(), -1);
  for (size_t k = 0; k < nodes.size(); ++k) {
    int32_t r = map.RoomAt(nodes[k].x_m, nodes[k].y_m);
    if (r < 0 && index.count(nodes[k].room)) r = index[nodes[k].room];
    if (r < 0 && k > 0) r = truth[k - 1];
    truth[k] = r;
  }
  auto doorway = [&](int32_t r) {
    return r >= 0 && datasets::IsDoorway(map.rooms()[static_cast<size_t>(r)].name);
  };
  int32_t next = -1;
  for (size_t k = nodes.size(); k-- > 0;) {
    if (doorway(truth[k])) {
      if (next >= 0) truth[k] = next;
    } else {
      next = truth[k];
    }
  }
  // A doorway at the end of the tour joins the room before it.
  for (size_t k = 1; k < nodes.size(); ++k)
    if (doorway(truth[k]) && !doorway(truth[k - 1])) truth[k] = truth[k - 1];
  return truth;
}

// Boundary F1: detected place starts against true room changes, one to one within +-1 node.
double BoundaryF1(const std::vector<int>& truth, const std::vector<int>& detected, double* p,
                  double* r) {
  std::vector<bool> used(truth.size(), false);
  int matched = 0;
  for (int d : detected) {
    for (size_t i = 0; i < truth.size(); ++i) {
      if (!used[i] && std::abs(truth[i] - d) <= 1) {
        used[i] = true;
        ++matched;
        break;
      }
    }
  }
  *p = detected.empty() ? (truth.empty() ? 1.0 : 0.0)
                        : static_cast<double>(matched) / static_cast<double>(detected.size());
  *r = truth.empty() ? 1.0 : static_cast<double>(matched) / static_cast<double>(truth.size());
  return *p + *r > 0.0 ? 2.0 * *p * *r / (*p + *r) : 0.0;
}

cv::Scalar PlaceColour(int32_t id) {
  return id < 0 ? cv::Scalar(160, 160, 160) : report::CategoryColour(id);
}

struct PlaceRecord {
  uint32_t first, last;
  int32_t room;       // majority true room
  int32_t memory_id;  // the place memory's id (recognized or learned)
  bool revisit, recognized, correct;
};

void DrawTour(const std::string& path, const algorithms::OccupancyGrid& world,
              const algorithms::RoomMap& map, const std::vector<datasets::TopoNode>& nodes,
              const std::vector<int32_t>& node_place, const std::vector<int>& true_starts,
              const std::vector<PlaceRecord>& places) {
  report::Bounds b;
  for (const auto& n : nodes) b.Grow(n.x_m, n.y_m);
  report::Canvas c(b.min_x - 2.0, b.max_x + 2.0, b.min_y - 2.0, b.max_y + 2.0);
  cv::Mat& img = c.img();
  report::DrawWalls(world, {b.min_x - 2.0, b.max_x + 2.0, b.min_y - 2.0, b.max_y + 2.0}, &c);
  c.Grid();
  for (const auto& room : map.rooms()) {
    const auto& v = room.vertices_m;
    for (size_t i = 0; i < v.size(); ++i) {
      const auto& a = v[i];
      const auto& e = v[(i + 1) % v.size()];
      c.Line(a.first, a.second, e.first, e.second, {200, 170, 120}, 1);
    }
  }
  for (size_t k = 1; k < nodes.size(); ++k)
    c.Line(nodes[k - 1].x_m, nodes[k - 1].y_m, nodes[k].x_m, nodes[k].y_m, {190, 190, 190}, 1);
  for (size_t k = 0; k < nodes.size(); ++k) {
    const int32_t pl = node_place[k];
    const int32_t id = pl >= 0 ? places[static_cast<size_t>(pl)].memory_id : -1;
    cv::circle(img, c.Px(nodes[k].x_m, nodes[k].y_m), 4, PlaceColour(id), cv::FILLED, cv::LINE_AA);
  }
  for (int k : true_starts) {
    const auto& n = nodes[static_cast<size_t>(k)];
    cv::circle(img, c.Px(n.x_m, n.y_m), 8, {0, 0, 220}, 1, cv::LINE_AA);
  }
  for (const PlaceRecord& p : places) {
    const auto& n = nodes[p.first];
    cv::drawMarker(img, c.Px(n.x_m, n.y_m), {0, 0, 0}, cv::MARKER_TILTED_CROSS, 12, 2);
  }
  c.Axes();
  c.Title("places: colour = memory id, x = detected start, red ring = room change");
  c.Legend(
      "grey dots: no place (uninformative or below plenitude); walls dark; room outlines light "
      "blue");
  std::string error;
  if (!report::SavePng(path, img, &error)) spdlog::warn("{}", error);
}

}  // namespace

int BenchPlaces(const BenchPlacesArgs& args, nlohmann::json* out) {
  hal::sim::World world;
  if (exec::Status s = hal::sim::LoadWorld(args.world, 0.1, &world); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  std::vector<algorithms::RoomPolygon> rooms;
  if (exec::Status s = datasets::LoadFloorLabels(args.labels, &rooms); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  const algorithms::RoomMap map(rooms);
  if (exec::Status s = datasets::CheckRoomOverlaps(args.labels, map); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  std::vector<datasets::TopoNode> nodes;
  if (exec::Status s = datasets::LoadColdTopomap(args.topomap, rooms, &nodes); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  const PlacesParams params = PlacesParamsFrom(args.config);
  const algorithms::PlaceFeatureParams& fp = params.detect_features;
  const algorithms::PlaceFeatureParams& fm = params.memory_features;
  const int dims = params.detector.dims, memory_dims = params.memory.dims;
  algorithms::PlaceDetector detector(params.detector);
  algorithms::PlaceMemory memory(params.memory);

  hal::sim::SimCamera camera(hal::sim::SimCameraParams{}, args.seed);
  camera.SetRoomPaint(&map, args.seed);
  algorithms::DfcComputer dfc_computer(hal::Panorama::kWidth, hal::Panorama::kHeight);
  hal::Panorama pano;
  algorithms::Dfc dfc;
  constexpr int kBins = 360;
  std::vector<float> depths(kBins), scratch(kBins), features(static_cast<size_t>(dims));
  std::vector<float> previous(static_cast<size_t>(dims), 0.0f);
  std::FILE* csv = args.frames_csv.empty() ? nullptr : std::fopen(args.frames_csv.c_str(), "w");
  if (!args.frames_csv.empty() && csv == nullptr) {
    spdlog::error("{}: cannot write", args.frames_csv);
    return 2;
  }
  if (csv)
    std::fprintf(csv, "node,id,x_m,y_m,room,camera_step,laser_step,grey_mean,grey_variance\n");
  const std::vector<int32_t> truth = TrueRooms(map, nodes);

  Series detect_us, add_us;
  DetectedPlace detected;
  detected.mean.reserve(static_cast<size_t>(dims));
  std::vector<PlaceRecord> places;
  std::vector<int32_t> memory_room;  // the room each memory place was learned in
  std::set<int32_t> rooms_seen;      // majority rooms of earlier detected places
  std::vector<float> memory_features(static_cast<size_t>(memory_dims));
  detected.payload_mean.reserve(static_cast<size_t>(memory_dims));
  auto on_place = [&](const DetectedPlace& d) {
    const std::span<const float> place_mean = d.payload_mean;
    std::map<int32_t, int> votes;
    for (uint32_t k = d.first; k <= d.last; ++k) ++votes[truth[k]];
    int32_t room = -1;
    int best = -1;
    for (const auto& [r, v] : votes)
      if (v > best) best = v, room = r;
    PlaceRecord rec{d.first, d.last, room, -1, rooms_seen.count(room) > 0, false, false};
    const Clock::time_point t0 = Clock::now();
    const algorithms::Recognition r = memory.Recognize(place_mean);
    if (r.place >= 0) {
      memory.Update(r.place, place_mean, d.frames);
      rec.memory_id = r.place;
      rec.recognized = true;
      rec.correct = memory_room[static_cast<size_t>(r.place)] == room;
    } else {
      rec.memory_id = memory.Learn(place_mean, d.frames);
      if (rec.memory_id >= 0) memory_room.push_back(room);
    }
    add_us.Add(MicrosSince(t0));
    rooms_seen.insert(room);
    places.push_back(rec);
  };
  for (size_t k = 0; k < nodes.size(); ++k) {
    const datasets::TopoNode& n = nodes[k];
    // The heading: towards the next node (the robot drove there), the last keeps the previous.
    double yaw = 0.0;
    if (k + 1 < nodes.size()) {
      yaw = std::atan2(nodes[k + 1].y_m - n.y_m, nodes[k + 1].x_m - n.x_m);
    } else if (k > 0) {
      yaw = std::atan2(n.y_m - nodes[k - 1].y_m, n.x_m - nodes[k - 1].x_m);
    }
    camera.Render(world.grid, n.x_m, n.y_m, yaw, &pano);
    double sum = 0.0, sum2 = 0.0;
    for (uint8_t g : pano.gray) {
      sum += g;
      sum2 += static_cast<double>(g) * g;
    }
    const double count = static_cast<double>(pano.gray.size());
    dfc_computer.Compute(pano.gray, hal::Panorama::kWidth, hal::Panorama::kHeight, &dfc);
    const algorithms::AppearanceDescriptor descriptor = algorithms::Describe(dfc);
    for (int i = 0; i < kBins; ++i) {
      depths[static_cast<size_t>(i)] = static_cast<float>(
          world.grid.CastRay(n.x_m, n.y_m, yaw + 2.0 * M_PI * i / kBins, fp.max_range_m));
    }
    const Clock::time_point t0 = Clock::now();
    algorithms::PlaceFeatures(fp, descriptor, depths, scratch, features);
    algorithms::PlaceFeatures(fm, descriptor, depths, scratch, memory_features);
    algorithms::PlaceFrame frame{features, memory_features, sum / count,
                                 sum2 / count - (sum / count) * (sum / count),
                                 static_cast<uint32_t>(k)};
    const bool ended = detector.Add(frame, &detected);
    detect_us.Add(MicrosSince(t0));
    if (csv) {
      // The feature distance to the previous node, camera and laser parts apart (for tuning).
      double dc = 0.0, dl = 0.0;
      for (size_t i = 0; i < features.size(); ++i) {
        const double d = static_cast<double>(features[i]) - previous[i];
        (i + algorithms::kLaserQuantiles < features.size() ? dc : dl) += d * d;
      }
      const int32_t room = truth[k];
      std::fprintf(csv, "%zu,%d,%.3f,%.3f,%s,%.4f,%.4f,%.2f,%.2f\n", k, n.id, n.x_m, n.y_m,
                   room >= 0 ? map.rooms()[static_cast<size_t>(room)].name.c_str() : "none",
                   std::sqrt(dc), std::sqrt(dl), frame.grey_mean, frame.grey_variance);
      std::copy(features.begin(), features.end(), previous.begin());
    }
    if (ended) on_place(detected);
  }
  if (detector.Flush(&detected)) on_place(detected);
  if (csv) std::fclose(csv);

  // Scores.
  std::vector<int> true_starts, detected_starts;
  for (size_t k = 1; k < truth.size(); ++k)
    if (truth[k] != truth[k - 1]) true_starts.push_back(static_cast<int>(k));
  for (const PlaceRecord& p : places)
    if (p.first > 0) detected_starts.push_back(static_cast<int>(p.first));
  double bp = 0.0, br = 0.0;
  const double f1 = BoundaryF1(true_starts, detected_starts, &bp, &br);
  // Segments: maximal runs of one true room.
  std::vector<std::pair<int, int>> segments;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (k == 0 || truth[k] != truth[k - 1])
      segments.push_back({static_cast<int>(k), static_cast<int>(k)});
    segments.back().second = static_cast<int>(k);
  }
  auto overlaps = [](int a0, int a1, int b0, int b1) { return a0 <= b1 && b0 <= a1; };
  double over = 0.0, under = 0.0;
  for (const auto& [s0, s1] : segments) {
    int c = 0;
    for (const PlaceRecord& p : places)
      c += overlaps(s0, s1, static_cast<int>(p.first), static_cast<int>(p.last));
    over += std::max(0, c - 1);
  }
  for (const PlaceRecord& p : places) {
    int c = 0;
    for (const auto& [s0, s1] : segments)
      c += overlaps(s0, s1, static_cast<int>(p.first), static_cast<int>(p.last));
    under += std::max(0, c - 1);
  }
  int revisits = 0, recognized = 0, correct = 0, correct_on_revisit = 0;
  for (const PlaceRecord& p : places) {
    revisits += p.revisit;
    recognized += p.recognized;
    correct += p.correct;
    correct_on_revisit += p.correct && p.revisit;
  }
  std::vector<int32_t> node_place(nodes.size(), -1);
  for (size_t i = 0; i < places.size(); ++i)
    for (uint32_t k = places[i].first; k <= places[i].last; ++k)
      node_place[k] = static_cast<int32_t>(i);
  std::set<int32_t> visited(truth.begin(), truth.end());
  visited.erase(-1);
  nlohmann::json& j = *out;
  j["world"] = args.world;
  j["topomap"] = args.topomap;
  j["nodes"] = nodes.size();
  j["rooms_visited"] = visited.size();
  j["room_visits"] = segments.size();
  j["places_detected"] = places.size();
  j["boundary_f1"] = f1;
  j["boundary_precision"] = bp;
  j["boundary_recall"] = br;
  j["over_segmentation"] = segments.empty() ? 0.0 : over / static_cast<double>(segments.size());
  j["under_segmentation"] = places.empty() ? 0.0 : under / static_cast<double>(places.size());
  j["revisits"] = revisits;
  j["recognized"] = recognized;
  j["recognition_precision"] = recognized > 0
                                   ? nlohmann::json(static_cast<double>(correct) / recognized)
                                   : nlohmann::json(nullptr);
  j["recognition_recall"] = revisits > 0
                                ? nlohmann::json(static_cast<double>(correct_on_revisit) / revisits)
                                : nlohmann::json(nullptr);
  j["learned"] = memory.size();
  j["uninformative"] = detector.uninformative();
  j["unassigned"] = detector.unassigned();
  j["detect_us_p99"] = detect_us.Q(0.99);
  j["add_place_us_p50"] = add_us.Q(0.5);
  j["add_place_us_p99"] = add_us.Q(0.99);
  if (!args.png.empty())
    DrawTour(args.png, world.grid, map, nodes, node_place, true_starts, places);
  return 0;
}

}  // namespace toponav::app::bench
