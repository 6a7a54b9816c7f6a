#include "exec/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace toponav::exec {
namespace {

// Writes every byte to `fd`, retrying short writes and EINTR; false with errno set otherwise.
bool WriteAll(int fd, const uint8_t* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

// fsync of the folder holding `path`, so that a rename into it is on the disk.
void SyncFolderOf(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // some file systems refuse; the rename is still atomic
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string TemporaryNameFor(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp-" + std::to_string(::getpid());
  return (p.parent_path() / name).string();
}

Status WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes,
                           const std::string& what) {
  const std::string tmp = TemporaryNameFor(path);
  auto failed = [&](const char* step) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return Status::Error(path + ": cannot write the " + what + " (" + step + "): " + why);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    return Status::Error(path + ": cannot write the " + what + " (create): " + why);
  }
  if (!WriteAll(fd, bytes.data(), bytes.size())) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return failed("write");
  }
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return failed("fsync");
  }
  if (::close(fd) != 0) return failed("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) return failed("rename");
  SyncFolderOf(path);
  return Status::Ok();
}

Status WriteFileAtomically(const std::string& path, std::string_view text,
                           const std::string& what) {
  return WriteFileAtomically(
      path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
      what);
}

}  // namespace toponav::exec
