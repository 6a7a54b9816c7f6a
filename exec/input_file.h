// Input files are untrusted: before a loader opens one, refuse what cannot be read as a file,
// with a message naming it (a directory opens as a stream on Linux and then fails mid-read).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include "exec/status.h"

namespace toponav::exec {

// Ok for an existing path that is not a directory; `what` names the file's role ("config",
// "scenario", "graph", ...).
inline Status CheckInputFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    return Status::Error(path + ": cannot read " + what + ": no such file");
  }
  if (std::filesystem::is_directory(st)) {
    return Status::Error(path + ": cannot read " + what + ": is a directory");
  }
  return Status::Ok();
}

}  // namespace toponav::exec
