#include "exec/channel.h"

namespace toponav::exec {

const char* ToString(StepStatus status) {
  switch (status) {
    case StepStatus::kOk:
      return "ok";
    case StepStatus::kNoInput:
      return "no_input";
    case StepStatus::kDegraded:
      return "degraded";
    case StepStatus::kFault:
      return "fault";
  }
  return "unknown";
}

void ChannelBus::Reorder() {
  ordered_.clear();
  for (auto& [name, channel] : channels_) {
    ordered_.push_back(channel.get());
  }
}

Status ChannelBus::Validate() const {
  std::string message;
  for (const std::string& error : errors_) {
    message += error + "\n";
  }
  for (const auto& [name, ends] : endpoints_) {
    if (ends.producer.empty()) {
      std::string readers;
      for (const std::string& consumer : ends.consumers) {
        readers += (readers.empty() ? "" : ", ") + consumer;
      }
      message += "channel '" + name + "' is read by " + readers + " but no task writes it\n";
    }
  }
  if (message.empty()) {
    return Status::Ok();
  }
  message.pop_back();
  return Status::Error("wiring error: " + message);
}

}  // namespace toponav::exec
