#include "hal/sim/pty_link.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace toponav::hal::sim {

PtyLink::PtyLink(exec::ByteStream* device, std::string link_path)
    : device_(device), link_path_(std::move(link_path)) {}

PtyLink::~PtyLink() {
  Unplug();
  std::error_code ec;
  std::filesystem::remove(link_path_, ec);
}

bool PtyLink::Plug(std::string* error) {
  Unplug();
  int slave = -1;
  char name[128] = {};
  termios raw{};
  cfmakeraw(&raw);
  if (openpty(&master_, &slave, name, &raw, nullptr) != 0) {
    *error = std::string("openpty: ") + std::strerror(errno);
    master_ = -1;
    return false;
  }
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  probe_ = slave;  // kept open so the master never sees a hang-up between driver reopenings
  std::error_code ec;
  std::filesystem::remove(link_path_, ec);
  std::filesystem::create_symlink(name, link_path_, ec);
  if (ec) {
    *error = link_path_ + ": " + ec.message();
    Unplug();
    return false;
  }
  return true;
}

void PtyLink::Unplug() {
  if (probe_ >= 0) close(probe_);
  if (master_ >= 0) close(master_);
  probe_ = master_ = -1;
}

size_t PtyLink::Pump() {
  std::array<uint8_t, 4096> buf{};
  size_t to_driver = 0;
  while (true) {
    const size_t n = device_->Read(buf);
    if (n == 0) break;
    if (master_ >= 0) {
      size_t off = 0;
      while (off < n) {
        const ssize_t w = write(master_, buf.data() + off, n - off);
        if (w <= 0) break;
        off += static_cast<size_t>(w);
      }
      to_driver += off;
    }
  }
  if (master_ < 0) return to_driver;
  while (true) {
    const ssize_t n = read(master_, buf.data(), buf.size());
    if (n <= 0) break;
    device_->Write({buf.data(), static_cast<size_t>(n)});
  }
  return to_driver;
}

void PtyLink::InjectToDriver(const std::string& bytes) {
  if (master_ >= 0) {
    const ssize_t w = write(master_, bytes.data(), bytes.size());
    (void)w;
  }
}

bool PtyLink::WaitDriverReadable(int timeout_ms) const {
  if (probe_ < 0) return false;
  pollfd p{probe_, POLLIN, 0};
  return poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
}

}  // namespace toponav::hal::sim
