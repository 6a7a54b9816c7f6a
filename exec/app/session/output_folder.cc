#include "exec/app/session/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace toponav::app {
namespace {

std::string OwnerOf(const std::string& lock_path) {
  std::ifstream in(lock_path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? std::string("another process") : text;
}

// Opens and locks DIR/.toponav.lock; retries when the file was replaced between the open and the
// lock (a run that ended removes its lock file).
exec::Status Lock(const std::string& dir, const std::string& lock_path, int* fd_out) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      return exec::Status::Error(dir + ": cannot use the output folder: " + std::strerror(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      return exec::Status::Error(dir + ": in use by a run that has not ended (" +
                                 OwnerOf(lock_path) + "): give another --out, or wait for it");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      *fd_out = fd;
      return exec::Status::Ok();
    }
    ::close(fd);
  }
  return exec::Status::Error(dir + ": cannot lock the output folder");
}

// The earlier run's outputs present in `dir`, removed when `overwrite`.
exec::Status CheckEarlierOutputs(const std::string& dir, const OutputFolder::Options& o) {
  std::string present;
  for (const std::string& name : o.outputs) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::path(dir) / name;
    if (!std::filesystem::exists(std::filesystem::symlink_status(p, ec))) continue;
    if (o.overwrite) {
      std::filesystem::remove(p, ec);
      if (ec)
        return exec::Status::Error(p.string() + ": cannot remove (--overwrite): " + ec.message());
      continue;
    }
    present += (present.empty() ? "" : ", ") + name;
  }
  if (present.empty()) return exec::Status::Ok();
  return exec::Status::Error(dir + ": holds an earlier run's outputs (" + present +
                             "): give another --out, or --overwrite to clear them first");
}

}  // namespace

std::vector<std::string> RunOutputs() {
  return {"summary.json", "run.bag",           "run.bag.active", "run.png",
          "map.png",      "explored_map.json", "panorama.png",   "ros_timing.csv"};
}

std::string CommandLine(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i > 0 ? " " : "") + std::string(argv[i]);
  return line;
}

exec::Status OutputFolder::Claim(const std::string& path, const Options& options,
                                 std::unique_ptr<OutputFolder>* out) {
  if (path.empty())
    return exec::Status::Error("the output folder's name (--out, or emulate's --dir) is empty");
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) return exec::Status::Error(path + ": cannot create the output folder: " + ec.message());
  const std::string lock_path = (std::filesystem::path(path) / kLockName).string();
  int fd = -1;
  if (exec::Status s = Lock(path, lock_path, &fd); !s.ok()) return s;
  if (exec::Status s = CheckEarlierOutputs(path, options); !s.ok()) {
    ::unlink(lock_path.c_str());  // still held: the folder is left as it was found
    ::close(fd);
    return s;
  }
  const std::string owner = "pid " + std::to_string(::getpid()) + ": " + options.command + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, owner.data(), owner.size(), 0) < 0) {
    const std::string why = std::strerror(errno);
    ::unlink(lock_path.c_str());
    ::close(fd);
    return exec::Status::Error(path + ": cannot write into the output folder: " + why);
  }
  out->reset(new OutputFolder(fd, lock_path));
  return exec::Status::Ok();
}

OutputFolder::~OutputFolder() {
  ::unlink(lock_path_.c_str());  // while still held: no other run can have it yet
  ::close(fd_);
}

}  // namespace toponav::app
