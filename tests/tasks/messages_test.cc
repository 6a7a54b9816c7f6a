// Every channel message hashes every one of its fields: for each channel in tasks/channels.h the
// test changes each field of its message type in turn and checks that the hash changes. The field
// count is taken from the type itself (aggregate initialization), so a field added to a message
// without a line here fails the test, and so does one left out of HashInto: replay verification
// cannot silently weaken.
#include "tasks/channels.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <vector>

#include "exec/hash.h"

namespace toponav::tasks {
namespace {

// Converts to any member type; used only in unevaluated aggregate initialization.
struct AnyField {
  template <typename T>
  operator T() const;  // NOLINT(google-explicit-constructor)
};

// The number of fields of aggregate T: the largest N for which T{AnyField x N} is valid.
template <typename T, typename... Fields>
constexpr size_t FieldCount() {
  if constexpr (requires { T{Fields{}..., AnyField{}}; }) {
    return FieldCount<T, Fields..., AnyField>();
  } else {
    return sizeof...(Fields);
  }
}

template <typename T>
uint64_t HashOf(const T& m) {
  exec::Hasher h;
  m.HashInto(h);
  return h.digest();
}

template <typename T>
using Mutators = std::vector<std::function<void(T&)>>;

// Applies each mutator to a copy of `base` and expects a different hash every time.
template <typename T>
void ExpectEveryFieldHashed(const T& base, const Mutators<T>& mutators) {
  ASSERT_EQ(mutators.size(), FieldCount<T>()) << "one mutator per field";
  const uint64_t h0 = HashOf(base);
  for (size_t i = 0; i < mutators.size(); ++i) {
    T changed = base;
    mutators[i](changed);
    EXPECT_NE(HashOf(changed), h0) << "field " << i << " is not hashed";
  }
}

static_assert(FieldCount<OdometryMsg>() == 5);

// One mutator per field of each message type; a type without a specialization does not build.
template <typename T>
Mutators<T> MutatorsFor();
// The message the mutators change (a default one unless a field needs a value first).
template <typename T>
T BaseFor() {
  return T{};
}

template <>
Mutators<BaseStateMsg> MutatorsFor() {
  return {[](auto& m) { m.bumper = 1; },      [](auto& m) { m.wheel_drop = 1; },
          [](auto& m) { m.cliff = 1; },       [](auto& m) { m.buttons = 1; },
          [](auto& m) { m.charger = 1; },     [](auto& m) { m.battery_v = 15.0; },
          [](auto& m) { m.frames_ok = 1; },   [](auto& m) { m.checksum_errors = 1; },
          [](auto& m) { m.connected = true; }};
}

template <>
Mutators<OdometryMsg> MutatorsFor() {
  return {[](auto& m) { m.x_m = 1; }, [](auto& m) { m.y_m = 1; }, [](auto& m) { m.yaw_rad = 1; },
          [](auto& m) { m.v_mps = 1; }, [](auto& m) { m.omega_radps = 1; }};
}

template <>
Mutators<VelocityMsg> MutatorsFor() {
  return {[](auto& m) { m.v_mps = 1; }, [](auto& m) { m.omega_radps = 1; },
          [](auto& m) { m.stop_reason = 1; }};
}

template <>
Mutators<HealthMsg> MutatorsFor() {
  return {[](auto& m) { m.battery_percent = 1; }, [](auto& m) { m.base_frames_ok = 1; },
          [](auto& m) { m.base_checksum_errors = 1; }, [](auto& m) { m.distance_m = 1; },
          [](auto& m) { m.low_battery = true; }};
}

template <>
ScanMsg BaseFor() {
  ScanMsg base;
  base.count = 2;
  return base;
}
template <>
Mutators<ScanMsg> MutatorsFor() {
  return {[](auto& m) { m.count = 3; },          [](auto& m) { m.front_count = 1; },
          [](auto& m) { m.front_scans = 1; },    [](auto& m) { m.rear_scans = 1; },
          [](auto& m) { m.front_fresh = true; }, [](auto& m) { m.rear_fresh = true; },
          [](auto& m) { m.x_m[1] = 1.0f; },      [](auto& m) { m.y_m[1] = 1.0f; }};
}

template <>
Mutators<PanoramaMsg> MutatorsFor() {
  return {[](auto& m) { m.device_seq = 1; }, [](auto& m) { m.frames = 1; },
          [](auto& m) { m.gray[PanoramaMsg::kWidth] = 1; }};
}

template <>
Mutators<PoseFixMsg> MutatorsFor() {
  return {[](auto& m) { m.x_m = 1; },     [](auto& m) { m.y_m = 1; },
          [](auto& m) { m.yaw_rad = 1; }, [](auto& m) { m.covariance[8] = 1; },
          [](auto& m) { m.node = 1; },    [](auto& m) { m.quality = 1; }};
}

template <>
Mutators<MapPoseMsg> MutatorsFor() {
  return {[](auto& m) { m.x_m = 1; },     [](auto& m) { m.y_m = 1; },
          [](auto& m) { m.yaw_rad = 1; }, [](auto& m) { m.var_x = 1; },
          [](auto& m) { m.var_y = 1; },   [](auto& m) { m.var_yaw = 1; },
          [](auto& m) { m.fused = 1; },   [](auto& m) { m.gated = 1; },
          [](auto& m) { m.invalid = 1; }, [](auto& m) { m.degraded = true; },
          [](auto& m) { m.restarts = 1; }};
}

template <>
Mutators<RouteMsg> MutatorsFor() {
  return {[](auto& m) { m.id = 1; }, [](auto& m) { m.count = 1; },
          [](auto& m) { m.x_m[RouteMsg::kMaxGoals - 1] = 1; },
          [](auto& m) { m.y_m[RouteMsg::kMaxGoals - 1] = 1; },
          [](auto& m) { m.yaw_rad[RouteMsg::kMaxGoals - 1] = 1; }};
}

template <>
Mutators<NavStatusMsg> MutatorsFor() {
  return {[](auto& m) { m.goal_index = 1; },
          [](auto& m) { m.goals_total = 1; },
          [](auto& m) { m.arrived = 1; },
          [](auto& m) { m.failed = 1; },
          [](auto& m) { m.state = 1; },
          [](auto& m) { m.done = true; },
          [](auto& m) { m.waypoint_x_m = 1; },
          [](auto& m) { m.waypoint_y_m = 1; },
          [](auto& m) { m.waypoint_yaw_rad = 1; },
          [](auto& m) { m.obstacles = 1; },
          [](auto& m) { m.goal_x_m = 1; },
          [](auto& m) { m.goal_y_m = 1; },
          [](auto& m) { m.last_arrived = true; }};
}

template <>
GuideMsg BaseFor() {
  GuideMsg base;
  base.count = 1;  // the points hashed are the route's
  return base;
}
template <>
Mutators<GuideMsg> MutatorsFor() {
  return {[](auto& m) { m.goal_index = 1; }, [](auto& m) { m.route_id = 1; },
          [](auto& m) { m.search = 1; },     [](auto& m) { m.count = 2; },
          [](auto& m) { m.x_m[0] = 1; },     [](auto& m) { m.y_m[0] = 1; },
          [](auto& m) { m.yaw_rad[0] = 1; }};
}

template <>
Mutators<GlobalStartMsg> MutatorsFor() {
  return {[](auto& m) { m.state = 1; },
          [](auto& m) { m.final = true; },
          [](auto& m) { m.attempts = 1; },
          [](auto& m) { m.x_m = 1; },
          [](auto& m) { m.y_m = 1; },
          [](auto& m) { m.yaw_rad = 1; },
          [](auto& m) { m.covariance[4] = 1; },
          [](auto& m) { m.best_node = 1; },
          [](auto& m) { m.best_score = 1; },
          [](auto& m) { m.runner_up_x_m = 1; },
          [](auto& m) { m.runner_up_y_m = 1; },
          [](auto& m) { m.runner_up_yaw_rad = 1; },
          [](auto& m) { m.runner_up_node = 1; },
          [](auto& m) { m.runner_up_score = 1; },
          [](auto& m) { m.candidates = 1; },
          [](auto& m) { m.accepted = 1; }};
}

template <>
Mutators<OperatorMsg> MutatorsFor() {
  return {[](auto& m) { m.goals = 1; },          [](auto& m) { m.goal_x_m = 1; },
          [](auto& m) { m.goal_y_m = 1; },       [](auto& m) { m.goal_yaw_rad = 1; },
          [](auto& m) { m.poses = 1; },          [](auto& m) { m.pose_x_m = 1; },
          [](auto& m) { m.pose_y_m = 1; },       [](auto& m) { m.pose_yaw_rad = 1; },
          [](auto& m) { m.pose_var_x = 1; },     [](auto& m) { m.pose_var_y = 1; },
          [](auto& m) { m.pose_var_yaw = 1; },   [](auto& m) { m.velocities = 1; },
          [](auto& m) { m.cmd_v_mps = 1; },      [](auto& m) { m.cmd_omega_radps = 1; },
          [](auto& m) { m.velocity_at_ns = 1; }, [](auto& m) { m.refused = 1; },
          [](auto& m) { m.bad_frames = 1; }};
}

template <>
Mutators<ExploreStatusMsg> MutatorsFor() {
  return {[](auto& m) { m.method = 1; },
          [](auto& m) { m.state = 1; },
          [](auto& m) { m.end = 1; },
          [](auto& m) { m.finished = true; },
          [](auto& m) { m.bases = 1; },
          [](auto& m) { m.nodes = 1; },
          [](auto& m) { m.unexplored = 1; },
          [](auto& m) { m.route_id = 1; },
          [](auto& m) { m.goal_x_m = 1; },
          [](auto& m) { m.goal_y_m = 1; },
          [](auto& m) { m.node_x_m = 1; },
          [](auto& m) { m.node_y_m = 1; },
          [](auto& m) { m.node_yaw_rad = 1; },
          [](auto& m) { m.fault_steps = 1; },
          [](auto& m) { m.loop_closures = 1; },
          [](auto& m) { m.optimizations = 1; },
          [](auto& m) { m.frames = 1; },
          [](auto& m) { m.places = 1; },
          [](auto& m) { m.place_levels = 1; },
          [](auto& m) { m.places_detected = 1; },
          [](auto& m) { m.places_recognized = 1; },
          [](auto& m) { m.nodes_placed = 1; },
          [](auto& m) { m.places_digest = 1; }};
}

// Every channel's message type (tasks/channels.h), each field in turn.
TEST(MessageHash, EveryChannelsMessageHashesEveryField) {
  size_t channels = 0;
  ForEachChannel([&](const auto& def) {
    using T = typename std::decay_t<decltype(def)>::Message;
    SCOPED_TRACE(def.name);
    ExpectEveryFieldHashed<T>(BaseFor<T>(), MutatorsFor<T>());
    ++channels;
  });
  EXPECT_EQ(channels, 16u);
}

TEST(MessageHash, AScansPointsBeyondItsCountAreNotPartOfIt) {
  const ScanMsg base = BaseFor<ScanMsg>();
  ScanMsg stale = base;
  stale.x_m[5] = 9.0f;
  EXPECT_EQ(HashOf(stale), HashOf(base));
}

}  // namespace
}  // namespace toponav::tasks
