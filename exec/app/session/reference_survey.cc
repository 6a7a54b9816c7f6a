#include "exec/app/session/reference_survey.h"

#include <cmath>
#include <memory>

#include "hal/sim/sim_camera.h"

namespace toponav::app {

void SimulatedScan(const algorithms::OccupancyGrid& world, const algorithms::Pose2d& pose,
                   exec::Rng* rng, std::vector<double>* xs, std::vector<double>* ys) {
  for (int i = 0; i < 720; ++i) {
    const double a = i * M_PI / 360.0;
    const double r = world.CastRay(pose.x_m, pose.y_m, pose.yaw_rad + a, 5.6);
    if (r >= 5.6) continue;
    const double noisy = r + rng->Normal(0.0, 0.005);
    xs->push_back(noisy * std::cos(a));
    ys->push_back(noisy * std::sin(a));
  }
}

algorithms::ReferenceMap SurveyReferenceMap(const algorithms::OccupancyGrid& world,
                                            const hal::sim::Scenario& scenario, double spacing_m,
                                            double robot_radius_m, uint64_t seed) {
  algorithms::ReferenceMap map;
  exec::Rng rng(seed);
  hal::sim::SimCamera camera(hal::sim::SimCameraParams{}, seed);
  algorithms::DfcComputer dfc(hal::Panorama::kWidth, hal::Panorama::kHeight);
  auto pano = std::make_unique<hal::Panorama>();
  algorithms::Pose2d from = scenario.start;
  for (const algorithms::Pose2d& g : scenario.goals) {
    const double len = std::hypot(g.x_m - from.x_m, g.y_m - from.y_m);
    const double yaw = std::atan2(g.y_m - from.y_m, g.x_m - from.x_m);
    for (double s = 0.0; s < len; s += spacing_m) {
      const algorithms::Pose2d p{from.x_m + s * std::cos(yaw), from.y_m + s * std::sin(yaw), yaw};
      if (world.DiskOverlaps(p.x_m, p.y_m, robot_radius_m)) continue;
      algorithms::ReferenceNode node;
      node.pose = p;
      SimulatedScan(world, p, &rng, &node.xs, &node.ys);
      camera.Render(world, p.x_m, p.y_m, p.yaw_rad, pano.get());
      dfc.Compute(pano->gray, hal::Panorama::kWidth, hal::Panorama::kHeight, &node.dfc);
      node.descriptor = algorithms::Describe(node.dfc);
      map.push_back(std::move(node));
    }
    from = g;
  }
  return map;
}

nlohmann::json ReferenceMapJson(const algorithms::ReferenceMap& map) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const algorithms::ReferenceNode& n : map) {
    nlohmann::json dfc = nlohmann::json::array();
    for (const auto& row : n.dfc.coeff)
      for (const auto& k : row)
        for (double v : k) dfc.push_back(v);
    nodes.push_back({{"pose", {n.pose.x_m, n.pose.y_m, n.pose.yaw_rad}},
                     {"xs", n.xs},
                     {"ys", n.ys},
                     {"dfc", dfc}});
  }
  return nodes;
}

exec::Status ReferenceMapFromJson(const nlohmann::json& j, algorithms::ReferenceMap* map) {
  if (!j.is_array()) return exec::Status::Error("reference_map: not an array");
  constexpr size_t kDfcValues = algorithms::kDfcPan * algorithms::kDfcTilt * 4;
  for (size_t i = 0; i < j.size(); ++i) {
    const nlohmann::json& e = j[i];
    const std::string where = "reference_map[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("pose") || !e["pose"].is_array() || e["pose"].size() != 3 ||
        !e.contains("xs") || !e.contains("ys") || !e.contains("dfc") || !e["xs"].is_array() ||
        !e["ys"].is_array() || !e["dfc"].is_array() || e["xs"].size() != e["ys"].size() ||
        e["dfc"].size() != kDfcValues) {
      return exec::Status::Error(where + ": needs pose [x, y, yaw], xs, ys and " +
                                 std::to_string(kDfcValues) + " dfc values");
    }
    algorithms::ReferenceNode n;
    try {
      n.pose = {e["pose"][0].get<double>(), e["pose"][1].get<double>(), e["pose"][2].get<double>()};
      n.xs = e["xs"].get<std::vector<double>>();
      n.ys = e["ys"].get<std::vector<double>>();
      size_t k = 0;
      for (auto& row : n.dfc.coeff)
        for (auto& c : row)
          for (double& v : c) v = e["dfc"][k++].get<double>();
    } catch (const nlohmann::json::exception&) {
      return exec::Status::Error(where + ": a value is not a number");
    }
    n.descriptor = algorithms::Describe(n.dfc);
    map->push_back(std::move(n));
  }
  return exec::Status::Ok();
}

}  // namespace toponav::app
