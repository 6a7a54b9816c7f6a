#include "tasks/nav/goal_controller.h"

#include "exec/worker.h"

namespace toponav::tasks {
namespace {

using algorithms::NavCommand;
using algorithms::Pose2d;

std::span<const float> Xs(const ScanMsg& s) { return {s.x_m.data(), s.count}; }
std::span<const float> Ys(const ScanMsg& s) { return {s.y_m.data(), s.count}; }

class ReactiveController final : public GoalController {
 public:
  explicit ReactiveController(const algorithms::ReactiveParams& p) : nav_(p) {}
  void SetGoal(const Pose2d& goal, bool any_heading) override { nav_.SetGoal(goal, any_heading); }
  void SetGuide(std::span<const Pose2d> route) override { nav_.SetGuide(route); }
  void OnScan(const Pose2d& robot, const ScanMsg& scan, int64_t now_ns) override {
    const size_t breaks[1] = {scan.front_count};  // the front laser's points, then the rear's
    nav_.OnScan(robot, Xs(scan), Ys(scan), breaks, now_ns);
  }
  NavCommand Step(const Pose2d& robot, const OdometryMsg&, int64_t now_ns) override {
    return nav_.Step(robot, now_ns);
  }
  void FillStatus(NavStatusMsg* status) const override {
    status->waypoint_x_m = nav_.waypoint().x_m;
    status->waypoint_y_m = nav_.waypoint().y_m;
    status->waypoint_yaw_rad = nav_.waypoint().yaw_rad;
    status->obstacles = static_cast<uint32_t>(nav_.obstacles().size());
  }
  const algorithms::ReactiveNavigator* reactive() const override { return &nav_; }

 private:
  algorithms::ReactiveNavigator nav_;
};

class AstarDwaController final : public GoalController {
 public:
  AstarDwaController(const algorithms::AstarDwaParams& p, const Pose2d& origin);
  void SetGoal(const Pose2d& goal, bool any_heading) override { nav_.SetGoal(goal, any_heading); }
  void SetGuide(std::span<const Pose2d> route) override { nav_.SetGuide(route); }
  void OnScan(const Pose2d& robot, const ScanMsg& scan, int64_t now_ns) override {
    nav_.OnScan(robot, Xs(scan), Ys(scan), now_ns);
  }
  NavCommand Step(const Pose2d& robot, const OdometryMsg& odom, int64_t now_ns) override {
    return nav_.Step(robot, odom.v_mps, odom.omega_radps, now_ns);
  }
  void FillStatus(NavStatusMsg* status) const override {
    status->obstacles = static_cast<uint32_t>(nav_.path().size());
  }
  void TakePlan() override;
  void HandOverPlan() override;
  const algorithms::AstarDwaNavigator* astar_dwa() const override { return &nav_; }

 private:
  algorithms::AstarDwaNavigator nav_;
  // What the worker reads and writes between HandOverPlan and TakePlan, and nothing else.
  struct PlanJob {
    std::unique_ptr<algorithms::LocalCostmap> map;
    std::unique_ptr<algorithms::CostmapAstar> astar;
    algorithms::AstarCost cost;
    algorithms::AstarDwaNavigator::PlanRequest request;
    bool found = false;
  };
  PlanJob job_;
  std::unique_ptr<exec::Worker> worker_;  // last: stopped before the job's buffers go
};

AstarDwaController::AstarDwaController(const algorithms::AstarDwaParams& p, const Pose2d& origin)
    : nav_(p, origin) {
  if (!p.defer_plan) return;
  const algorithms::LocalCostmap& map = nav_.costmap();
  job_.map = std::make_unique<algorithms::LocalCostmap>(map);
  job_.astar = std::make_unique<algorithms::CostmapAstar>(static_cast<size_t>(map.size()) *
                                                          static_cast<size_t>(map.size()));
  job_.cost = nav_.Cost();
  worker_ = std::make_unique<exec::Worker>([this] {
    const algorithms::AstarDwaNavigator::PlanRequest& r = job_.request;
    job_.found = job_.astar->Plan(*job_.map, r.start, r.target, job_.cost);
  });
}

void AstarDwaController::TakePlan() {
  if (!worker_ || !worker_->in_flight()) return;
  worker_->Take();
  nav_.AdoptPlan(job_.request, job_.found, job_.astar->path());
}

void AstarDwaController::HandOverPlan() {
  if (!worker_ || worker_->in_flight()) return;
  if (!nav_.TakePlanRequest(&job_.request)) return;
  *job_.map = nav_.costmap();  // the same size: copied without allocating
  worker_->Submit();
}

}  // namespace

std::unique_ptr<GoalController> MakeGoalController(NavController which,
                                                   const algorithms::ReactiveParams& reactive,
                                                   const algorithms::AstarDwaParams& astar_dwa,
                                                   const Pose2d& origin) {
  if (which == NavController::kReactive) return std::make_unique<ReactiveController>(reactive);
  return std::make_unique<AstarDwaController>(astar_dwa, origin);
}

}  // namespace toponav::tasks
