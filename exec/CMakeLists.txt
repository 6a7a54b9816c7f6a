# The executive core: knows no robot words (design.md). exec/app/ is the composition root,
# exec/log/ the ROS-bag log code.
toponav_library(toponav_exec exec_core
  atomic_file.cc
  byte_stream.cc
  channel.cc
  clock.cc
  executive.cc
  worker.cc
  histogram.cc
  rng.cc
  sampled_cpu_meter.cc
  task_stats.cc
  task_table.cc
)
add_subdirectory(log)
target_link_libraries(toponav_exec PUBLIC nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(toponav_exec PUBLIC Threads::Threads)
