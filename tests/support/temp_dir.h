// A fresh, empty folder for one test under the system's temp folder, named after the process (so
// that ctest's parallel test processes never share one): /tmp/toponav_<pid>/<suite>/<name>.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace toponav::testing {

inline std::filesystem::path TempDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("toponav_" + std::to_string(getpid())) / suite / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace toponav::testing
