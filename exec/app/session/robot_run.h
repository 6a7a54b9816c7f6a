// One run on the robot (`toponav run`) on the session skeleton (session_core.h): the devices,
// what the robot's run holds beyond the core, and its kind; its end is robot_finish.cc.
// Internal to session/.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "exec/app/session/mission_outcome.h"
#include "exec/app/session/session.h"
#include "exec/app/session/session_core.h"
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

// The robot's hardware: opened first, it outlives the stack that drives it.
struct RobotHardware {
  explicit RobotHardware(const Config& c) : devices(c.devices) {}
  RobotDevices devices;
  exec::MonotonicClock clock;
};

struct RobotRun : RobotHardware, SessionCore {
  explicit RobotRun(const Config& c) : RobotHardware(c), SessionCore("robot") {}
  DevicePorts ports;
  std::string realtime_refused;  // why SCHED_FIFO / mlockall was refused (empty: granted)
  std::unique_ptr<DeviceWatch> watch;
};

// `toponav run` as a kind of session: the devices' Open, the frames at the wall clock's pace
// (robot_session.cc), the devices' health, the map and the picture at the end (robot_finish.cc).
class RobotSession final : public SessionKind {
 public:
  explicit RobotSession(const RunArgs& args) : args_(args), run_(args.config) {}
  SessionCore& core() override { return run_; }
  // The base, the bridge, real-time scheduling, the sensors, the recording and the mission's map.
  exec::Status Open() override;
  exec::Status Build() override;
  // The common observers and the device watch; the start line.
  exec::Status Attach() override;
  // Until the duration, a signal, or 1 s after the mission ended; then the base is stopped.
  void Run() override;
  // A refused start: the base (if it was opened) gets a zero velocity.
  void Refused() override;

 protected:
  void AddSections(SessionResult*, nlohmann::json* summary) override;
  void AddOutcome(nlohmann::json* summary, RunOutcome* outcome) override;
  void SaveMap(const SessionResult& result, nlohmann::json* summary, RunOutcome* outcome) override;
  void Draw(const SessionResult& result, const RunOutcome& outcome) override;
  void Print(const SessionResult& result) override;

 private:
  exec::Status PrepareMission();
  RunArgs args_;
  RobotRun run_;
};

// The line a robot run prints at its start: where its frames start (robot_session.cc).
std::string StartLine(const RobotRun& run);

}  // namespace toponav::app::internal
