# The composition root: everything above the layers, and the one binary build/toponav.
# One folder per reason to change (README, "Layout"): config/ (the YAML config), stack/ (the task
# table and the wiring), session/ (sim, robot, replay, emulate), report/ (pictures), datasets/
# (graph and laser-log readers, the graph generator), bench/ (benchmarks and their peers), cli/
# (one file per subcommand).

# The robot's path: what `toponav run`, `sim` and `replay` need. No PCL, no benchmark.
toponav_library(toponav_app app_core
  config/config.cc
  config/config_fields.cc
  config/config_keys.cc
  config/config_reader.cc
  datasets/dimacs.cc
  datasets/indoor_graph.cc
  datasets/movingai.cc
  datasets/laser_logs.cc
  datasets/floor_graph.cc
  datasets/floor_labels.cc
  mapfile/map_file.cc
  mapfile/map_file_decode.cc
  mapfile/map_tools.cc
  mapfile/mission_map.cc
  report/canvas.cc
  report/explore_png.cc
  report/hierarchy_png.cc
  report/run_png.cc
  report/sample_stats.cc
  report/place_scores.cc
  ros/bridge_messages.cc
  ros/ros_bridge.cc
  ros/ros_node.cc
  session/emulate.cc
  session/explore_meter.cc
  session/global_start_watch.cc
  session/mission_outcome.cc
  session/outcome.cc
  session/output_folder.cc
  session/reference_map_json.cc
  session/replay_session.cc
  session/robot_finish.cc
  session/robot_session.cc
  session/ros_session.cc
  session/ros_messages.cc
  session/session_common.cc
  session/sim_finish.cc
  session/sim_pictures.cc
  session/sim_report.cc
  session/sim_session.cc
  session/sim_world.cc
  session/session_skeleton.cc
  session/summary_sections.cc
  session/telemetry.cc
  stack/data_flow.cc
  stack/robot_stack.cc
  stack/task_params.cc
  stack/task_table.cc
)
# The one version: the project's (CMakeLists.txt), for --version and the logs' meta record.
target_compile_definitions(toponav_app PUBLIC TOPONAV_VERSION="${PROJECT_VERSION}")
set_source_files_properties(session/ros_messages.cc ros/bridge_messages.cc ros/ros_node.cc
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(toponav_app PUBLIC
  toponav_tasks toponav_hal toponav_algorithms toponav_log toponav_exec
  PkgConfig::ROS1 yaml-cpp spdlog::spdlog opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB)

# The thesis protocol's reference nodes surveyed from the simulator's ground truth: for bench loc
# and the tests that need a map with known poses, never for a mission (no robot path links it).
toponav_library(toponav_survey bench bench/reference_survey.cc)
target_link_libraries(toponav_survey PUBLIC toponav_hal toponav_algorithms toponav_exec)

# The benchmarks and their peers (PCL's ICP): only the binary and the tests that measure link it.
toponav_library(toponav_bench bench
  bench/bench_ekf.cc
  bench/ros_decode.cc
  bench/bench_exec.cc
  bench/bench_explore.cc
  bench/bench_places.cc
  bench/bench_hal.cc
  bench/bench_hier.cc
  bench/bench_hier_input.cc
  bench/bench_loc.cc
  bench/bench_nav.cc
  bench/bench_scan_match.cc
  bench/pcl_icp.cc
  bench/sim_probe.cc
)
# GCC 12 warns inside Eigen's SSE code as PCL instantiates it (a known false positive).
set_source_files_properties(bench/pcl_icp.cc PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds")
# The ROS 1 message headers need C++17 (std::allocator<void>::rebind), as the bridge's do.
set_source_files_properties(bench/ros_decode.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(toponav_bench PUBLIC toponav_app toponav_survey PkgConfig::PCL_REGISTRATION)

add_executable(toponav main.cc
  cli/bench_commands.cc
  cli/check_config_command.cc
  cli/command.cc
  cli/decode_command.cc
  cli/emulate_command.cc
  cli/gen_graph_command.cc
  cli/map_command.cc
  cli/replay_command.cc
  cli/route_command.cc
  cli/suggest.cc
  cli/run_command.cc
  cli/sim_command.cc
)
target_include_directories(toponav PRIVATE ${TOPONAV_VIEW_app})
target_compile_options(toponav PRIVATE ${TOPONAV_WARNINGS})
target_link_libraries(toponav PRIVATE toponav_bench toponav_app CLI11::CLI11)
set_target_properties(toponav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
