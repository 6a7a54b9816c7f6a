# Logs: ROS 1 bags written while running (recorder) and read back (replay), the ROS wire format
# and the log's own message types. Above the executive core, below the composition root.
toponav_library(toponav_log log
  bag_reader.cc
  bag_writer.cc
  recorder.cc
  replay.cc
  ros_wire.cc
)
# ROS 1 headers use std::allocator::rebind, removed in C++20: only this file includes them.
set_source_files_properties(bag_writer.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(toponav_log PUBLIC toponav_exec toponav_rosbag bz2 nlohmann_json::nlohmann_json)
