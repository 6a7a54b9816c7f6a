// The bridge to a ROS 1 master (`--ros` on sim, run and replay): toponav stays one real-time
// binary, and RViz, rostopic, rqt and other nodes, on this machine or others, see its scans,
// odometry, TF, maps, topological map, route and health, and give it goals and initial poses.
//
// It never touches the real-time path. The frame thread hands serialized messages to Send(),
// which copies them into a bounded lock-free queue (exec/spsc_queue.h) and returns; the bridge's
// own thread publishes them with roscpp. A full queue drops the message and counts it. Incoming
// goals (/move_base_simple/goal) and initial poses (/initialpose) are turned into operator
// commands (tasks/operator/operator_wire.h) and queued the other way; the executive reads them as
// the bytes of a device (operator_stream()), so the recorder keeps them and replay reproduces the
// run. The thread checks the master every check_period_s: a missing master is waited for, a
// master that went away and came back (a new process) gets every topic registered again.
//
// roscpp itself is behind ros_node.h (compiled as C++17).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "exec/app/ros/ros_node.h"
#include "exec/byte_stream.h"
#include "exec/status.h"

namespace toponav::app::bridge {

struct BridgeOptions {
  std::string node_name = "toponav";
  bool accept_goals = true;         // /move_base_simple/goal (needs a map to route on)
  bool accept_initial_pose = true;  // /initialpose (needs localization)
  bool accept_cmd_vel = false;      // /cmd_vel (ros.accept_cmd_vel)
  bool publish_clock = false;
  double check_period_s = 0.5;  // how often the master is looked for
  size_t out_slots = 256;
  size_t slot_bytes = 32 * 1024;
  size_t in_slots = 64;
};

// Counters, readable from any thread.
struct BridgeStats {
  uint64_t sent = 0;              // messages queued by the frame thread
  uint64_t published = 0;         // handed to roscpp
  uint64_t dropped_full = 0;      // the outbound queue was full
  uint64_t dropped_oversize = 0;  // a message larger than a slot
  uint64_t dropped_offline = 0;   // no master: discarded
  uint64_t goals_in = 0, poses_in = 0, velocities_in = 0;
  uint64_t refused_in = 0;  // wrong frame, not accepted on this run, or the inbound queue full
  uint64_t connects = 0;    // registrations with a master (1 + reconnections)
  uint64_t master_losses = 0;
  bool connected = false;
};

class RosBridge {
 public:
  // Initializes roscpp (ROS_MASTER_URI and ROS_IP from the environment) and starts the bridge's
  // thread. Null with *status set when the environment cannot work (ROS_MASTER_URI unset, no
  // HOME, ROS_HOME or ROS_LOG_DIR for roscpp's logs). A master need not be running yet.
  static std::unique_ptr<RosBridge> Start(const BridgeOptions& options, exec::Status* status);
  ~RosBridge();  // Stop()
  // Publishes what is queued, unregisters and stops the thread and roscpp; the counters stay.
  void Stop();
  RosBridge(const RosBridge&) = delete;
  RosBridge& operator=(const RosBridge&) = delete;

  // Frame thread: queues one serialized message of `topic`'s type (TopicType) stamped `stamp_ns`.
  // Never blocks or allocates; false when dropped.
  bool Send(Topic topic, int64_t stamp_ns, std::span<const uint8_t> bytes);
  // Any thread (not the frame loop): the latched message of a latched topic (kTfStatic, kMap,
  // kTopomap), published now and to every later subscriber.
  void SetLatched(Topic topic, std::vector<uint8_t> bytes);
  // The operator commands that came in, as a byte stream for the operator task.
  exec::ByteStream* operator_stream();

  BridgeStats stats() const;
  // Per message: topic, stamp, when it was queued and when roscpp had it (CLOCK_MONOTONIC ns):
  // the latency figures (docs/benchmarks/ros.md). Kept for the first kMaxTimings messages.
  struct Timing {
    uint32_t topic;
    int64_t stamp_ns, queued_ns, published_ns;
  };
  static constexpr size_t kMaxTimings = 100'000;  // allocated at start (3.2 MB)
  std::vector<Timing> timings() const;

  struct Impl;

 private:
  explicit RosBridge(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace toponav::app::bridge
