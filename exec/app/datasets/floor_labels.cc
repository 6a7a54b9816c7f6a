#include "exec/app/datasets/floor_labels.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "exec/app/datasets/line_fields.h"
#include "exec/input_file.h"

namespace toponav::app::datasets {
namespace {

using nlohmann::json;

// Records where a JSON text stops parsing (json::parse without exceptions does not say).
class ErrorOffset : public nlohmann::json_sax<json> {
 public:
  size_t offset = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception&) override {
    offset = position;
    return false;
  }
};

std::string Point(double x, double y) {
  std::ostringstream s;
  s << "(" << x << ", " << y << ")";
  return s.str();
}

bool ReadPoint(const json& p, double* x, double* y) {
  if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number()) return false;
  *x = p[0].get<double>();
  *y = p[1].get<double>();
  return std::isfinite(*x) && std::isfinite(*y) && std::abs(*x) < 1e6 && std::abs(*y) < 1e6;
}

}  // namespace

exec::Status LoadFloorLabels(const std::string& path, std::vector<algorithms::RoomPolygon>* rooms) {
  if (exec::Status s = exec::CheckInputFile(path, "room labels"); !s.ok()) return s;
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) {
    ErrorOffset where;
    json::sax_parse(text, &where);
    return exec::Status::Error(path + ": not JSON (byte " + std::to_string(where.offset) + ")");
  }
  if (!doc.is_object() || !doc.contains("rooms") || !doc["rooms"].is_object())
    return exec::Status::Error(path + ": key 'rooms': expected an object of rooms");
  rooms->clear();
  for (const auto& [name, room] : doc["rooms"].items()) {
    const std::string where = path + ": room '" + Printable(name) + "'";
    if (!room.is_object() || !room.contains("outline") || !room["outline"].is_array())
      return exec::Status::Error(where + ": key 'outline': expected an array of segments");
    const json& segs = room["outline"];
    if (segs.size() < 3)
      return exec::Status::Error(where + ": outline has " + std::to_string(segs.size()) +
                                 " segments, a polygon needs 3");
    algorithms::RoomPolygon poly;
    poly.name = name;
    std::vector<std::array<double, 4>> s(segs.size());
    for (size_t i = 0; i < segs.size(); ++i) {
      const json& seg = segs[i];
      if (!seg.is_array() || seg.size() != 2 || !ReadPoint(seg[0], &s[i][0], &s[i][1]) ||
          !ReadPoint(seg[1], &s[i][2], &s[i][3])) {
        return exec::Status::Error(where + ": segment " + std::to_string(i) +
                                   ": expected [[x, y, z], [x, y, z]] with finite numbers");
      }
    }
    for (size_t i = 0; i < s.size(); ++i) {
      const auto& a = s[i];
      const auto& b = s[(i + 1) % s.size()];
      const double gap_m = std::hypot(a[2] - b[0], a[3] - b[1]);
      if (gap_m > kOutlineJoinM) {
        char gap[64];
        std::snprintf(gap, sizeof(gap), "a gap of %.2f m (outlines close within %.2f m)", gap_m,
                      kOutlineJoinM);
        return exec::Status::Error(where + ": outline is not closed: " + gap + ": segment " +
                                   std::to_string(i) + " ends at " + Point(a[2], a[3]) +
                                   ", segment " + std::to_string((i + 1) % s.size()) +
                                   " starts at " + Point(b[0], b[1]));
      }
      poly.vertices_m.emplace_back(a[0], a[1]);
    }
    rooms->push_back(std::move(poly));
  }
  if (rooms->empty()) return exec::Status::Error(path + ": key 'rooms': no rooms");
  if (rooms->size() > 30000) return exec::Status::Error(path + ": key 'rooms': too many rooms");
  return exec::Status::Ok();
}

exec::Status CheckRoomOverlaps(const std::string& path, const algorithms::RoomMap& map) {
  const auto doorway = [&](int32_t r) {
    return IsDoorway(map.rooms()[static_cast<size_t>(r)].name);
  };
  algorithms::RoomMap::Overlap o;
  for (const auto& x : map.overlaps()) {
    if (doorway(x.a) || doorway(x.b)) continue;  // a doorway straddles the rooms it joins
    if (x.area_m2 > o.area_m2) o = x;
  }
  if (o.area_m2 <= kMaxOverlapM2) return exec::Status::Ok();
  std::ostringstream s;
  s << path << ": rooms '" << Printable(map.rooms()[static_cast<size_t>(o.a)].name) << "' and '"
    << Printable(map.rooms()[static_cast<size_t>(o.b)].name) << "' overlap by " << o.area_m2
    << " m^2 (at most " << kMaxOverlapM2 << " allowed)";
  return exec::Status::Error(s.str());
}

