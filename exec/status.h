// A small result type for Init-time work that may fail with a message (style.md: handlers return
// a status instead of throwing). Fixed-rate Step functions return StepStatus instead.
#pragma once

#include <string>
#include <utility>

namespace toponav::exec {

class [[nodiscard]] Status {
 public:
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return !failed_; }
  const std::string& message() const { return message_; }

 private:
  Status() = default;
  explicit Status(std::string message) : failed_(true), message_(std::move(message)) {}
  bool failed_ = false;
  std::string message_;
};

// What one release of a fixed-rate task reports. Never thrown; counted in the statistics.
enum class StepStatus : unsigned char { kOk, kNoInput, kDegraded, kFault };

const char* ToString(StepStatus status);

}  // namespace toponav::exec
