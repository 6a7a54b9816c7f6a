// The stack's data flow, read from its wiring: the channels each present task really provides
// and subscribes (exec::ChannelBus records every Provide and Subscribe a task's Wire() makes),
// with the tasks at the other end and the devices it touches. `toponav check-config --describe`
// prints it for a config and a session; docs/architecture.md's table is its union over the
// shapes the stack runs in (tested to match).
#pragma once

#include <string>
#include <vector>

#include "exec/app/stack/task_table.h"

namespace toponav::app {

struct ChannelLink {
  std::string channel;
  std::string type;                // tasks/channels.h's name for the message type
  std::vector<std::string> tasks;  // the other ends: the writer of a subscription, the readers
};

struct RowFlow {
  const TaskRow* row = nullptr;
  exec::TaskSpec spec;  // after the config's overrides
  std::vector<ChannelLink> subscribes, provides;
};

// Makes every present row's task (placeholder devices, an empty map), wires them on a bus of
// their own and reads the bus back; the wiring's error (a channel read that nobody writes, two
// writers) is returned as the executive would refuse it. `table` is TaskTableFor(shape) with
// the config's overrides applied.
exec::Status DescribeFlow(const Config& config, const StackShape& shape,
                          const std::vector<exec::TaskSpec>& table, std::vector<RowFlow>* flow);

// The shapes the stack runs in, together presenting every row: a map run with the camera, the
// ROS bridge and the global start; an exploration; each drive row.
std::vector<StackShape> RepresentativeShapes();
// Every row, each with the union of its links over RepresentativeShapes() (default config).
exec::Status DescribeEveryRow(std::vector<RowFlow>* flow);

// One block per task: "base_rx  20 ms  in: Kobuki feedback" then "  provides odom -> ..." and
// "  subscribes scan <- laser" lines.
std::string FormatFlow(const std::vector<RowFlow>& flow);
// The markdown table of docs/architecture.md: task, when, period, offset, budget, criticality,
// overload, devices, subscribes (with the writer), provides.
std::string FormatFlowTable(const std::vector<RowFlow>& flow);

}  // namespace toponav::app
