// Compiled as C++17: see bridge_messages.h.
#include "exec/app/ros/bridge_messages.h"

#include <cmath>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

namespace toponav::app::bridge {
namespace {

template <class M>
void Serialize(const M& msg, std::vector<uint8_t>* out) {
  const uint32_t len = ::ros::serialization::serializationLength(msg);
  out->resize(len);
  ::ros::serialization::OStream stream(out->data(), len);
  ::ros::serialization::serialize(stream, msg);
}

::ros::Time Stamp(int64_t ns) {
  return ::ros::Time(static_cast<uint32_t>(ns / 1000000000),
                     static_cast<uint32_t>(ns % 1000000000));
}

geometry_msgs::Quaternion Yaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

// A colour per place (golden-angle hues), grey for none.
std_msgs::ColorRGBA PlaceColour(int32_t place) {
  std_msgs::ColorRGBA c;
  c.a = 1.0f;
  if (place < 0) {
    c.r = c.g = c.b = 0.6f;
    return c;
  }
  const double h = std::fmod(place * 137.508, 360.0) / 60.0;
  const double x = 1.0 - std::fabs(std::fmod(h, 2.0) - 1.0);
  const int sector = static_cast<int>(h);
  const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  c.r = static_cast<float>(0.15 + 0.8 * rgb[sector % 6][0]);
  c.g = static_cast<float>(0.15 + 0.8 * rgb[sector % 6][1]);
  c.b = static_cast<float>(0.15 + 0.8 * rgb[sector % 6][2]);
  return c;
}

geometry_msgs::Point Point(double x, double y, double z = 0.0) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker Base(const char* ns, int id, int type, int64_t time_ns) {
  visualization_msgs::Marker m;
  m.header.stamp = Stamp(time_ns);
  m.header.frame_id = "map";
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0f;
  return m;
}

}  // namespace

void SerializeOccupancyGrid(const mapfile::OccupancyCells& grid, int64_t time_ns,
                            std::vector<uint8_t>* out) {
  nav_msgs::OccupancyGrid m;
  m.header.stamp = Stamp(time_ns);
  m.header.frame_id = "map";
  m.info.map_load_time = m.header.stamp;
  m.info.resolution = static_cast<float>(grid.cell_m);
  m.info.width = static_cast<uint32_t>(grid.width);
  m.info.height = static_cast<uint32_t>(grid.height);
  m.info.origin.position.x = grid.origin_x_m;
  m.info.origin.position.y = grid.origin_y_m;
  m.info.origin.orientation.w = 1.0;
  m.data = grid.cells;
  Serialize(m, out);
}

void SerializeTopomap(const algorithms::TopoMap& map, int64_t time_ns, std::vector<uint8_t>* out) {
  visualization_msgs::MarkerArray a;
  visualization_msgs::Marker clear = Base("", 0, 0, time_ns);
  clear.action = visualization_msgs::Marker::DELETEALL;  // a new map replaces the old one
  a.markers.push_back(clear);
  visualization_msgs::Marker nodes =
      Base("nodes", 0, visualization_msgs::Marker::SPHERE_LIST, time_ns);
  nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.15;
  for (const algorithms::TopoNode& n : map.nodes) {
    nodes.points.push_back(Point(n.pose.x_m, n.pose.y_m));
    nodes.colors.push_back(PlaceColour(n.place));
  }
  visualization_msgs::Marker edges =
      Base("edges", 0, visualization_msgs::Marker::LINE_LIST, time_ns);
  edges.scale.x = 0.03;
  edges.color.r = edges.color.g = edges.color.b = 0.3f;
  for (const algorithms::TopoEdge& e : map.edges) {
    if (e.from >= map.nodes.size() || e.to >= map.nodes.size()) continue;
    const algorithms::Pose2d& p = map.nodes[e.from].pose;
    const algorithms::Pose2d& q = map.nodes[e.to].pose;
    edges.points.push_back(Point(p.x_m, p.y_m));
    edges.points.push_back(Point(q.x_m, q.y_m));
  }
  if (!nodes.points.empty()) a.markers.push_back(nodes);
  if (!edges.points.empty()) a.markers.push_back(edges);
  for (size_t i = 0; i < map.places.size(); ++i) {
    visualization_msgs::Marker t =
        Base("places", static_cast<int>(i), visualization_msgs::Marker::TEXT_VIEW_FACING, time_ns);
    t.pose.position = Point(map.places[i].centroid_x_m, map.places[i].centroid_y_m, 0.4);
    t.scale.z = 0.3;
    t.color = PlaceColour(static_cast<int32_t>(i));
    t.text = "place " + std::to_string(i);
    a.markers.push_back(t);
  }
  for (size_t l = 0; l < map.levels.size(); ++l) {
    const algorithms::TopoLevel& level = map.levels[l];
    visualization_msgs::Marker lines =
        Base("levels", static_cast<int>(l), visualization_msgs::Marker::LINE_LIST, time_ns);
    lines.scale.x = 0.02;
    lines.color.r = 0.2f;
    lines.color.g = 0.3f;
    lines.color.b = 0.9f;
    const double z = 0.5 * static_cast<double>(l + 1);
    std::vector<int> first(map.places.size(), -1);  // the first place of each cluster
    for (size_t p = 0; p < level.cluster.size() && p < map.places.size(); ++p) {
      const int32_t c = level.cluster[p];
      if (c < 0 || static_cast<size_t>(c) >= first.size()) continue;
      if (first[static_cast<size_t>(c)] < 0) {
        first[static_cast<size_t>(c)] = static_cast<int>(p);
        continue;
      }
      const algorithms::TopoPlace& a0 =
          map.places[static_cast<size_t>(first[static_cast<size_t>(c)])];
      const algorithms::TopoPlace& b0 = map.places[p];
      lines.points.push_back(Point(a0.centroid_x_m, a0.centroid_y_m, z));
      lines.points.push_back(Point(b0.centroid_x_m, b0.centroid_y_m, z));
    }
    if (!lines.points.empty()) a.markers.push_back(lines);
  }
  Serialize(a, out);
}

void SerializeStaticTf(const std::vector<Mount>& mounts, int64_t time_ns,
                       std::vector<uint8_t>* out) {
  tf2_msgs::TFMessage m;
  for (const Mount& mount : mounts) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = Stamp(time_ns);
    t.header.frame_id = "base_link";
    t.child_frame_id = mount.child;
    t.transform.translation.x = mount.pose.x_m;
    t.transform.translation.y = mount.pose.y_m;
    t.transform.translation.z = mount.z_m;
    t.transform.rotation = Yaw(mount.pose.yaw_rad);
    m.transforms.push_back(t);
  }
  Serialize(m, out);
}

void SerializeDiagnostics(const std::vector<Diagnostic>& statuses, int64_t time_ns,
                          std::vector<uint8_t>* out) {
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = Stamp(time_ns);
  for (const Diagnostic& d : statuses) {
    diagnostic_msgs::DiagnosticStatus s;
    s.level = d.level;
    s.name = d.name;
    s.message = d.message;
    s.hardware_id = "toponav";
    for (const auto& [k, v] : d.values) {
      diagnostic_msgs::KeyValue kv;
      kv.key = k;
      kv.value = v;
      s.values.push_back(kv);
    }
    a.status.push_back(s);
  }
  Serialize(a, out);
}

void SerializeClock(int64_t time_ns, std::vector<uint8_t>* out) {
  rosgraph_msgs::Clock c;
  c.clock = Stamp(time_ns);
  Serialize(c, out);
}

}  // namespace toponav::app::bridge
