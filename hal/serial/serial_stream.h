// A serial port as an exec::ByteStream, over libserial (Debian libserial-dev 1.0). Reads poll()
// the descriptor with a zero timeout, so they never block a frame. When the device disappears
// (read error, POLLERR/POLLHUP) the stream closes the port and tries to reopen it at most every
// `reopen_interval_polls` calls, so an unplugged base or laser comes back on its own.
#pragma once

#include <libserial/SerialPort.h>

#include <cstdint>
#include <memory>
#include <string>

#include "exec/byte_stream.h"

namespace toponav::hal {

class SerialStream final : public exec::ByteStream {
 public:
  SerialStream(std::string device, LibSerial::BaudRate baud, int reopen_interval_polls = 25);
  ~SerialStream() override;

  // Opens the port; false with *error set when it cannot be opened.
  bool Open(std::string* error);
  size_t Read(std::span<uint8_t> out) override;
  bool Write(std::span<const uint8_t> bytes) override;

  bool is_open() const { return fd_ >= 0; }
  uint64_t connection_id() const override { return reconnects_; }
  uint64_t reconnects() const { return reconnects_; }

 private:
  void Drop();

  std::string device_;
  LibSerial::BaudRate baud_;
  int reopen_interval_polls_;
  std::unique_ptr<LibSerial::SerialPort> port_;
  int fd_ = -1;
  int polls_since_drop_ = 0;
  uint64_t reconnects_ = 0;
};

}  // namespace toponav::hal