exec::Status CheckLabelsCoverWorld(const std::string& labels_path, const algorithms::RoomMap& map,
                                   const algorithms::OccupancyGrid& world,
                                   const std::string& world_name) {
  const int step = std::max(1, static_cast<int>(std::lround(0.1 / world.resolution_m())));
  int64_t free = 0;
  for (int cy = 0; cy < world.height(); cy += step) {
    for (int cx = 0; cx < world.width(); cx += step) {
      if (world.Occupied(cx, cy)) continue;
      ++free;
      const double x = world.origin_x_m() + (cx + 0.5) * world.resolution_m();
      const double y = world.origin_y_m() + (cy + 0.5) * world.resolution_m();
      if (map.RoomAt(x, y) >= 0) return exec::Status::Ok();
    }
  }
  return exec::Status::Error(labels_path + ": its " + std::to_string(map.rooms().size()) +
                             " rooms cover none of the free space of " + world_name + " (" +
                             std::to_string(free) +
                             " free cells sampled): labels of another floor?");
}

namespace {

// rooms.dat beside nodes.dat, when there is one: each node's room, which must be a room of the
// labels (or a COLD "-UN-" unknown).
exec::Status ReadColdRooms(const std::string& nodes_path,
                           const std::vector<algorithms::RoomPolygon>& rooms,
                           const std::map<int, size_t>& by_id, std::vector<TopoNode>* nodes) {
  const std::string dir = nodes_path.substr(0, nodes_path.find_last_of('/') + 1);
  const std::string rooms_path = dir + "rooms.dat";
  std::ifstream rin(rooms_path);
  if (!rin) return exec::Status::Ok();
  std::set<std::string> names;
  for (const auto& r : rooms) names.insert(r.name);
  std::string line;
  for (int no = 1; std::getline(rin, line); ++no) {
    Fields f(line);
    if (f.AtEnd()) continue;
    int id = 0;
    std::string_view name;
    if (!f.Number(&id) || !f.Word(&name) || !f.AtEnd())
      return LineError(rooms_path, no, "expected 'NODE_ID ROOM'");
    const auto it = by_id.find(id);
    if (it == by_id.end())
      return LineError(rooms_path, no, "node id " + std::to_string(id) + " is not in nodes.dat");
    const std::string room(name);
    if (!names.empty() && !names.count(room) && room.find("-UN-") == std::string::npos) {
      return LineError(rooms_path, no, "room '" + Printable(room) + "' is not in the labels");
    }
    (*nodes)[it->second].room = room;
  }
  return exec::Status::Ok();
}

}  // namespace

exec::Status LoadColdTopomap(const std::string& nodes_path,
                             const std::vector<algorithms::RoomPolygon>& rooms,
                             std::vector<TopoNode>* out) {
  if (exec::Status s = exec::CheckInputFile(nodes_path, "node sequence"); !s.ok()) return s;
  std::ifstream in(nodes_path);
  std::vector<TopoNode> nodes;
  std::map<int, size_t> by_id;
  std::vector<std::pair<int, int>> neighbours;  // (neighbour id, line)
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    Fields f(line);
    if (f.AtEnd()) continue;
    TopoNode n;
    n.line = no;
    int place = 0;
    double skip = 0.0;
    std::string_view cls;
    if (!f.Number(&n.id) || !f.Number(&place) || !f.Number(&n.x_m) || !f.Number(&n.y_m) ||
        !f.Number(&skip) || !f.Number(&skip) || !f.Number(&skip) || !f.Number(&skip) ||
        !f.Word(&cls) || !f.Number(&n.time_s)) {
      return LineError(nodes_path, no,
                       "expected 'ID PLACE X Y X Y X Y CLASS TIME' and 8 neighbour triples");
    }
    for (int k = 0; k < 8; ++k) {
      int nb = 0, dir = 0;
      double len = 0.0;
      if (!f.Number(&nb) || !f.Number(&len) || !f.Number(&dir))
        return LineError(nodes_path, no,
                         "neighbour " + std::to_string(k) + ": expected 'ID LENGTH DIRECTION'");
      if (nb >= 0) neighbours.emplace_back(nb, no);
    }
    if (!f.AtEnd()) return LineError(nodes_path, no, "unexpected fields after the 8 neighbours");
    if (n.id < 0 || !std::isfinite(n.x_m) || !std::isfinite(n.y_m) || std::abs(n.x_m) > 1e6 ||
        std::abs(n.y_m) > 1e6) {
      return LineError(nodes_path, no, "node id or position out of range");
    }
    if (!std::isfinite(n.time_s) || n.time_s < 0.0)
      return LineError(nodes_path, no, "timestamp is not a finite time >= 0");
    if (by_id.count(n.id))
      return LineError(nodes_path, no, "duplicate node id " + std::to_string(n.id));
    n.room_class = std::string(cls);
    by_id[n.id] = nodes.size();
    nodes.push_back(n);
  }
  if (nodes.empty()) return exec::Status::Error(nodes_path + ": no nodes");
  for (const auto& [nb, no] : neighbours) {
    if (!by_id.count(nb))
      return LineError(nodes_path, no, "neighbour id " + std::to_string(nb) + " is not a node");
  }
  if (exec::Status s = ReadColdRooms(nodes_path, rooms, by_id, &nodes); !s.ok()) return s;
  // The file is not in time order (about half its lines step back in time) and nodes made
  // together share a timestamp: sorted by time, ties by id.
  std::sort(nodes.begin(), nodes.end(), [](const TopoNode& a, const TopoNode& b) {
    return a.time_s < b.time_s || (a.time_s == b.time_s && a.id < b.id);
  });
  *out = std::move(nodes);
  return exec::Status::Ok();
}

}  // namespace toponav::app::datasets
