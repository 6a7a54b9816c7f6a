// A run's output folder (`--out DIR`), claimed for the run's whole life so that no two runs can
// write into one folder and no run can mix its files with an earlier run's:
//   - the folder is created if needed, and locked (flock on DIR/.toponav.lock, which holds the
//     owner's pid and command line; the kernel drops the lock when the process dies, however it
//     dies, so a crashed run never leaves the folder locked);
//   - a folder locked by a live run is refused, naming that run;
//   - a folder that holds an earlier run's outputs (kRunOutputs) is refused unless `overwrite`,
//     which removes those files (and nothing else) first.
// Every refusal is bad input: the message names the folder, the other run or the files, and what
// to do.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "exec/status.h"

namespace toponav::app {

// The files a sim or robot run writes into its folder (the bag under both its names).
std::vector<std::string> RunOutputs();

class OutputFolder {
 public:
  struct Options {
    bool overwrite = false;
    std::string command;               // written into the lock, shown to a refused run
    std::vector<std::string> outputs;  // names refused (or cleared) when present
  };
  // Claims `path`. On success *out holds the claim until it is destroyed.
  static exec::Status Claim(const std::string& path, const Options& options,
                            std::unique_ptr<OutputFolder>* out);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  static constexpr const char* kLockName = ".toponav.lock";

 private:
  OutputFolder(int fd, std::string lock_path) : fd_(fd), lock_path_(std::move(lock_path)) {}
  int fd_;
  std::string lock_path_;
};

// The process's command line, as the lock shows it ("toponav sim --out d ...").
std::string CommandLine(int argc, char** argv);

}  // namespace toponav::app
