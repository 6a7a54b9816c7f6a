# Device interfaces and backends. Interfaces (hal/*.h) are visible to tasks; backends only to
# the composition root (exec/app).
toponav_library(toponav_hal hal
  camera/frame_codec.cc
  camera/opencv_camera.cc
  kobuki/kobuki_base.cc
  kobuki/kobuki_protocol.cc
  urg/scip_protocol.cc
  urg/urg_laser.cc
  serial/serial_stream.cc
  sim/sim_camera.cc
  sim/sim_environment.cc
  sim/pty_link.cc
  sim/sim_kobuki.cc
  sim/sim_urg.cc
  sim/world_loader.cc
  sim/scenario_loader.cc
)
target_link_libraries(toponav_hal PUBLIC toponav_exec toponav_algorithms PkgConfig::LIBSERIAL yaml-cpp util opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
