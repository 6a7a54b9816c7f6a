// Every channel of the robot stack, its name and its message type, in one list. The wiring's
// description (exec/app/stack/data_flow.h) names types from it, a test checks that every
// channel a stack wires is in it with its type, and the message-hash test iterates it, so that
// every message type is covered.
#pragma once

#include <string_view>
#include <tuple>
#include <type_traits>
#include <typeinfo>

#include "tasks/explore/explore_messages.h"
#include "tasks/messages.h"
#include "tasks/nav/nav_messages.h"

namespace toponav::tasks {

template <class T>
struct ChannelDef {
  using Message = T;
  const char* name;
  const char* type;  // the message type's name, for people
};

// In the order data flows: sensing, localization, decisions, commands, health.
inline constexpr std::tuple kChannels{
    ChannelDef<BaseStateMsg>{kChannelBaseState, "BaseStateMsg"},
    ChannelDef<OdometryMsg>{kChannelOdom, "OdometryMsg"},
    ChannelDef<OperatorMsg>{kChannelOperator, "OperatorMsg"},
    ChannelDef<ScanMsg>{kChannelScan, "ScanMsg"},
    ChannelDef<PanoramaMsg>{kChannelPanorama, "PanoramaMsg"},
    ChannelDef<PoseFixMsg>{kChannelLaserFix, "PoseFixMsg"},
    ChannelDef<PoseFixMsg>{kChannelCameraFix, "PoseFixMsg"},
    ChannelDef<GlobalStartMsg>{kChannelGlobalStart, "GlobalStartMsg"},
    ChannelDef<MapPoseMsg>{kChannelMapPose, "MapPoseMsg"},
    ChannelDef<RouteMsg>{kChannelRoute, "RouteMsg"},
    ChannelDef<GuideMsg>{kChannelGuide, "GuideMsg"},
    ChannelDef<ExploreStatusMsg>{kChannelExplore, "ExploreStatusMsg"},
    ChannelDef<NavStatusMsg>{kChannelNav, "NavStatusMsg"},
    ChannelDef<VelocityMsg>{kChannelCmdVel, "VelocityMsg"},
    ChannelDef<VelocityMsg>{kChannelSafeCmd, "VelocityMsg"},
    ChannelDef<HealthMsg>{kChannelHealth, "HealthMsg"},
};

// Calls f(def) for each channel, in the list's order.
template <class F>
void ForEachChannel(F&& f) {
  std::apply([&f](const auto&... def) { (f(def), ...); }, kChannels);
}

// Whether channel `name` is in the list with message type `type`.
inline bool ChannelListed(std::string_view name, const std::type_info& type) {
  bool listed = false;
  ForEachChannel([&](const auto& def) {
    using T = typename std::decay_t<decltype(def)>::Message;
    if (name == def.name && type == typeid(T)) listed = true;
  });
  return listed;
}

// The message type's name of channel `name`; "" for a channel not in the list.
inline std::string_view ChannelTypeName(std::string_view name) {
  std::string_view type;
  ForEachChannel([&](const auto& def) {
    if (name == def.name) type = def.type;
  });
  return type;
}

}  // namespace toponav::tasks
