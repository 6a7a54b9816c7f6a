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
#include "algorithms/places/place_learner.h"
#include "algorithms/places/place_memory.h"
#include "exec/app/datasets/floor_labels.h"
#include "exec/app/report/canvas.h"
#include "exec/app/report/place_scores.h"
#include "exec/app/report/sample_stats.h"
#include "exec/app/session/session.h"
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

cv::Scalar PlaceColour(int32_t id) {
  return id < 0 ? cv::Scalar(160, 160, 160) : report::CategoryColour(id);
}

void DrawTour(const std::string& path, const algorithms::OccupancyGrid& world,
              const algorithms::RoomMap& map, const std::vector<datasets::TopoNode>& nodes,
              const std::vector<int32_t>& node_place, const std::vector<int>& true_starts,
              const std::vector<report::PlaceRecord>& places) {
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
  for (const report::PlaceRecord& p : places) {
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

// --explore: the exploration's own stream (summary.json's exploration.online_places).
int BenchPlacesExplore(const BenchPlacesArgs& args, nlohmann::json* out) {
  SimArgs sim;
  sim.config = args.config;
  sim.world_path = args.world;
  sim.labels_path = args.labels;
  sim.mission = "explore";
  sim.has_start = args.has_start;
  sim.start = {args.start[0], args.start[1], args.start[2]};
  sim.out_dir = args.out_dir;
  sim.quiet = true;
  const SessionResult r = RunSim(sim);
  if (r.exit_code == 2) return 2;
  const nlohmann::json& e = r.exploration;
  if (e.is_null() || !e.contains("online_places") ||
      !e["online_places"].contains("against_rooms")) {
    spdlog::error(
        "bench places --explore: {}: no places were learned online (the camera and "
        "places.online are needed)",
        args.world);
    return 1;
  }
  const nlohmann::json& o = e["online_places"];
  nlohmann::json& j = *out;
  j["world"] = args.world;
  j["explore"] = true;
  j["nodes"] = e["nodes"];
  j["coverage"] = e["coverage"];
  j.update(o["against_rooms"]);
  for (const char* key : {"learned", "detect_us_p99", "add_place_us_p50", "add_place_us_p99",
                          "rebuild_us_p50", "rebuild_us_p99", "added_in_place", "rebuilds"}) {
    j[key] = o[key];
  }
  return 0;
}

namespace {

// The world, its room labels (checked against each other) and the node sequence; 0, or 2 with
// the reason logged.
int LoadSequence(const BenchPlacesArgs& args, hal::sim::World* world,
                 std::vector<algorithms::RoomPolygon>* rooms,
                 std::vector<datasets::TopoNode>* nodes) {
  if (exec::Status s = hal::sim::LoadWorld(args.world, 0.1, world); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  if (exec::Status s = datasets::LoadFloorLabels(args.labels, rooms); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  const algorithms::RoomMap map(*rooms);
  if (exec::Status s = datasets::CheckRoomOverlaps(args.labels, map); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  if (exec::Status s = datasets::CheckLabelsCoverWorld(args.labels, map, world->grid, args.world);
      !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  if (exec::Status s = datasets::LoadColdTopomap(args.topomap, *rooms, nodes); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  return 0;
}

// --frames-csv with its header; null (logged) when it cannot be written.
std::FILE* OpenFramesCsv(const std::string& path) {
  std::FILE* csv = std::fopen(path.c_str(), "w");
  if (csv == nullptr) {
    spdlog::error("{}: cannot write", path);
    return nullptr;
  }
  std::fprintf(csv,
               "node,id,x_m,y_m,room,camera_step,laser_step,grey_mean,grey_variance,"
               "connectivity\n");
  return csv;
}

// One row of --frames-csv: the feature distance to the previous node, camera and laser parts
// apart, the panorama's grey mean and variance, the connectivity (for tuning).
void WriteFrameRow(std::FILE* csv, size_t k, const datasets::TopoNode& n, const char* room,
                   const hal::Panorama& pano, std::span<const float> features, double connectivity,
                   std::vector<float>* previous) {
  double dc = 0.0, dl = 0.0;
  for (size_t i = 0; i < features.size(); ++i) {
    const double d = static_cast<double>(features[i]) - (*previous)[i];
    (i + algorithms::kLaserQuantiles < features.size() ? dc : dl) += d * d;
  }
  double sum = 0.0, sum2 = 0.0;
  for (uint8_t g : pano.gray) {
    sum += g;
    sum2 += static_cast<double>(g) * g;
  }
  const double count = static_cast<double>(pano.gray.size());
  std::fprintf(csv, "%zu,%d,%.3f,%.3f,%s,%.4f,%.4f,%.2f,%.2f,%.3f\n", k, n.id, n.x_m, n.y_m, room,
               std::sqrt(dc), std::sqrt(dl), sum / count,
               sum2 / count - (sum / count) * (sum / count), connectivity);
  std::copy(features.begin(), features.end(), previous->begin());
}

// The labelled room of each node of the sequence (-1: none).
std::vector<int32_t> NodeRooms(const algorithms::RoomMap& map,
                               const std::vector<datasets::TopoNode>& nodes) {
  std::vector<std::pair<double, double>> node_xy;
  std::vector<std::string> node_rooms;
  for (const datasets::TopoNode& n : nodes) {
    node_xy.push_back({n.x_m, n.y_m});
    node_rooms.push_back(n.room);
  }
  return report::TrueRooms(map, node_xy, node_rooms);
}

// Node k's heading: towards the next node (the robot drove there), the last keeps the previous.
double NodeHeading(const std::vector<datasets::TopoNode>& nodes, size_t k) {
  if (k + 1 < nodes.size()) {
    return std::atan2(nodes[k + 1].y_m - nodes[k].y_m, nodes[k + 1].x_m - nodes[k].x_m);
  }
  if (k > 0) return std::atan2(nodes[k].y_m - nodes[k - 1].y_m, nodes[k].x_m - nodes[k - 1].x_m);
  return 0.0;
}

// The learned places scored against the rooms (place_scores.h), and the tour's picture.
void ScoreSequence(const BenchPlacesArgs& args, const hal::sim::World& world,
                   const algorithms::RoomMap& map, const std::vector<datasets::TopoNode>& nodes,
                   const std::vector<int32_t>& truth,
                   const std::vector<algorithms::LearnedPlace>& learned, nlohmann::json* out) {
  const std::vector<report::PlaceRecord> places = report::RecordPlaces(truth, learned);
  const std::vector<int> true_starts = report::TrueStarts(truth);
  std::vector<int32_t> node_place(nodes.size(), -1);
  for (size_t i = 0; i < places.size(); ++i)
    for (uint32_t k = places[i].first; k <= places[i].last; ++k)
      node_place[k] = static_cast<int32_t>(i);
  nlohmann::json& j = *out;
  j["world"] = args.world;
  j["topomap"] = args.topomap;
  j["nodes"] = nodes.size();
  j.update(report::PlaceScoresJson(truth, places));
  if (!args.png.empty())
    DrawTour(args.png, world.grid, map, nodes, node_place, true_starts, places);
}

}  // namespace

int BenchPlaces(const BenchPlacesArgs& args, nlohmann::json* out) {
  if (args.explore) return BenchPlacesExplore(args, out);
  hal::sim::World world;
  std::vector<algorithms::RoomPolygon> rooms;
  std::vector<datasets::TopoNode> nodes;
  if (const int code = LoadSequence(args, &world, &rooms, &nodes); code != 0) return code;
  const algorithms::RoomMap map(rooms);
  const PlacesParams params = PlacesParamsFrom(args.config);
  const algorithms::PlaceFeatureParams& fp = params.detect_features;
  const int dims = params.detector.dims;
  algorithms::PlaceLearner learner(params);

  hal::sim::SimCamera camera(hal::sim::SimCameraParams{}, args.seed);
  camera.SetRoomPaint(&map, args.seed);
  algorithms::DfcComputer dfc_computer(hal::Panorama::kWidth, hal::Panorama::kHeight);
  hal::Panorama pano;
  algorithms::Dfc dfc;
  constexpr int kBins = 360;
  std::vector<float> depths(kBins);
  std::vector<float> previous(static_cast<size_t>(dims), 0.0f);
  std::FILE* csv = nullptr;
  if (!args.frames_csv.empty() && (csv = OpenFramesCsv(args.frames_csv)) == nullptr) return 2;
  const std::vector<int32_t> truth = NodeRooms(map, nodes);
  if (std::none_of(truth.begin(), truth.end(), [](int32_t r) { return r >= 0; })) {
    spdlog::error("{}: none of its {} nodes is in a room of {}: a sequence of another floor?",
                  args.topomap, nodes.size(), args.labels);
    return 2;
  }

  Series detect_us, add_us;
  std::vector<algorithms::LearnedPlace> learned;
  auto on_place = [&] {
    const Clock::time_point t0 = Clock::now();
    learned.push_back(learner.TakeDetected());
    add_us.Add(MicrosSince(t0));
  };
  for (size_t k = 0; k < nodes.size(); ++k) {
    const datasets::TopoNode& n = nodes[k];
    const double yaw = NodeHeading(nodes, k);
    camera.Render(world.grid, n.x_m, n.y_m, yaw, &pano);
    dfc_computer.Compute(pano.gray, hal::Panorama::kWidth, hal::Panorama::kHeight, &dfc);
    const algorithms::AppearanceDescriptor descriptor = algorithms::Describe(dfc);
    for (int i = 0; i < kBins; ++i) {
      depths[static_cast<size_t>(i)] = static_cast<float>(
          world.grid.CastRay(n.x_m, n.y_m, yaw + 2.0 * M_PI * i / kBins, fp.max_range_m));
    }
    // Bin i looks along yaw + 2 pi i / kBins (bin0_rad 0).
    const algorithms::FramePose pose{{n.x_m, n.y_m, yaw}, 0.0};
    const Clock::time_point t0 = Clock::now();
    const bool ended = learner.Detect(descriptor, depths, pose, static_cast<uint32_t>(k));
    detect_us.Add(MicrosSince(t0));
    const std::span<const float> features = learner.features();
    if (csv) {
      const int32_t room = truth[k];
      WriteFrameRow(csv, k, n,
                    room >= 0 ? map.rooms()[static_cast<size_t>(room)].name.c_str() : "none", pano,
                    features, learner.connectivity(), &previous);
    }
    if (ended) on_place();
  }
  // The end of the stream: the frame held back for its boundary test, then the open place.
  for (;;) {
    const Clock::time_point t0 = Clock::now();
    algorithms::LearnedPlace place;
    if (!learner.Flush(&place)) break;
    learned.push_back(place);
    add_us.Add(MicrosSince(t0));
  }
  if (csv) std::fclose(csv);

  ScoreSequence(args, world, map, nodes, truth, learned, out);
  nlohmann::json& j = *out;
  j["learned"] = learner.memory().size();
  j["uninformative"] = learner.detector().uninformative();
  j["unassigned"] = learner.detector().unassigned();
  j["detect_us_p99"] = detect_us.Q(0.99);
  j["add_place_us_p50"] = add_us.Q(0.5);
  j["add_place_us_p99"] = add_us.Q(0.99);
  return 0;
}

}  // namespace toponav::app::bench
