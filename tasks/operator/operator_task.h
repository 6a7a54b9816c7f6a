// operator: takes the operator's commands (operator_wire.h) from their byte stream (the ROS
// bridge's inbound queue on the robot and in simulation, the log in replay) and publishes the
// latest goal and initial pose for the planner and the EKF.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    the operator stream (bytes; untrusted)
//   outputs   operator (OperatorMsg)
//   checks    a command whose numbers are not finite, whose position is farther than
//             kMaxRange_m from the map origin, whose variance is negative or above kMaxVariance,
//             or a velocity beyond kMaxSpeed_mps or kMaxTurn_radps is refused and counted; so is
//             a frame the decoder refuses. (The safety task limits what it lets through.)
// Step reads at most kMaxReads buffers of two frames and allocates nothing.
#pragma once

#include <array>

#include "exec/byte_stream.h"
#include "exec/task.h"
#include "tasks/messages.h"
#include "tasks/operator/operator_wire.h"

namespace toponav::tasks {

class OperatorTask final : public exec::Task {
 public:
  static constexpr double kMaxRange_m = 1e4;
  static constexpr double kMaxVariance = 1e4;
  static constexpr int kMaxReads = 4;
  static constexpr double kMaxSpeed_mps = 2.0;
  static constexpr double kMaxTurn_radps = 10.0;

  explicit OperatorTask(exec::ByteStream* port) : port_(port) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  const OperatorMsg& last() const { return msg_; }

 private:
  bool Valid(const OperatorCommand& c) const;
  void Accept(const OperatorCommand& c, exec::Duration now);

  exec::ByteStream* port_;
  OperatorDecoder decoder_;
  std::array<uint8_t, 2 * kOperatorFrameBytes> buffer_{};
  exec::Writer<OperatorMsg> out_;
  OperatorMsg msg_;
};

}  // namespace toponav::tasks
