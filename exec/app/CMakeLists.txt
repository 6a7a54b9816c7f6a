# The composition root: everything above the layers, and the one binary build/toponav.
toponav_library(toponav_app app
  bench_ekf.cc
  bench_exec.cc
  bench_hal.cc
  bench_loc.cc
  bench_nav.cc
  bench_scan_match.cc
  config.cc
  config_reader.cc
  decode.cc
  emulate.cc
  graph_io.cc
  hier_cli.cc
  hier_png.cc
  laser_logs.cc
  reference_survey.cc
  pcl_icp.cc
  robot_stack.cc
  scenario_loader.cc
  ros_messages.cc
  sample_stats.cc
  session_common.cc
  session_replay.cc
  session_robot.cc
  session_sim.cc
  telemetry.cc
)
set_source_files_properties(ros_messages.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
# GCC 12 warns inside Eigen's SSE code as PCL instantiates it (a known false positive).
set_source_files_properties(pcl_icp.cc PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds")
target_link_libraries(toponav_app PUBLIC
  toponav_tasks toponav_hal toponav_algorithms toponav_exec
  yaml-cpp CLI11::CLI11 spdlog::spdlog opencv_core opencv_imgproc opencv_imgcodecs
  PkgConfig::PCL_REGISTRATION ZLIB::ZLIB)

add_executable(toponav main.cc)
target_include_directories(toponav PRIVATE ${TOPONAV_VIEW_app})
target_compile_options(toponav PRIVATE ${TOPONAV_WARNINGS})
target_link_libraries(toponav PRIVATE toponav_app)
set_target_properties(toponav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
