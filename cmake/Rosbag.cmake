# ROS 1 bag storage from Debian (librosbag-storage-dev). Debian ships no single CMake target, so
# assemble one from the libraries and header folders listed in docs/design.md.
set(_ros_libs rosbag_storage roscpp_serialization rostime roslz4 console_bridge cpp_common
    class_loader boost_filesystem)
set(_ros_paths)
foreach(lib ${_ros_libs})
  find_library(TOPONAV_LIB_${lib} ${lib} REQUIRED)
  list(APPEND _ros_paths ${TOPONAV_LIB_${lib}})
endforeach()
add_library(toponav_rosbag INTERFACE)
target_link_libraries(toponav_rosbag INTERFACE ${_ros_paths})
target_include_directories(toponav_rosbag SYSTEM INTERFACE
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils
  /usr/include/ament_index_cpp)
