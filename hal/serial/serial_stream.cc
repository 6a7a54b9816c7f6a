#include "hal/serial/serial_stream.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace toponav::hal {

SerialStream::SerialStream(std::string device, LibSerial::BaudRate baud, int reopen_interval_polls)
    : device_(std::move(device)), baud_(baud), reopen_interval_polls_(reopen_interval_polls) {}

SerialStream::~SerialStream() { Drop(); }

bool SerialStream::Open(std::string* error) {
  try {
    // libserial throws from its destructor when its setup fails on a file that is not a
    // terminal (/dev/null, a regular file), which would terminate the process: look first.
    const int probe = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (probe < 0) {
      if (error != nullptr) *error = device_ + ": " + std::strerror(errno);
      fd_ = -1;
      return false;
    }
    const bool tty = ::isatty(probe) != 0;
    ::close(probe);
    if (!tty) {
      if (error != nullptr) *error = device_ + ": not a serial device (not a terminal)";
      fd_ = -1;
      return false;
    }
    auto port = std::make_unique<LibSerial::SerialPort>();
    port->Open(device_);
    port->SetBaudRate(baud_);
    port->SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
    port->SetParity(LibSerial::Parity::PARITY_NONE);
    port->SetStopBits(LibSerial::StopBits::STOP_BITS_1);
    port->SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
    fd_ = port->GetFileDescriptor();
    port_ = std::move(port);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = device_ + ": " + e.what();
    fd_ = -1;
    return false;
  }
  return true;
}

void SerialStream::Drop() {
  if (port_) {
    try {
      port_->Close();
      port_.reset();
    } catch (const std::exception&) {
      // libserial 1.0 restores the saved termios before closing; on a device that is gone that
      // fails (EIO), the port stays "open", and its destructor would throw again and terminate
      // the process. Close the descriptor ourselves and deliberately leak the small SerialPort
      // object instead: a few hundred bytes per unplug, never a crash.
      if (fd_ >= 0) ::close(fd_);
      (void)port_.release();
    }
  }
  fd_ = -1;
  polls_since_drop_ = 0;
}

size_t SerialStream::Read(std::span<uint8_t> out) {
  if (fd_ < 0) {
    if (++polls_since_drop_ < reopen_interval_polls_) return 0;
    polls_since_drop_ = 0;
    if (!Open(nullptr)) return 0;
    ++reconnects_;
  }
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, 0);
  if (ready <= 0) return 0;
  if ((p.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0 && (p.revents & POLLIN) == 0) {
    Drop();
    return 0;
  }
  const ssize_t n = ::read(fd_, out.data(), out.size());
  if (n < 0) {
    if (errno != EAGAIN && errno != EINTR) Drop();
    return 0;
  }
  if (n == 0) {
    Drop();  // end of file on a tty: the device went away
    return 0;
  }
  return static_cast<size_t>(n);
}

bool SerialStream::Write(std::span<const uint8_t> bytes) {
  if (fd_ < 0) return false;
  const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
  if (n < 0 && errno != EAGAIN) {
    Drop();
    return false;
  }
  return true;
}

}  // namespace toponav::hal
