// The tasks' parameters from the config: one function per task kind, so that the task table's
// factories stay one line each.
#pragma once

#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/pose_ekf.h"
#include "algorithms/odometry/wheel_odometry.h"
#include "algorithms/places/place_learner.h"
#include "algorithms/safety/velocity_governor.h"
#include "exec/app/config/config.h"
#include "exec/app/stack/task_table.h"
#include "exec/executive.h"
#include "tasks/drive/scripted_drive_task.h"
#include "tasks/explore/explore_task.h"
#include "tasks/nav/guide_task.h"
#include "tasks/nav/nav_task.h"

namespace toponav::app {

exec::ExecutiveOptions ExecutiveOptionsFrom(const Config& config);
algorithms::WheelOdometryParams OdometryParamsFrom(const Config& config);
algorithms::GovernorLimits GovernorLimitsFrom(const Config& config);
tasks::ScriptedDriveParams ScriptedDriveParamsFrom(const Config& config,
                                                   const std::vector<algorithms::Pose2d>& goals);
// The navigation task's parameters (speeds capped by the robot's limits); `row` is the drive
// row after the config's overrides (A* + DWA's control period is the row's).
// The EKF's process noise, gate and re-acquisition, from localization.ekf_*.
algorithms::PoseEkfParams EkfParamsFrom(const Config& config);
// The guide's grid and search, from nav.guide_* and the robot's radius.
tasks::GuideTaskParams GuideParamsFrom(const Config& config);
// The exploration task's parameters, from explore.* and the robot's radius.
tasks::ExploreTaskParams ExploreParamsFrom(const Config& config);

// places.*: the features for detection and for the place memory, the detector, the memory.
using PlacesParams = algorithms::PlaceLearnerParams;
PlacesParams PlacesParamsFrom(const Config& config);
tasks::NavTaskParams NavParamsFrom(const Config& config,
                                   const std::vector<algorithms::Pose2d>& goals, DriveKind kind,
                                   const exec::TaskSpec& row);

}  // namespace toponav::app
