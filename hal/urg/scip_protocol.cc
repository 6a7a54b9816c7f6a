#include "hal/urg/scip_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace toponav::hal::urg {
namespace {

// VV, PP and II answer with "KEY:value;s" lines whose ';' is not summed. Data characters include
// ':' and ';', so only the command tells which kind of line it is.
bool HasKeyValueLines(std::string_view echo) {
  return echo.starts_with("VV") || echo.starts_with("PP") || echo.starts_with("II");
}

bool LooksLikeEcho(std::string_view echo) {
  return echo.size() >= 2 && echo[0] >= 'A' && echo[0] <= 'Z' && echo[1] >= 'A' && echo[1] <= 'Z';
}

// Checks the sum character of `line` and returns its payload (without sum, without ';').
bool StripSum(std::string_view line, bool key_value, std::string_view* payload) {
  if (line.empty()) return false;
  const char sum = line.back();
  std::string_view body = line.substr(0, line.size() - 1);
  if (key_value && line.size() >= 2 && line[line.size() - 2] == ';') {
    body = line.substr(0, line.size() - 2);
  }
  if (ScipSum(body) != sum) return false;
  *payload = body;
  return true;
}

}  // namespace

char ScipSum(std::string_view bytes) {
  unsigned sum = 0;
  for (char c : bytes) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

bool ScipDecode(std::string_view chars, uint32_t* value) {
  uint32_t v = 0;
  for (char c : chars) {
    const int d = static_cast<unsigned char>(c) - 0x30;
    if (d < 0 || d > 0x3F) return false;
    v = (v << 6) | static_cast<uint32_t>(d);
  }
  *value = v;
  return true;
}

void ScipEncode(uint32_t value, int width, std::string* out) {
  for (int i = width - 1; i >= 0; --i) {
    out->push_back(static_cast<char>(((value >> (6 * i)) & 0x3F) + 0x30));
  }
}

void AppendLineWithSum(std::string_view payload, std::string* out) {
  out->append(payload);
  out->push_back(ScipSum(payload));
  out->push_back('\n');
}

std::string ScipCommand(std::string_view symbol) { return std::string(symbol) + "\n"; }

std::string GdCommand(int start_step, int end_step, int cluster) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "GD%04d%04d%02d\n", start_step, end_step, cluster);
  return buf;
}

std::string MdCommand(int start_step, int end_step, int cluster, int interval, int scans) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "MD%04d%04d%02d%01d%02d\n", start_step, end_step, cluster,
                interval, scans);
  return buf;
}

ReplyParser::ReplyParser() { buffer_.reserve(2 * kMaxReply); }

void ReplyParser::Reset() {
  consumed_ += buffer_.size();
  buffer_.clear();
}

void ReplyParser::Discard(size_t n) {
  buffer_.erase(0, n);
  consumed_ += n;
}

void ReplyParser::Push(std::span<const uint8_t> bytes) {
  buffer_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (buffer_.size() > 2 * kMaxReply) {
    const size_t drop = buffer_.size() - kMaxReply;
    dropped_ += drop;
    Discard(drop);
  }
}

