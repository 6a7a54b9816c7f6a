// Line-oriented parsing helpers for the dataset readers: whitespace-separated fields parsed with
// std::from_chars, and errors that name the file and the line.
#pragma once

#include <charconv>
#include <string>
#include <string_view>

#include "exec/status.h"

namespace toponav::app::datasets {

// `text` fit for a message: at most 24 characters, anything but printable ASCII as \xNN (a
// binary file given as a text file must not write raw bytes to the terminal).
inline std::string Printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < text.size() && i < 24; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  if (text.size() > 24) out += "...";
  return out;
}

inline exec::Status LineError(const std::string& file, int line, const std::string& what) {
  return exec::Status::Error(file + ":" + std::to_string(line) + ": " + what);
}

// The whitespace-separated fields of one line, parsed with std::from_chars (the .gr of a
// million-node graph has 14 million lines; a stream per line would take most of the load).
class Fields {
 public:
  explicit Fields(std::string_view line) : rest_(line) {}
  bool Word(std::string_view* out) {
    Skip();
    const size_t end = rest_.find_first_of(" \t\r");
    *out = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end);
    return !out->empty();
  }
  template <typename T>
  bool Number(T* out) {
    Skip();
    const auto [ptr, ec] = std::from_chars(rest_.data(), rest_.data() + rest_.size(), *out);
    if (ec != std::errc() || (ptr != rest_.data() + rest_.size() && !IsSpace(*ptr))) return false;
    rest_.remove_prefix(static_cast<size_t>(ptr - rest_.data()));
    return true;
  }
  bool AtEnd() {
    Skip();
    return rest_.empty();
  }

 private:
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  void Skip() {
    while (!rest_.empty() && IsSpace(rest_.front())) rest_.remove_prefix(1);
  }
  std::string_view rest_;
};

}  // namespace toponav::app::datasets
