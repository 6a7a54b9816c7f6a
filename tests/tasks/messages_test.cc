// Every channel message hashes every one of its fields: for each message type the test changes
// each field in turn and checks that the hash changes. The field count is taken from the type
// itself (aggregate initialization), so a field added to a message without a line here fails the
// test, and so does one left out of HashInto: replay verification cannot silently
// weaken.
#include "tasks/messages.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <vector>

#include "exec/hash.h"
#include "tasks/nav/nav_task.h"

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

TEST(MessageHash, BaseState) {
  ExpectEveryFieldHashed<BaseStateMsg>(
      {},
      {[](auto& m) { m.bumper = 1; }, [](auto& m) { m.wheel_drop = 1; },
       [](auto& m) { m.cliff = 1; }, [](auto& m) { m.buttons = 1; }, [](auto& m) { m.charger = 1; },
       [](auto& m) { m.battery_v = 15.0; }, [](auto& m) { m.frames_ok = 1; },
       [](auto& m) { m.checksum_errors = 1; }, [](auto& m) { m.connected = true; }});
}

TEST(MessageHash, Odometry) {
  ExpectEveryFieldHashed<OdometryMsg>(
      {}, {[](auto& m) { m.x_m = 1; }, [](auto& m) { m.y_m = 1; }, [](auto& m) { m.yaw_rad = 1; },
           [](auto& m) { m.v_mps = 1; }, [](auto& m) { m.omega_radps = 1; }});
}

TEST(MessageHash, Velocity) {
  ExpectEveryFieldHashed<VelocityMsg>(
      {}, {[](auto& m) { m.v_mps = 1; }, [](auto& m) { m.omega_radps = 1; },
           [](auto& m) { m.stop_reason = 1; }});
}

TEST(MessageHash, Health) {
  ExpectEveryFieldHashed<HealthMsg>(
      {}, {[](auto& m) { m.battery_percent = 1; }, [](auto& m) { m.base_frames_ok = 1; },
           [](auto& m) { m.base_checksum_errors = 1; }, [](auto& m) { m.distance_m = 1; },
           [](auto& m) { m.low_battery = true; }});
}

TEST(MessageHash, ScanHashesItsFieldsAndTheValidPoints) {
  ScanMsg base;
  base.count = 2;
  ExpectEveryFieldHashed<ScanMsg>(
      base, {[](auto& m) { m.count = 3; }, [](auto& m) { m.front_count = 1; },
             [](auto& m) { m.front_scans = 1; }, [](auto& m) { m.rear_scans = 1; },
             [](auto& m) { m.front_fresh = true; }, [](auto& m) { m.rear_fresh = true; },
             [](auto& m) { m.x_m[1] = 1.0f; }, [](auto& m) { m.y_m[1] = 1.0f; }});
  // Points beyond `count` are not part of the scan.
  ScanMsg stale = base;
  stale.x_m[5] = 9.0f;
  EXPECT_EQ(HashOf(stale), HashOf(base));
}

TEST(MessageHash, Panorama) {
  ExpectEveryFieldHashed<PanoramaMsg>(
      {}, {[](auto& m) { m.device_seq = 1; }, [](auto& m) { m.frames = 1; },
           [](auto& m) { m.gray[PanoramaMsg::kWidth] = 1; }});
}

TEST(MessageHash, PoseFix) {
  ExpectEveryFieldHashed<PoseFixMsg>(
      {}, {[](auto& m) { m.x_m = 1; }, [](auto& m) { m.y_m = 1; }, [](auto& m) { m.yaw_rad = 1; },
           [](auto& m) { m.covariance[8] = 1; }, [](auto& m) { m.node = 1; },
           [](auto& m) { m.quality = 1; }});
}

TEST(MessageHash, MapPose) {
  ExpectEveryFieldHashed<MapPoseMsg>(
      {},
      {[](auto& m) { m.x_m = 1; }, [](auto& m) { m.y_m = 1; }, [](auto& m) { m.yaw_rad = 1; },
       [](auto& m) { m.var_x = 1; }, [](auto& m) { m.var_y = 1; }, [](auto& m) { m.var_yaw = 1; },
       [](auto& m) { m.fused = 1; }, [](auto& m) { m.gated = 1; }, [](auto& m) { m.invalid = 1; },
       [](auto& m) { m.degraded = true; }, [](auto& m) { m.restarts = 1; }});
}

TEST(MessageHash, Route) {
  ExpectEveryFieldHashed<RouteMsg>({}, {[](auto& m) { m.id = 1; }, [](auto& m) { m.count = 1; },
                                        [](auto& m) { m.x_m[RouteMsg::kMaxGoals - 1] = 1; },
                                        [](auto& m) { m.y_m[RouteMsg::kMaxGoals - 1] = 1; },
                                        [](auto& m) { m.yaw_rad[RouteMsg::kMaxGoals - 1] = 1; }});
}

TEST(MessageHash, NavStatus) {
  ExpectEveryFieldHashed<NavStatusMsg>(
      {},
      {[](auto& m) { m.goal_index = 1; }, [](auto& m) { m.goals_total = 1; },
       [](auto& m) { m.arrived = 1; }, [](auto& m) { m.failed = 1; }, [](auto& m) { m.state = 1; },
       [](auto& m) { m.done = true; }, [](auto& m) { m.waypoint_x_m = 1; },
       [](auto& m) { m.waypoint_y_m = 1; }, [](auto& m) { m.waypoint_yaw_rad = 1; },
       [](auto& m) { m.obstacles = 1; }, [](auto& m) { m.goal_x_m = 1; },
       [](auto& m) { m.goal_y_m = 1; }, [](auto& m) { m.last_arrived = true; }});
}

TEST(MessageHash, Guide) {
  GuideMsg base;
  base.count = 1;  // the points hashed are the route's
  ExpectEveryFieldHashed<GuideMsg>(
      base,
      {[](auto& m) { m.goal_index = 1; }, [](auto& m) { m.route_id = 1; },
       [](auto& m) { m.search = 1; }, [](auto& m) { m.count = 2; }, [](auto& m) { m.x_m[0] = 1; },
       [](auto& m) { m.y_m[0] = 1; }, [](auto& m) { m.yaw_rad[0] = 1; }});
}

}  // namespace
}  // namespace toponav::tasks
