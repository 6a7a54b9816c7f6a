cmake_minimum_required(VERSION 3.22)
project(toponav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Dependencies: Debian packages only (scripts/setup.sh installs them).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig REQUIRED)
# PCL is the scan-matching peer of `toponav bench scan-match` (its ICP). Through pkg-config:
# Debian's PCLConfig.cmake drags in VTK, whose CMake files fail without MPI's.
pkg_check_modules(PCL_REGISTRATION REQUIRED IMPORTED_TARGET pcl_registration)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)
include(cmake/Rosbag.cmake)
# The ROS 1 bridge (`--ros`): roscpp and the message headers, through pkg-config (docs: ros1.md).
pkg_check_modules(ROS1 REQUIRED IMPORTED_TARGET roscpp rosgraph_msgs sensor_msgs nav_msgs
                  geometry_msgs tf2_msgs visualization_msgs diagnostic_msgs)

set(TOPONAV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)

# Layering. Each layer compiles against a generated include "view" that holds only the headers
# it may use, so a wrong-direction include is a compile error, not a review comment.
include(cmake/LayerView.cmake)
toponav_layer_view(algorithms DIRS algorithms)
toponav_layer_view(exec_core FILES_IN exec)
toponav_layer_view(log FILES_IN exec DIRS exec/log)
toponav_layer_view(hal FILES_IN exec DIRS hal algorithms)
toponav_layer_view(hal_interfaces FILES_IN exec FILES_IN hal)
toponav_layer_view(tasks FILES_IN exec DIRS algorithms tasks FILES_IN hal)
# The composition root's rooms: the robot's path (config, stack, session, report, datasets) never
# sees the benchmarks or the command line; the benchmarks see the robot's path; the command line
# sees everything.
set(TOPONAV_APP_CORE_DIRS exec/log algorithms hal tasks exec/app/config exec/app/stack
    exec/app/session exec/app/report exec/app/datasets exec/app/mapfile exec/app/ros)
toponav_layer_view(app_core FILES_IN exec DIRS ${TOPONAV_APP_CORE_DIRS})
toponav_layer_view(bench FILES_IN exec DIRS ${TOPONAV_APP_CORE_DIRS} exec/app/bench)
toponav_layer_view(app DIRS exec algorithms hal tasks)

function(toponav_library name view)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${TOPONAV_VIEW_${view}})
  target_compile_options(${name} PRIVATE ${TOPONAV_WARNINGS})
endfunction()

add_subdirectory(algorithms)
add_subdirectory(exec)
add_subdirectory(hal)
add_subdirectory(tasks)
add_subdirectory(exec/app)

# The shared data and docs (../shared beside the checkout), read in place by tests and benches.
set(TOPONAV_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "shared/ folder")
enable_testing()
add_subdirectory(tests)

# Installing on the robot's laptop: `cmake --build build --target package` makes a .deb with the
# binary, the udev rules, the systemd unit and config/; its Depends come from the libraries the
# binary links (dpkg-shlibdeps), so apt pulls them on a fresh Debian 12.
install(TARGETS toponav RUNTIME DESTINATION bin)
install(FILES scripts/60-toponav.rules DESTINATION /lib/udev/rules.d)
install(FILES scripts/toponav-package.service DESTINATION /lib/systemd/system RENAME toponav.service)
install(DIRECTORY config/ DESTINATION share/toponav/config)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_NAME toponav)
set(CPACK_PACKAGE_CONTACT "toponav developers <toponav@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "robot executive and hierarchical topological navigation for the TurtleBot Kobuki")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
include(CPack)
