#include "exec/app/ros/ros_bridge.h"
#include "exec/clock.h"

#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "exec/app/ros/ros_node.h"
#include "exec/spsc_queue.h"
#include "tasks/operator/operator_wire.h"

namespace toponav::app::bridge {
namespace {

// The inbound queue, read by the operator task as a device's bytes.
class InboundStream final : public exec::ByteStream {
 public:
  explicit InboundStream(exec::SpscByteQueue* queue) : queue_(queue) {}
  size_t Read(std::span<uint8_t> out) override {
    size_t n = 0;
    while (out.size() - n >= tasks::kOperatorFrameBytes) {  // whole commands only
      exec::SpscByteQueue::Header h;
      if (!queue_->Pop(&h, out.subspan(n))) break;
      n += h.size;
    }
    return n;
  }
  bool Write(std::span<const uint8_t>) override { return true; }

 private:
  exec::SpscByteQueue* queue_;
};

}  // namespace

struct RosBridge::Impl {
  BridgeOptions options;
  exec::SpscByteQueue out;
  exec::SpscByteQueue in;
  InboundStream in_stream{&in};
  RosNode node;
  std::thread thread;
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> published{0}, dropped_offline{0}, goals_in{0}, poses_in{0},
      velocities_in{0}, refused_in{0}, connects{0}, master_losses{0};
  std::atomic<bool> connected{false};
  uint32_t command_seq = 0;  // the spinner's thread only
  std::mutex latched_mutex;
  std::array<std::vector<uint8_t>, kTopicCount> latched;
  std::array<bool, kTopicCount> latched_dirty{};
  mutable std::mutex timings_mutex;
  std::vector<Timing> timings;
  int master_pid = -1;  // the bridge's thread only
  bool said_waiting = false;

  explicit Impl(const BridgeOptions& o)
      : options(o),
        out(o.out_slots, o.slot_bytes),
        in(o.in_slots, tasks::kOperatorFrameBytes),
        node([this](const InboundPose& p) { OnPose(p); }) {
    timings.reserve(kMaxTimings);  // never grown while running
  }

  // The spinner's thread: a goal, an initial pose (map frame) or a velocity becomes a command.
  void OnPose(const InboundPose& p) {
    using Kind = InboundPose::Kind;
    const bool velocity = p.kind == Kind::kVelocity;
    const char* topic = p.kind == Kind::kGoal          ? "/move_base_simple/goal"
                        : p.kind == Kind::kInitialPose ? "/initialpose"
                                                       : "/cmd_vel";
    const bool accepted = p.kind == Kind::kGoal          ? options.accept_goals
                          : p.kind == Kind::kInitialPose ? options.accept_initial_pose
                                                         : options.accept_cmd_vel;
    if (!accepted) {
      refused_in.fetch_add(1);
      spdlog::warn("ros: {} refused: {}", topic,
                   p.kind == Kind::kGoal ? "this run has no map to route on (give --map M)"
                                         : "this run does not localize on a map");
      return;
    }
    if (!velocity && !(p.frame_id.empty() || p.frame_id == "map" || p.frame_id == "/map")) {
      refused_in.fetch_add(1);
      spdlog::warn("ros: {} in frame '{}' refused: toponav takes poses in 'map'", topic,
                   p.frame_id);
      return;
    }
    tasks::OperatorCommand c;
    c.kind = p.kind == Kind::kGoal          ? tasks::OperatorKind::kGoal
             : p.kind == Kind::kInitialPose ? tasks::OperatorKind::kInitialPose
                                            : tasks::OperatorKind::kVelocity;
    c.seq = ++command_seq;
    c.x_m = p.x_m;
    c.y_m = p.y_m;
    c.yaw_rad = p.yaw_rad;
    c.var_x = p.var_x;
    c.var_y = p.var_y;
    c.var_yaw = p.var_yaw;
    const auto frame = tasks::EncodeOperatorCommand(c);
    if (!in.Push(static_cast<uint32_t>(c.kind), 0, exec::MonotonicNow().count(), frame)) {
      refused_in.fetch_add(1);
      return;
    }
    if (velocity) {
      velocities_in.fetch_add(1);
      return;
    }
    (p.kind == Kind::kGoal ? goals_in : poses_in).fetch_add(1);
    spdlog::info("ros: {} ({:.2f}, {:.2f}, {:.2f} rad) in map",
                 p.kind == Kind::kGoal ? "goal" : "initial pose", c.x_m, c.y_m, c.yaw_rad);
  }

  void PublishLatched() {
    std::lock_guard<std::mutex> lock(latched_mutex);
    for (size_t i = 0; i < kTopicCount; ++i) {
      if (!latched_dirty[i]) continue;
      latched_dirty[i] = false;
      node.Publish(static_cast<Topic>(i), latched[i].data(),
                   static_cast<uint32_t>(latched[i].size()));
      published.fetch_add(1);
    }
  }

  void Drain(std::vector<uint8_t>* buffer) {
    exec::SpscByteQueue::Header h;
    while (out.Pop(&h, *buffer)) {
      if (!node.registered() || h.tag >= kTopicCount) {
        dropped_offline.fetch_add(1);
        continue;
      }
      node.Publish(static_cast<Topic>(h.tag), buffer->data(), h.size);
      published.fetch_add(1);
      std::lock_guard<std::mutex> lock(timings_mutex);
      if (timings.size() < kMaxTimings)
        timings.push_back({h.tag, h.stamp_ns, h.mono_ns, exec::MonotonicNow().count()});
    }
  }

