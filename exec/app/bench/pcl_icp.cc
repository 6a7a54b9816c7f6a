#include "exec/app/bench/pcl_icp.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <cmath>

namespace toponav::app::bench {

IcpResult PclIcp(std::span<const double> ref_x, std::span<const double> ref_y,
                 std::span<const double> cur_x, std::span<const double> cur_y,
                 const algorithms::Pose2d& guess, const IcpOptions& options) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr target(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr source(new pcl::PointCloud<pcl::PointXYZ>);
  for (size_t i = 0; i < ref_x.size(); ++i) {
    target->push_back(pcl::PointXYZ(static_cast<float>(ref_x[i]), static_cast<float>(ref_y[i]), 0));
  }
  for (size_t i = 0; i < cur_x.size(); ++i) {
    source->push_back(pcl::PointXYZ(static_cast<float>(cur_x[i]), static_cast<float>(cur_y[i]), 0));
  }
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource(source);
  icp.setInputTarget(target);
  icp.setMaxCorrespondenceDistance(options.max_correspondence_m);
  icp.setMaximumIterations(options.max_iterations);
  icp.setTransformationEpsilon(options.transformation_epsilon);
  icp.setEuclideanFitnessEpsilon(options.fitness_epsilon);
  Eigen::Matrix4f init = Eigen::Matrix4f::Identity();
  const float c = static_cast<float>(std::cos(guess.yaw_rad));
  const float s = static_cast<float>(std::sin(guess.yaw_rad));
  init(0, 0) = c;
  init(0, 1) = -s;
  init(1, 0) = s;
  init(1, 1) = c;
  init(0, 3) = static_cast<float>(guess.x_m);
  init(1, 3) = static_cast<float>(guess.y_m);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  IcpResult out;
  try {
    icp.align(aligned, init);
  } catch (const std::exception&) {
    out.pose = guess;
    return out;
  }
  const Eigen::Matrix4f t = icp.getFinalTransformation();
  out.pose = {t(0, 3), t(1, 3), std::atan2(t(1, 0), t(0, 0))};
  out.converged = icp.hasConverged();
  out.fitness = icp.getFitnessScore();
  return out;
}

}  // namespace toponav::app::bench
