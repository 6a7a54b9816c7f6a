#include "exec/app/stack/data_flow.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "tasks/channels.h"

namespace toponav::app {
namespace {

void AddLink(std::vector<ChannelLink>* links, const std::string& channel,
             const std::vector<std::string>& tasks) {
  auto it = std::find_if(links->begin(), links->end(),
                         [&](const ChannelLink& l) { return l.channel == channel; });
  if (it == links->end()) {
    it = links->insert(links->end(), {channel, std::string(tasks::ChannelTypeName(channel)), {}});
  }
  for (const std::string& t : tasks) {
    if (std::find(it->tasks.begin(), it->tasks.end(), t) == it->tasks.end()) it->tasks.push_back(t);
  }
}

// The bus's endpoints as per-task links; a channel missing from tasks/channels.h (or listed with
// another type) is an error, so that the list stays the whole of the stack's channels.
exec::Status ReadBus(const exec::ChannelBus& bus, std::vector<RowFlow>* flow) {
  for (const exec::ChannelBase* channel : bus.channels()) {
    if (!tasks::ChannelListed(channel->name(), channel->type())) {
      return exec::Status::Error("channel '" + channel->name() +
                                 "' is not in tasks/channels.h with its message type");
    }
    const exec::ChannelBus::Endpoints& ends = bus.endpoints(channel->name());
    for (RowFlow& row : *flow) {
      if (row.spec.name == ends.producer) AddLink(&row.provides, channel->name(), ends.consumers);
      const auto& readers = ends.consumers;
      if (std::find(readers.begin(), readers.end(), row.spec.name) != readers.end()) {
        AddLink(&row.subscribes, channel->name(),
                ends.producer.empty() ? std::vector<std::string>{} : std::vector{ends.producer});
      }
    }
  }
  return exec::Status::Ok();
}

std::string Join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string Milliseconds(int ms) {
  return ms >= 1000 && ms % 1000 == 0 ? std::to_string(ms / 1000) + " s"
                                      : std::to_string(ms) + " ms";
}

}  // namespace

exec::Status DescribeFlow(const Config& config, const StackShape& shape,
                          const std::vector<exec::TaskSpec>& table, std::vector<RowFlow>* flow) {
  const std::vector<algorithms::Pose2d> goals(IsController(shape.drive) ? 1 : 0);
  const algorithms::ReferenceMap map;
  TaskParts parts;
  parts.config = &config;
  parts.shape = shape;
  parts.goals = &goals;
  parts.map = &map;
  exec::BytePipe no_bytes(1);
  exec::PipeStream operator_port(&no_bytes, nullptr);  // the ROS bridge's, in a session
  parts.operator_port = &operator_port;
  exec::ChannelBus bus;
  const std::vector<const TaskRow*> rows = PresentRows(shape);
  flow->clear();
  std::vector<std::unique_ptr<exec::Task>> made;
  for (size_t i = 0; i < rows.size(); ++i) {
    made.push_back(rows[i]->make(table[i], &parts));
    bus.BeginTask(table[i].name);
    if (exec::Status s = made.back()->Wire(bus); !s.ok()) return s;
    flow->push_back({rows[i], table[i], {}, {}});
  }
  if (exec::Status s = ReadBus(bus, flow); !s.ok()) return s;
  return bus.Validate();
}

std::vector<StackShape> RepresentativeShapes() {
  StackShape map_run;  // --map with the camera, --ros, no --map-start, a route
  map_run.camera = map_run.localization = map_run.route = map_run.guide = true;
  map_run.operator_in = map_run.global_start = true;
  map_run.drive = DriveKind::kReactive;
  StackShape explore;  // --mission explore with the camera and --ros
  explore.camera = explore.explore = explore.guide = explore.operator_in = true;
  explore.drive = DriveKind::kReactive;
  StackShape astar = explore;
  astar.explore = astar.camera = astar.operator_in = false;
  astar.drive = DriveKind::kAstarDwa;
  StackShape astar_worker = astar;
  astar_worker.astar_on_worker = true;
  StackShape scripted;
  scripted.drive = DriveKind::kScripted;
  StackShape hold;  // `run` with nothing to do, with --ros
  hold.operator_in = true;
  return {map_run, explore, astar, astar_worker, scripted, hold};
}

exec::Status DescribeEveryRow(std::vector<RowFlow>* flow) {
  Config config;
  config.ros.accept_cmd_vel = true;  // the hold row's teleoperation input

  std::map<const TaskRow*, RowFlow> by_row;
  for (const StackShape& shape : RepresentativeShapes()) {
    std::vector<RowFlow> one;
    if (exec::Status s = DescribeFlow(config, shape, TaskTableFor(shape), &one); !s.ok()) return s;
    for (const RowFlow& r : one) {
      RowFlow& all = by_row.try_emplace(r.row, RowFlow{r.row, r.spec, {}, {}}).first->second;
      for (const ChannelLink& l : r.subscribes) AddLink(&all.subscribes, l.channel, l.tasks);
      for (const ChannelLink& l : r.provides) AddLink(&all.provides, l.channel, l.tasks);
    }
  }
  flow->clear();
  for (const TaskRow& row : TaskRows()) {
    auto it = by_row.find(&row);
    if (it == by_row.end()) {
      return exec::Status::Error(std::string("no representative shape presents row '") +
                                 row.spec.name + "' (" + row.when + ")");
    }
    flow->push_back(it->second);
  }
  return exec::Status::Ok();
}

std::string FormatFlow(const std::vector<RowFlow>& flow) {
  std::ostringstream out;
  for (const RowFlow& r : flow) {
    out << r.spec.name << "  every " << Milliseconds(r.spec.period_ms)
        << (r.row->devices[0] != '\0' ? std::string("  ") + r.row->devices : "") << "\n";
    for (const ChannelLink& l : r.subscribes) {
      out << "  subscribes " << l.channel << " (" << l.type << ") <- "
          << (l.tasks.empty() ? "(nobody)" : Join(l.tasks)) << "\n";
    }
    for (const ChannelLink& l : r.provides) {
      out << "  provides   " << l.channel << " (" << l.type << ") -> "
          << (l.tasks.empty() ? "(the log)" : Join(l.tasks)) << "\n";
    }
  }
  return out.str();
}

std::string FormatFlowTable(const std::vector<RowFlow>& flow) {
  std::ostringstream out;
  out << "| task | present | period | offset | budget | criticality | overload | devices | "
         "subscribes (writer) | provides |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RowFlow& r : flow) {
    std::vector<std::string> subscribes, provides;
    for (const ChannelLink& l : r.subscribes)
      subscribes.push_back(l.channel + " (" + Join(l.tasks) + ")");
    for (const ChannelLink& l : r.provides) provides.push_back(l.channel);
    out << "| " << r.spec.name << " | " << r.row->when << " | " << Milliseconds(r.spec.period_ms)
        << " | " << Milliseconds(r.spec.offset_ms) << " | " << r.spec.budget_us << " µs | "
        << exec::ToString(r.spec.criticality) << " | " << exec::ToString(r.spec.overload) << " | "
        << r.row->devices << " | " << Join(subscribes) << " | " << Join(provides) << " |\n";
  }
  return out.str();
}

}  // namespace toponav::app