  // Looks for the master; registers with a master that is new or back.
  void CheckMaster() {
    const int pid = RosNode::MasterPid();
    if (pid < 0) {
      if (connects.load() == 0 && !said_waiting) {
        said_waiting = true;
        spdlog::warn(
            "ros: no master answers at {} yet; waiting for it (messages are dropped and "
            "counted until then)",
            RosNode::MasterUri());
      }
      if (connected.exchange(false)) {
        master_losses.fetch_add(1);
        spdlog::warn("ros: the master at {} does not answer; waiting for it", RosNode::MasterUri());
      }
      return;
    }
    if (connected.load() && pid == master_pid) return;
    node.Register(options.publish_clock, options.accept_cmd_vel);
    {
      std::lock_guard<std::mutex> lock(latched_mutex);
      for (size_t i = 0; i < kTopicCount; ++i) latched_dirty[i] = !latched[i].empty();
    }
    master_pid = pid;
    connected.store(true);
    if (connects.fetch_add(1) == 0) {
      spdlog::info("ros: connected to the master at {}", RosNode::MasterUri());
    } else {
      spdlog::info("ros: a master is back at {}: topics registered again", RosNode::MasterUri());
    }
  }

  void Loop() {
    std::vector<uint8_t> buffer(out.slot_bytes());
    int64_t next_check_ns = 0;
    while (!stop.load()) {
      if (exec::MonotonicNow().count() >= next_check_ns) {
        CheckMaster();
        next_check_ns =
            exec::MonotonicNow().count() + static_cast<int64_t>(options.check_period_s * 1e9);
      }
      // While the master is away, publishers keep the connections their subscribers made.
      if (node.registered()) PublishLatched();
      Drain(&buffer);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    Drain(&buffer);  // what the run sent last
    node.Unregister();
  }
};

RosBridge::RosBridge(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<RosBridge> RosBridge::Start(const BridgeOptions& options, exec::Status* status) {
  if (std::getenv("ROS_MASTER_URI") == nullptr) {
    *status = exec::Status::Error(
        "--ros: ROS_MASTER_URI is not set (export ROS_MASTER_URI=http://HOST:11311, where a "
        "master runs, and ROS_IP=this machine's address)");
    return nullptr;
  }
  if (std::getenv("ROS_LOG_DIR") == nullptr && std::getenv("ROS_HOME") == nullptr &&
      std::getenv("HOME") == nullptr) {
    *status = exec::Status::Error("--ros: set HOME, ROS_HOME or ROS_LOG_DIR (roscpp's log folder)");
    return nullptr;
  }
  std::string error;
  if (!RosNode::Init(options.node_name, &error)) {
    *status = exec::Status::Error("--ros: " + error);
    return nullptr;
  }
  auto impl = std::make_unique<Impl>(options);
  Impl* raw = impl.get();
  impl->thread = std::thread([raw] {
    // An ordinary thread whatever the caller's policy: the frames preempt it.
    sched_param param{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
    raw->Loop();
  });
  *status = exec::Status::Ok();
  return std::unique_ptr<RosBridge>(new RosBridge(std::move(impl)));
}

RosBridge::~RosBridge() { Stop(); }

void RosBridge::Stop() {
  if (impl_->stop.exchange(true)) return;
  if (impl_->thread.joinable()) impl_->thread.join();
  RosNode::Shutdown();  // no callback runs after this
}

bool RosBridge::Send(Topic topic, int64_t stamp_ns, std::span<const uint8_t> bytes) {
  return impl_->out.Push(static_cast<uint32_t>(topic), stamp_ns, exec::MonotonicNow().count(),
                         bytes);
}

void RosBridge::SetLatched(Topic topic, std::vector<uint8_t> bytes) {
  std::lock_guard<std::mutex> lock(impl_->latched_mutex);
  const size_t i = static_cast<size_t>(topic);
  impl_->latched[i] = std::move(bytes);
  impl_->latched_dirty[i] = true;
}

exec::ByteStream* RosBridge::operator_stream() { return &impl_->in_stream; }

BridgeStats RosBridge::stats() const {
  BridgeStats s;
  s.sent = impl_->out.pushed();
  s.published = impl_->published.load();
  s.dropped_full = impl_->out.dropped_full();
  s.dropped_oversize = impl_->out.dropped_oversize();
  s.dropped_offline = impl_->dropped_offline.load();
  s.goals_in = impl_->goals_in.load();
  s.poses_in = impl_->poses_in.load();
  s.velocities_in = impl_->velocities_in.load();
  s.refused_in = impl_->refused_in.load();
  s.connects = impl_->connects.load();
  s.master_losses = impl_->master_losses.load();
  s.connected = impl_->connected.load();
  return s;
}

std::vector<RosBridge::Timing> RosBridge::timings() const {
  std::lock_guard<std::mutex> lock(impl_->timings_mutex);
  return impl_->timings;
}

}  // namespace toponav::app::bridge