// Fills `out` from the reply in buffer_[0, end) (end is after the terminating empty line).
void ReplyParser::Finish(ScipReply* out, size_t end) {
  out->error = ScipReply::Error::kNone;
  out->offset = consumed_;
  out->echo.clear();
  out->status.clear();
  out->line_count = 0;
  size_t start = 0;
  int index = 0;
  while (start < end) {
    size_t lf = buffer_.find('\n', start);
    if (lf == std::string::npos || lf > end) lf = end;
    std::string_view line(buffer_.data() + start, lf - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    start = lf + 1;
    if (line.empty()) break;
    if (line.size() > kMaxLine) {
      out->error = ScipReply::Error::kFormat;
      continue;
    }
    if (index == 0) {
      out->echo.assign(line);
      if (!LooksLikeEcho(line)) out->error = ScipReply::Error::kEcho;
    } else {
      std::string_view payload;
      const bool key_value = index > 1 && HasKeyValueLines(out->echo);
      if (!StripSum(line, key_value, &payload)) {
        if (out->error == ScipReply::Error::kNone) out->error = ScipReply::Error::kSum;
        payload = line.substr(0, line.size() - 1);
      }
      if (index == 1) {
        out->status.assign(payload);
        if (out->status.size() != 2 && out->error == ScipReply::Error::kNone) {
          out->error = ScipReply::Error::kFormat;
        }
      } else {
        if (out->lines.size() <= out->line_count) out->lines.emplace_back();
        out->lines[out->line_count++].assign(payload);
      }
    }
    ++index;
  }
  if (index < 2 && out->error == ScipReply::Error::kNone) out->error = ScipReply::Error::kFormat;
  Discard(end);
}

bool ReplyParser::Next(ScipReply* out) {
  while (true) {
    // Skip stray line ends between replies.
    size_t skip = 0;
    while (skip < buffer_.size() && (buffer_[skip] == '\n' || buffer_[skip] == '\r')) ++skip;
    if (skip > 0) Discard(skip);
    if (buffer_.empty()) return false;
    // The reply ends at the first empty line: LF LF (or CRLF CRLF, LF CR LF).
    size_t end = std::string::npos;
    for (size_t i = buffer_.find('\n'); i != std::string::npos; i = buffer_.find('\n', i + 1)) {
      size_t j = i + 1;
      if (j < buffer_.size() && buffer_[j] == '\r') ++j;
      if (j < buffer_.size() && buffer_[j] == '\n') {
        end = j + 1;
        break;
      }
    }
    if (end == std::string::npos) {
      if (buffer_.size() > kMaxReply) {  // no end in sight: garbage
        out->error = ScipReply::Error::kFormat;
        out->offset = consumed_;
        Discard(buffer_.size());
        return true;
      }
      return false;
    }
    Finish(out, end);
    return true;
  }
}

bool DecodeScan(const ScipReply& reply, ScipScan* scan) {
  const std::string& e = reply.echo;
  if (e.size() < 12 || reply.line_count < 1) return false;
  scan->command = e.substr(0, 2);
  const bool three = scan->command == "GD" || scan->command == "MD";
  const bool two = scan->command == "GS" || scan->command == "MS";
  if (!three && !two) return false;
  int start = 0, end = 0, cluster = 0;
  if (std::sscanf(e.c_str() + 2, "%4d%4d%2d", &start, &end, &cluster) != 3) return false;
  if (start < 0 || end < start || end > 1440) return false;
  scan->start_step = start;
  scan->end_step = end;
  scan->cluster = std::max(cluster, 1);
  const std::string& time_line = reply.lines[0];
  if (time_line.size() != 4 || !ScipDecode(time_line, &scan->timestamp_ms)) return false;
  scan->joined.clear();
  for (size_t i = 1; i < reply.line_count; ++i) scan->joined.append(reply.lines[i]);
  const size_t width = three ? 3 : 2;
  const size_t expected = static_cast<size_t>((end - start) / scan->cluster + 1);
  if (scan->joined.size() != expected * width) return false;
  scan->values.resize(expected);
  for (size_t i = 0; i < expected; ++i) {
    if (!ScipDecode(std::string_view(scan->joined).substr(i * width, width), &scan->values[i])) {
      return false;
    }
  }
  return true;
}

float ScipRangeToMetres(uint32_t value_mm) {
  if (value_mm == 0) return std::numeric_limits<float>::infinity();
  if (value_mm < static_cast<uint32_t>(kUrgErrorBelow))
    return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(value_mm) * 1e-3F;
}

std::vector<std::pair<std::string, std::string>> DecodeKeyValues(const ScipReply& reply) {
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t i = 0; i < reply.line_count; ++i) {
    const std::string& l = reply.lines[i];
    const size_t colon = l.find(':');
    if (colon == std::string::npos) continue;
    out.emplace_back(l.substr(0, colon), l.substr(colon + 1));
  }
  return out;
}

}  // namespace toponav::hal::urg
