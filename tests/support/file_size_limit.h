// A disk that fills after N bytes, without root: the process's file-size limit (RLIMIT_FSIZE),
// under which every write past N bytes of a file fails with EFBIG as on a full disk (SIGXFSZ is
// ignored meanwhile, as `toponav sim` and `run` ignore it). Restored when the guard ends.
#pragma once

#include <sys/resource.h>

#include <csignal>
#include <cstdint>

namespace toponav::testing {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(uint64_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    saved_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, saved_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*saved_handler_)(int) = SIG_DFL;
};

}  // namespace toponav::testing
