// One run on the robot (`toponav run`) as the steps of RunRobot see it: the devices, the stack
// and its observers, in the order they are built; the end of the run is robot_finish.cc.
// Internal to session/.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/session.h"
#include "exec/app/session/session_internal.h"
#include "exec/app/session/telemetry.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/log/recorder.h"
#include "hal/camera/opencv_camera.h"
#include "hal/serial/serial_stream.h"

namespace toponav::app::internal {

// The robot's devices: the Kobuki and the two lasers on serial ports, the camera through OpenCV.
struct RobotDevices {
  explicit RobotDevices(const DeviceConfig& d);
  hal::SerialStream base, front, rear;
  hal::camera::OpenCvCameraSource camera;
  // Opens the sensors the config enables (the base is opened first, on its own); the message
  // names the device and its config key.
  exec::Status OpenSensors(const Config& config, DevicePorts* ports);
};

// Says at once when a device that was connected is lost, and when it is back; counts the losses
// for summary.json and the end of the run. (A log line only on a change: no cost per frame.)
class DeviceWatch final : public exec::FrameObserver {
 public:
  explicit DeviceWatch(const RobotStack* stack) : stack_(stack) {}
  void OnFrameEnd(int64_t frame, exec::Duration, const std::vector<uint64_t>&) override;
  static constexpr const char* kNames[3] = {"base", "laser_front", "laser_rear"};
  int losses(int i) const { return losses_[static_cast<size_t>(i)]; }
  bool connected(int i) const { return connected_[static_cast<size_t>(i)]; }
  bool seen(int i) const { return seen_[static_cast<size_t>(i)]; }

 private:
  void Check(int i, bool now, int64_t frame);
  const RobotStack* stack_;
  std::array<bool, 3> connected_{}, seen_{};
  std::array<int, 3> losses_{};
};

// A mission's map and goals, loaded before the stack is built.
struct RobotMission {
  bool explore = false;
  bool on_map = false;
  LoadedMap loaded;
};

struct RobotRun {
  explicit RobotRun(const Config& c) : devices(c.devices) {}
  RobotDevices devices;
  DevicePorts ports;
  std::unique_ptr<bridge::RosBridge> bridge;
  std::string realtime_refused;  // why SCHED_FIFO / mlockall was refused (empty: granted)
  exec::MonotonicClock clock;
  exec::ThreadTimeMeter meter;
  std::unique_ptr<exec::Executive> executive;
  std::unique_ptr<exec::log::Recorder> recorder;
  std::string bag_path;
  RobotStack stack;
  RobotMission mission;
  std::unique_ptr<Telemetry> telemetry;
  std::unique_ptr<DeviceWatch> watch;
  std::unique_ptr<GlobalStartWatch> global_watch;
  std::unique_ptr<LocalizationWatch> loc_watch;  // a map run: ends it when it would drive blind
  int64_t epoch_ns = 0;  // the wall clock at the start: the bag's and ROS's stamps count from it
  int frame_ms = 20;
  double wall_s = 0.0;
};

// The line a robot run prints at its start: where its frames start (robot_session.cc).
std::string StartLine(const RobotRun& run);
// After the frames: the base stopped, summary.json (with the outcome) first, then the map and
// the log, then the picture; returns the exit code.
int FinishRobot(const RunArgs& args, RobotRun* run, SessionResult* result);

}  // namespace toponav::app::internal
