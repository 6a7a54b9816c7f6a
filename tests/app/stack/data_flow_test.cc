// The data flow read from the wiring (data_flow.h): what each task provides and subscribes is
// what its Wire() asked the bus for, and docs/architecture.md's table is that, for every row.
#include "exec/app/stack/data_flow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "tasks/channels.h"

namespace toponav::app {
namespace {

const RowFlow* Find(const std::vector<RowFlow>& flow, const std::string& name) {
  for (const RowFlow& r : flow) {
    if (r.spec.name == name) return &r;
  }
  return nullptr;
}

const ChannelLink* Link(const std::vector<ChannelLink>& links, const std::string& channel) {
  for (const ChannelLink& l : links) {
    if (l.channel == channel) return &l;
  }
  return nullptr;
}

// A map run with a route: the drive row subscribes map_pose and route (the hand-written table
// once omitted both), guide reads map_pose, and each link names the task at its other end.
TEST(DataFlow, ALocalizedRouteRunsDriveReadsTheMapPoseAndTheRoute) {
  Config config;
  config.localization.enabled = true;
  const StackShape shape = ShapeFor(config, 0, true, true);
  std::vector<RowFlow> flow;
  ASSERT_TRUE(DescribeFlow(config, shape, TaskTableFor(shape), &flow).ok());
  const RowFlow* drive = Find(flow, "drive");
  ASSERT_NE(drive, nullptr);
  for (const char* channel : {"odom", "scan", "guide", "map_pose", "route"}) {
    EXPECT_NE(Link(drive->subscribes, channel), nullptr) << channel;
  }
  const ChannelLink* route = Link(drive->subscribes, "route");
  ASSERT_NE(route, nullptr);
  EXPECT_EQ(route->tasks, std::vector<std::string>{"planner"});
  EXPECT_EQ(route->type, "RouteMsg");
  EXPECT_NE(Link(Find(flow, "guide")->subscribes, "map_pose"), nullptr);
  const ChannelLink* cmd = Link(drive->provides, "cmd_vel");
  ASSERT_NE(cmd, nullptr);
  EXPECT_EQ(cmd->tasks, std::vector<std::string>{"safety"});
  // The explore row is absent: nobody else provides route.
  EXPECT_EQ(Find(flow, "explore"), nullptr);
}

// Every row is presented by some representative shape, and every channel those shapes wire is
// in tasks/channels.h with its message type (DescribeFlow refuses one that is not).
TEST(DataFlow, TheRepresentativeShapesPresentEveryRowOverListedChannels) {
  std::vector<RowFlow> flow;
  const exec::Status s = DescribeEveryRow(&flow);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(flow.size(), TaskRows().size());
  size_t listed = 0;
  tasks::ForEachChannel([&](const auto&) { ++listed; });
  std::vector<std::string> wired;
  for (const RowFlow& r : flow) {
    for (const ChannelLink& l : r.provides) {
      EXPECT_FALSE(l.type.empty()) << l.channel;
      if (std::find(wired.begin(), wired.end(), l.channel) == wired.end()) {
        wired.push_back(l.channel);
      }
    }
  }
  EXPECT_EQ(wired.size(), listed);  // and no listed channel is left unwired
  EXPECT_TRUE(tasks::ChannelListed("odom", typeid(tasks::OdometryMsg)));
  EXPECT_FALSE(tasks::ChannelListed("odom", typeid(tasks::VelocityMsg)));
  EXPECT_FALSE(tasks::ChannelListed("odometry", typeid(tasks::OdometryMsg)));
}

// docs/architecture.md's table is the generator's output (regenerate it with `build/toponav
// check-config --describe --markdown`, between the two markers).
TEST(DataFlow, TheArchitectureTableIsGeneratedFromTheWiring) {
  std::ifstream in(TOPONAV_SOURCE_DIR "/docs/architecture.md");
  ASSERT_TRUE(in.good());
  std::stringstream page;
  page << in.rdbuf();
  const std::string text = page.str();
  const std::string begin = "<!-- generated: toponav check-config --describe --markdown -->\n";
  const size_t a = text.find(begin);
  const size_t b = text.find("<!-- end generated -->");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  std::vector<RowFlow> flow;
  ASSERT_TRUE(DescribeEveryRow(&flow).ok());
  EXPECT_TRUE(text.substr(a + begin.size(), b - a - begin.size()) == FormatFlowTable(flow))
      << "docs/architecture.md's table is stale: regenerate it";
}

}  // namespace
}  // namespace toponav::app
