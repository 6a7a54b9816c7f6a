# Pure algorithms: no I/O, no clock, no executive.
toponav_library(toponav_algorithms algorithms
  geometry/occupancy_grid.cc
  odometry/wheel_odometry.cc
  perception/scan_merge.cc
  safety/velocity_governor.cc
  topomap/graph.cc
  topomap/place_overlay.cc
  topomap/rhps.cc
  topomap/shortest_path.cc
  topomap/slink_hierarchy.cc
)
target_link_libraries(toponav_algorithms PUBLIC Eigen3::Eigen)
