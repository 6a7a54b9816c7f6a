// The pose graph (pose_graph.h) and the explored map's loop closure (explored_map.h).
#include "algorithms/exploration/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/exploration/explored_map.h"

namespace toponav::algorithms {
namespace {

// Four nodes on a 4 m square; each odometry edge turns 90 degrees and drifts.
std::vector<Pose2d> Truth() {
  return {{0, 0, 0}, {4, 0, M_PI / 2}, {4, 4, M_PI}, {0, 4, -M_PI / 2}};
}

double MeanError(const std::vector<Pose2d>& poses, const std::vector<Pose2d>& truth) {
  double sum = 0.0;
  for (size_t i = 0; i < poses.size(); ++i) {
    sum += std::hypot(poses[i].x_m - truth[i].x_m, poses[i].y_m - truth[i].y_m);
  }
  return sum / static_cast<double>(poses.size());
}

TEST(PoseGraphTest, ALoopClosurePullsTheDriftedChainBack) {
  const std::vector<Pose2d> truth = Truth();
  std::vector<PoseConstraint> constraints;
  std::vector<Pose2d> poses = {truth[0]};
  const Pose2d drift{0.1, 0.05, 0.04};  // every edge's odometry error
  for (size_t i = 1; i < truth.size(); ++i) {
    const Pose2d measured = Compose(Between(truth[i - 1], truth[i]), drift);
    constraints.push_back({static_cast<uint32_t>(i - 1), static_cast<uint32_t>(i), measured,
                           SqrtInformation(0.2, 0.05), false});
    poses.push_back(Compose(poses.back(), measured));
  }
  const double before_m = MeanError(poses, truth);
  // The last node's scan matched the first's: an exact loop closure.
  constraints.push_back({0, 3, Between(truth[0], truth[3]), SqrtInformation(0.02, 0.01), true});
  const PoseGraphResult r = OptimizePoseGraph(poses, constraints);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_EQ(poses[0].x_m, 0.0);  // node 0 is held
  EXPECT_EQ(poses[0].yaw_rad, 0.0);
  EXPECT_LT(MeanError(poses, truth), 0.3 * before_m) << before_m;
  EXPECT_LT(std::hypot(poses[3].x_m - truth[3].x_m, poses[3].y_m - truth[3].y_m), 0.1);
}

TEST(PoseGraphTest, AWrongLoopClosureIsBoundedByTheHuberLoss) {
  const std::vector<Pose2d> truth = Truth();
  std::vector<PoseConstraint> constraints;
  for (size_t i = 1; i < truth.size(); ++i) {
    constraints.push_back({static_cast<uint32_t>(i - 1), static_cast<uint32_t>(i),
                           Between(truth[i - 1], truth[i]), SqrtInformation(0.05, 0.02), false});
  }
  // A match 3 m off, as confident as the chain.
  PoseConstraint wrong{0, 3, Compose(Between(truth[0], truth[3]), Pose2d{3.0, 0.0, 0.0}),
                       SqrtInformation(0.05, 0.02), true};
  std::vector<Pose2d> robust = truth, plain = truth;
  constraints.push_back(wrong);
  ASSERT_TRUE(OptimizePoseGraph(robust, constraints).ok);
  constraints.back().robust = false;
  ASSERT_TRUE(OptimizePoseGraph(plain, constraints).ok);
  EXPECT_LT(MeanError(robust, truth), MeanError(plain, truth));
}

TEST(PoseGraphTest, SqrtInformationIsTheInverseOfTheFlooredCovariance) {
  Eigen::Matrix3d cov;
  cov << 4.0, 0.1, 0.0, 0.1, 0.01, 0.0, 0.0, 0.0, 0.001;  // sliding along x: a corridor
  const Eigen::Matrix3d s = SqrtInformation(cov, 0.1, 0.01);
  Eigen::Matrix3d floored = cov;
  floored.diagonal() += Eigen::Vector3d(0.01, 0.01, 1e-4);
  EXPECT_TRUE((s.transpose() * s * floored).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  // Along the corridor a metre of error weighs less than a centimetre across it.
  EXPECT_LT((s * Eigen::Vector3d(1.0, 0.0, 0.0)).norm(),
            (s * Eigen::Vector3d(0.0, 0.1, 0.0)).norm());
}

TEST(PoseGraphTest, OutOfRangeConstraintsAreIgnoredNeverACrash) {
  std::vector<Pose2d> poses = {{0, 0, 0}, {1, 0, 0}};
  const std::vector<PoseConstraint> constraints = {
      {0, 7, {1, 0, 0}, SqrtInformation(0.1, 0.1), false},
      {1, 1, {0, 0, 0}, SqrtInformation(0.1, 0.1), false},
      {0, 1, {2, 0, 0}, Eigen::Matrix3d::Constant(NAN), false}};
  EXPECT_TRUE(OptimizePoseGraph(poses, constraints).ok);
  EXPECT_EQ(poses[1].x_m, 1.0);
}

// A room's scan seen from `pose` (world walls of a 6 m x 4 m box), in the robot's frame.
void RoomScan(const Pose2d& pose, std::vector<float>* xs, std::vector<float>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = pose.yaw_rad + 2.0 * M_PI * i / 720.0;
    const double c = std::cos(a), s = std::sin(a);
    double r = 1e9;
    if (c > 1e-9) r = std::min(r, (3.0 - pose.x_m) / c);
    if (c < -1e-9) r = std::min(r, (-3.0 - pose.x_m) / c);
    if (s > 1e-9) r = std::min(r, (2.0 - pose.y_m) / s);
    if (s < -1e-9) r = std::min(r, (-2.0 - pose.y_m) / s);
    // A post at (1, 1) breaks the box's symmetry.
    const double px = 1.0 - pose.x_m, py = 1.0 - pose.y_m, along = px * c + py * s;
    if (along > 0 && std::abs(-px * s + py * c) < 0.15) r = std::min(r, along);
    const double b = a - pose.yaw_rad;
    xs->push_back(static_cast<float>(r * std::cos(b)));
    ys->push_back(static_cast<float>(r * std::sin(b)));
  }
}

TEST(ExploredMapLoopTest, ReturningToAnEarlierNodeClosesTheLoopAndTheGraphMovesTheNodes) {
  ExploredMapParams params;
  params.max_nodes = 8;
  params.max_points = 720;
  ExploredMap map(params);
  std::vector<float> xs, ys;
  // Odometry that drifts: node 1 is truly at (1.5, 0) but odometry says (1.5, 0.25).
  const std::vector<Pose2d> truth = {{-1.5, -1.0, 0.0}, {0.0, -1.0, 0.0}, {-1.4, -0.9, 0.0}};
  const std::vector<Pose2d> odom = {{-1.5, -1.0, 0.0}, {0.0, -0.8, 0.0}, {-1.4, -0.5, 0.0}};
  for (size_t i = 0; i < truth.size(); ++i) {
    RoomScan(truth[i], &xs, &ys);
    map.SetPathLength(1.5 * static_cast<double>(i));
    ASSERT_EQ(map.Add(odom[i], xs, ys, static_cast<int32_t>(i) - 1, static_cast<uint32_t>(i)),
              static_cast<int>(i));
  }
  // Node 2 matched node 0 (not its parent): a loop closure, and the graph wants solving.
  EXPECT_GE(map.loop_closures(), 1u);
  EXPECT_TRUE(map.wants_optimization());
  auto error = [&](size_t i) {
    const Pose2d& p = map.nodes()[i].pose;
    const Pose2d& p0 = map.nodes()[0].pose;
    return std::hypot(p.x_m - p0.x_m - (truth[i].x_m - truth[0].x_m),
                      p.y_m - p0.y_m - (truth[i].y_m - truth[0].y_m));
  };
  const double before_m = error(1) + error(2);
  PoseGraphJob job(params);
  map.Optimize(&job);
  EXPECT_TRUE(job.result.ok);
  EXPECT_FALSE(map.wants_optimization());
  EXPECT_EQ(map.optimizations(), 1u);
  // The matches placed the nodes despite the odometry's 0.2 m and 0.4 m; the graph, where each
  // match weighs more than the odometry along its edge, keeps them within a few centimetres.
  EXPECT_LT(before_m, 0.01);
  EXPECT_LT(error(1), 0.05);
  EXPECT_LT(error(2), 0.05);
}

// Adding a node over steps (BeginAdd, then one laser match per StepAdd, for the explore row's
// budget) builds the same map as Add: the same poses, constraints and edges. While the node's
// matches are pending it is held at its odometry estimate, without edge or constraints, and is
// not yet a complete node.
TEST(ExploredMapLoopTest, AddingANodeOverStepsBuildsTheSameMapAsAtOnce) {
  ExploredMapParams params;
  params.max_nodes = 8;
  params.max_points = 720;
  ExploredMap at_once(params), stepped(params);
  std::vector<float> xs, ys;
  const std::vector<Pose2d> truth = {{-1.5, -1.0, 0.0}, {0.0, -1.0, 0.0}, {-1.4, -0.9, 0.0}};
  const std::vector<Pose2d> odom = {{-1.5, -1.0, 0.0}, {0.0, -0.8, 0.0}, {-1.4, -0.5, 0.0}};
  for (size_t i = 0; i < truth.size(); ++i) {
    RoomScan(truth[i], &xs, &ys);
    const int32_t parent = static_cast<int32_t>(i) - 1;
    at_once.SetPathLength(1.5 * static_cast<double>(i));
    stepped.SetPathLength(1.5 * static_cast<double>(i));
    ASSERT_EQ(at_once.Add(odom[i], xs, ys, parent, static_cast<uint32_t>(i)), static_cast<int>(i));
    const size_t edges_before = stepped.edges().size();
    ASSERT_EQ(stepped.BeginAdd(odom[i], xs, ys, parent, static_cast<uint32_t>(i)),
              static_cast<int>(i));
    int steps = 0;
    if (i > 0) {
      EXPECT_TRUE(stepped.adding());
      EXPECT_EQ(stepped.complete_nodes(), i);
      EXPECT_EQ(stepped.edges().size(), edges_before);  // no edge until it is placed
      while (stepped.StepAdd()) ++steps;
      ++steps;
      // One match per step: the parent, then each loop candidate (node 2 has one other node).
      EXPECT_EQ(steps, static_cast<int>(i));
    }
    EXPECT_FALSE(stepped.adding());
    EXPECT_EQ(stepped.complete_nodes(), i + 1);
  }
  ASSERT_EQ(stepped.nodes().size(), at_once.nodes().size());
  for (size_t i = 0; i < at_once.nodes().size(); ++i) {
    EXPECT_EQ(stepped.nodes()[i].pose.x_m, at_once.nodes()[i].pose.x_m) << i;
    EXPECT_EQ(stepped.nodes()[i].pose.y_m, at_once.nodes()[i].pose.y_m) << i;
    EXPECT_EQ(stepped.nodes()[i].pose.yaw_rad, at_once.nodes()[i].pose.yaw_rad) << i;
  }
  EXPECT_EQ(stepped.constraints().size(), at_once.constraints().size());
  EXPECT_EQ(stepped.edges().size(), at_once.edges().size());
  EXPECT_EQ(stepped.loop_closures(), at_once.loop_closures());
  EXPECT_GE(stepped.loop_closures(), 1u);
  // The anchor too: the estimate from the same odometry agrees.
  const Pose2d next{-1.0, -0.5, 0.1};
  EXPECT_EQ(stepped.Estimate(next).x_m, at_once.Estimate(next).x_m);
  EXPECT_EQ(stepped.Estimate(next).y_m, at_once.Estimate(next).y_m);
}

}  // namespace
}  // namespace toponav::algorithms
