# Pure algorithms: no I/O, no clock, no executive.
toponav_library(toponav_algorithms algorithms
  exploration/explored_map.cc
  exploration/frontier_explorer.cc
  exploration/laser_bubble.cc
  exploration/local_decisions.cc
  exploration/scan_grid.cc
  exploration/vantage_explorer.cc
  exploration/view_directions.cc
  geometry/occupancy_grid.cc
  localization/appearance.cc
  localization/ceres_refine.cc
  localization/point_hash.cc
  localization/pose_ekf.cc
  localization/scan_matcher.cc
  navigation/astar_dwa_navigator.cc
  navigation/covering_disks.cc
  navigation/local_costmap.cc
  navigation/obstacle_memory.cc
  navigation/potential.cc
  navigation/reactive_navigator.cc
  navigation/route_grid.cc
  odometry/wheel_odometry.cc
  perception/scan_merge.cc
  safety/velocity_governor.cc
  topomap/graph.cc
  topomap/multilevel_overlay.cc
  topomap/place_overlay.cc
  topomap/place_refine.cc
  topomap/place_route.cc
  topomap/rhps.cc
  topomap/route_planner.cc
  topomap/shortest_path.cc
  topomap/slink_hierarchy.cc
)
target_link_libraries(toponav_algorithms PUBLIC Eigen3::Eigen Ceres::ceres)
