// Input files are untrusted: before a loader opens one, refuse what cannot be read as a file,
// with a message naming it (a directory opens as a stream on Linux and then fails mid-read).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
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

// Ok for text without NUL bytes. YAML forbids them, and the parser stops at the first one, so
// random bytes such as "#\0..." would otherwise read as an empty, valid document.
inline Status CheckNoNulBytes(std::string_view text, const std::string& name) {
  const size_t at = text.find('\0');
  if (at == std::string_view::npos) return Status::Ok();
  return Status::Error(name + ": byte " + std::to_string(at) + " is NUL: not a text file");
}

// Reads the text file at `path` (a `what` file) into *text: refused, naming the file, when it is
// missing, a directory, unreadable or holds a NUL byte (named by its offset).
inline Status ReadTextFile(const std::string& path, const std::string& what, std::string* text) {
  if (Status s = CheckInputFile(path, what); !s.ok()) return s;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot read " + what);
  text->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) return Status::Error(path + ": cannot read " + what);
  return CheckNoNulBytes(*text, path);
}

}  // namespace toponav::exec
