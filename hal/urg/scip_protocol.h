// SCIP 2.0, the URG-04LX's protocol (../shared/docs/protocols.md section 2).
//
// A reply is the echo of the command, a status line `ss` + sum, data lines of at most 64
// characters + sum, then an empty line. The sum of a line is ((sum of its bytes) & 0x3F) + 0x30,
// not counting the sum character itself nor, on `KEY:value;s` lines, the `;`. Values are 6-bit
// characters + 0x30, MSB first, in groups of 2, 3 or 4, split across 64-character lines: strip
// each line's sum, concatenate, then decode.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace toponav::hal::urg {

inline constexpr int kUrgFirstStep = 44;
inline constexpr int kUrgLastStep = 725;
inline constexpr int kUrgFrontStep = 384;
inline constexpr int kUrgStepsPerRev = 1024;
inline constexpr double kUrgStepTimeS = 0.1 / 1024.0;  // 97.66 us per step
inline constexpr int kUrgErrorBelow = 20;              // values below are error codes

char ScipSum(std::string_view bytes);
// Value of a 2-, 3- or 4-character group; false if a character is outside 0x30..0x6F.
bool ScipDecode(std::string_view chars, uint32_t* value);
// Appends `value` as `width` characters.
void ScipEncode(uint32_t value, int width, std::string* out);
// Appends `payload` + its sum + LF (a data or status line).
void AppendLineWithSum(std::string_view payload, std::string* out);

// Command builders (each ends in LF).
std::string ScipCommand(std::string_view symbol);  // "SCIP2.0", "VV", "PP", "II", "BM", ...
std::string GdCommand(int start_step, int end_step, int cluster);
std::string MdCommand(int start_step, int end_step, int cluster, int interval, int scans);

// One reply as split by ReplyParser, sums already checked.
struct ScipReply {
  enum class Error { kNone, kSum, kEcho, kFormat };
  Error error = Error::kNone;
  uint64_t offset = 0;  // stream offset of the echo's first byte
  std::string echo;     // the command as echoed
  std::string status;   // two characters, e.g. "00", "99", "0E"
  // Following lines, sums stripped: lines[0..line_count). Strings are reused between replies,
  // so a steady stream of scans does not allocate.
  std::vector<std::string> lines;
  size_t line_count = 0;
};

// Splits a byte stream into replies at the empty line. Accepts CR or CRLF line ends. Lines over
// 128 bytes or replies over 64 KiB are format errors (the parser then resumes after them).
class ReplyParser {
 public:
  static constexpr size_t kMaxLine = 128;
  static constexpr size_t kMaxReply = 1 << 16;

  ReplyParser();
  // Appends bytes; beyond kMaxReply unparsed bytes the oldest are dropped as a format error.
  void Push(std::span<const uint8_t> bytes);
  // The next complete reply, if any.
  bool Next(ScipReply* out);
  void Reset();
  uint64_t dropped_bytes() const { return dropped_; }

 private:
  void Finish(ScipReply* out, size_t end);
  void Discard(size_t n);

  std::string buffer_;
  uint64_t consumed_ = 0;  // stream offset of buffer_[0]
  uint64_t dropped_ = 0;
};

// Decodes the data of a GD/GS/MD/MS reply: the timestamp line, then the ranges.
struct ScipScan {
  std::string command;  // "GD", "MD", ...
  int start_step = 0;
  int end_step = 0;
  int cluster = 1;
  uint32_t timestamp_ms = 0;
  std::vector<uint32_t> values;  // as the device sent them (error codes included); reused
  std::string joined;            // scratch: the data lines concatenated; reused
};
bool DecodeScan(const ScipReply& reply, ScipScan* scan);

// Maps a device value to metres: < 20 is an error code (0: nothing within range -> +inf;
// others -> NaN), never 0.0.
float ScipRangeToMetres(uint32_t value_mm);

// Parses `KEY:value` lines (VV, PP, II) into pairs.
std::vector<std::pair<std::string, std::string>> DecodeKeyValues(const ScipReply& reply);

}  // namespace toponav::hal::urg
