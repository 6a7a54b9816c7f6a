# The executive core: knows no robot words (design.md). exec/app/ is the composition root.
toponav_library(toponav_exec exec_core
  bag_reader.cc
  bag_writer.cc
  byte_stream.cc
  channel.cc
  clock.cc
  executive.cc
  histogram.cc
  recorder.cc
  replay.cc
  rng.cc
  ros_wire.cc
  task_stats.cc
  task_table.cc
)
# ROS 1 headers use std::allocator::rebind, removed in C++20: only this file includes them.
set_source_files_properties(bag_writer.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(toponav_exec PUBLIC toponav_rosbag bz2 nlohmann_json::nlohmann_json)
