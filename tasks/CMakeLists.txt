# Fixed-rate tasks: adapt HAL data to algorithm types and back. They see the executive core,
# the algorithms and the HAL interfaces, never a HAL backend.
toponav_library(toponav_tasks tasks
  base/base_rx_task.cc
  base/base_tx_task.cc
  camera/camera_task.cc
  drive/hold_task.cc
  drive/scripted_drive_task.cc
  explore/explore_task.cc
  explore/place_job.cc
  laser/laser_task.cc
  localization/camera_loc_task.cc
  localization/ekf_task.cc
  localization/global_loc_task.cc
  localization/laser_loc_task.cc
  monitor/monitor_task.cc
  nav/guide_task.cc
  nav/goal_controller.cc
  nav/nav_task.cc
  nav/planner_task.cc
  operator/operator_task.cc
  operator/operator_wire.cc
  safety/safety_task.cc
)
target_link_libraries(toponav_tasks PUBLIC toponav_algorithms toponav_exec)
