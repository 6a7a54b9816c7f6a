#include "exec/app/bench/reference_survey.h"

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

}  // namespace toponav::app
