// A simulated device behind a pseudo-terminal (openpty): the device's byte stream is pumped to
// the pty's master side, so the real serial backends (hal/serial + kobuki/urg) run against it
// through a real tty file descriptor, as on the robot. The slave is reached through a stable
// symlink, so an unplug (closing the pty) and a replug (a new pty behind the same link) look to
// the driver exactly like a USB device going away and coming back.
#pragma once

#include <string>

#include "exec/byte_stream.h"

namespace toponav::hal::sim {

class PtyLink {
 public:
  // `device` is the simulated device's driver-side stream (e.g. SimKobuki::driver_port()).
  PtyLink(exec::ByteStream* device, std::string link_path);
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  // Creates the pty and points the link at its slave; false with *error on failure.
  bool Plug(std::string* error);
  void Unplug();
  bool plugged() const { return master_ >= 0; }
  const std::string& link_path() const { return link_path_; }

  // Moves what the device emitted to the driver and what the driver wrote to the device.
  // Returns the number of bytes moved towards the driver.
  size_t Pump();
  // Appends raw bytes on the wire towards the driver (garbage injection).
  void InjectToDriver(const std::string& bytes);
  // Waits up to timeout_ms for the driver side to have unread bytes (so a non-blocking read in
  // the driver sees everything pumped); true when it does.
  bool WaitDriverReadable(int timeout_ms) const;

 private:
  exec::ByteStream* device_;
  std::string link_path_;
  int master_ = -1;
  int probe_ = -1;  // a second slave descriptor, only polled, never read
};

}  // namespace toponav::hal::sim
