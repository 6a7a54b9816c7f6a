#include "exec/app/mapfile/map_file.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "exec/atomic_file.h"
#include "exec/input_file.h"

namespace toponav::app::mapfile {
namespace {

static_assert(std::endian::native == std::endian::little, "the map file is little-endian");

using algorithms::TopoMap;

// The sections, in file order; each appears exactly once in version 1.
constexpr std::array<const char*, 6> kTags = {"META", "NODE", "EDGE", "PLAC", "MEMO", "SLNK"};
constexpr size_t kHeaderBytes = 16;         // magic, version, section count
constexpr size_t kSectionHeaderBytes = 16;  // tag, crc32, length
// Bounds on counts, so that a corrupt count cannot ask for gigabytes.
constexpr uint32_t kMaxNodes = 1u << 20;
constexpr uint32_t kMaxPoints = 1u << 16;  // per node
constexpr uint32_t kMaxDims = 4096;

uint32_t Crc32(const uint8_t* data, size_t n) {
  return static_cast<uint32_t>(crc32(crc32(0L, Z_NULL, 0), data, static_cast<uInt>(n)));
}

class Writer {
 public:
  template <typename T>
  void Put(T v) {
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  void PutPose(const algorithms::Pose2d& p) {
    Put(p.x_m);
    Put(p.y_m);
    Put(p.yaw_rad);
  }
  void PutFloats(const std::vector<float>& v) {
    for (float f : v) Put(f);
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

// Reads a section's payload; every failure names the file and the absolute byte offset.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size, size_t base, const std::string& where)
      : data_(data), size_(size), base_(base), where_(where) {}
  template <typename T>
  bool Get(T* v, const char* what) {
    if (size_ - at_ < sizeof(T)) return Fail(std::string("truncated reading ") + what);
    std::memcpy(v, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool GetFinite(double* v, const char* what) {
    const size_t at = at_;
    if (!Get(v, what)) return false;
    if (!std::isfinite(*v)) return FailAt(at, std::string(what) + " is not finite");
    return true;
  }
  bool GetPose(algorithms::Pose2d* p, const char* what) {
    return GetFinite(&p->x_m, what) && GetFinite(&p->y_m, what) && GetFinite(&p->yaw_rad, what);
  }
  bool GetFloats(size_t n, std::vector<float>* v, const char* what) {
    if ((size_ - at_) / sizeof(float) < n) return Fail(std::string("truncated reading ") + what);
    v->resize(n);
    for (size_t i = 0; i < n; ++i) {
      const size_t at = at_;
      if (!Get(&(*v)[i], what)) return false;
      if (!std::isfinite((*v)[i])) return FailAt(at, std::string(what) + " is not finite");
    }
    return true;
  }
  // A count, refused above `max`.
  bool GetCount(uint32_t* n, uint32_t max, const char* what) {
    const size_t at = at_;
    if (!Get(n, what)) return false;
    if (*n > max) {
      return FailAt(at, std::string(what) + " " + std::to_string(*n) + " is above the limit " +
                            std::to_string(max));
    }
    return true;
  }
  bool Fail(const std::string& message) { return FailAt(at_, message); }
  bool FailAt(size_t at, const std::string& message) {
    if (error_.empty()) {
      error_ = where_ + ": byte offset " + std::to_string(base_ + at) + ": " + message;
    }
    return false;
  }
  size_t pos() const { return at_; }  // within the section
  bool AtEnd() { return at_ == size_ || Fail("unexpected bytes after the section's content"); }
  const std::string& error() const { return error_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t base_;
  size_t at_ = 0;
  std::string where_;
  std::string error_;
};

void EncodeMeta(const TopoMap& map, Writer* w) {
  nlohmann::json meta = {{"frame", map.frame}, {"producer", "toponav"}};
  if (map.has_world_origin) {
    meta["world_origin"] = {map.world_origin.x_m, map.world_origin.y_m, map.world_origin.yaw_rad};
  }
  for (char c : meta.dump()) w->Put(c);
}

void EncodeNodes(const TopoMap& map, Writer* w) {
  w->Put(static_cast<uint32_t>(map.nodes.size()));
  for (const algorithms::TopoNode& n : map.nodes) {
    w->PutPose(n.pose);
    w->Put(n.place);
    w->Put(static_cast<uint32_t>(n.xs.size()));
    w->Put(static_cast<uint32_t>(n.descriptor.size()));
    for (size_t i = 0; i < n.xs.size(); ++i) {
      w->Put(n.xs[i]);
      w->Put(n.ys[i]);
    }
    w->PutFloats(n.descriptor);
  }
}

void EncodeEdges(const TopoMap& map, Writer* w) {
  w->Put(static_cast<uint32_t>(map.edges.size()));
  for (const algorithms::TopoEdge& e : map.edges) {
    w->Put(e.from);
    w->Put(e.to);
    w->PutPose(e.relative);
    w->Put(e.cost_m);
  }
}

void EncodePlaces(const TopoMap& map, Writer* w) {
  w->Put(static_cast<uint32_t>(map.places.size()));
  for (const algorithms::TopoPlace& p : map.places) {
    w->Put(p.centroid_x_m);
    w->Put(p.centroid_y_m);
    w->Put(p.nodes);
    w->Put(p.memory);
  }
}

void EncodeMemory(const TopoMap& map, Writer* w) {
  const algorithms::TopoMemory& m = map.memory;
  w->Put(m.dims);
  w->Put(static_cast<uint32_t>(m.means.size()));
  for (size_t i = 0; i < m.means.size(); ++i) {
    w->Put(m.frames[i]);
    w->Put(m.pi[i]);
    w->Put(m.lambda[i]);
    w->PutFloats(m.means[i]);
  }
}

void EncodeLevels(const TopoMap& map, Writer* w) {
  w->Put(static_cast<uint32_t>(map.levels.size()));
  w->Put(static_cast<uint32_t>(map.places.size()));
  for (const algorithms::TopoLevel& l : map.levels) {
    w->Put(l.height_m);
    w->Put(l.size);
    for (int32_t c : l.cluster) w->Put(c);
  }
}

bool DecodeMeta(Reader* r, size_t length, TopoMap* map) {
  std::string text(length, '\0');
  for (char& c : text) {
    if (!r->Get(&c, "META")) return false;
  }
  const nlohmann::json meta = nlohmann::json::parse(text, nullptr, false);
  if (meta.is_discarded() || !meta.is_object()) return r->FailAt(0, "META is not a JSON object");
  if (!meta.contains("frame") || !meta["frame"].is_string()) {
    return r->FailAt(0, "META has no 'frame' string");
  }
  map->frame = meta["frame"].get<std::string>();
  if (meta.contains("world_origin")) {
    const nlohmann::json& o = meta["world_origin"];
    if (!o.is_array() || o.size() != 3 || !o[0].is_number() || !o[1].is_number() ||
        !o[2].is_number()) {
      return r->FailAt(0, "META 'world_origin' is not [x, y, yaw]");
    }
    map->has_world_origin = true;
    map->world_origin = {o[0].get<double>(), o[1].get<double>(), o[2].get<double>()};
  }
  return true;
}

bool DecodeNodes(Reader* r, TopoMap* map) {
  uint32_t n = 0;
  if (!r->GetCount(&n, kMaxNodes, "node count")) return false;
  map->nodes.resize(n);
  for (algorithms::TopoNode& node : map->nodes) {
    uint32_t points = 0, dims = 0;
    if (!r->GetPose(&node.pose, "node pose") || !r->Get(&node.place, "node place") ||
        !r->GetCount(&points, kMaxPoints, "node point count") ||
        !r->GetCount(&dims, kMaxDims, "node descriptor length")) {
      return false;
    }
    node.xs.resize(points);
    node.ys.resize(points);
    for (uint32_t i = 0; i < points; ++i) {
      if (!r->Get(&node.xs[i], "node scan") || !r->Get(&node.ys[i], "node scan")) return false;
      if (!std::isfinite(node.xs[i]) || !std::isfinite(node.ys[i])) {
        return r->FailAt(r->pos() - 8, "node scan point is not finite");
      }
    }
    if (!r->GetFloats(dims, &node.descriptor, "node descriptor")) return false;
  }
  return true;
}

bool DecodeEdges(Reader* r, TopoMap* map) {
  uint32_t n = 0;
  if (!r->GetCount(&n, 16 * kMaxNodes, "edge count")) return false;
  map->edges.resize(n);
  for (algorithms::TopoEdge& e : map->edges) {
    if (!r->Get(&e.from, "edge") || !r->Get(&e.to, "edge") ||
        !r->GetPose(&e.relative, "edge relative pose") || !r->GetFinite(&e.cost_m, "edge cost")) {
      return false;
    }
  }
  return true;
}

bool DecodePlaces(Reader* r, TopoMap* map) {
  uint32_t n = 0;
  if (!r->GetCount(&n, kMaxNodes, "place count")) return false;
  map->places.resize(n);
  for (algorithms::TopoPlace& p : map->places) {
    if (!r->GetFinite(&p.centroid_x_m, "place centroid") ||
        !r->GetFinite(&p.centroid_y_m, "place centroid") || !r->Get(&p.nodes, "place nodes") ||
        !r->Get(&p.memory, "place memory entry")) {
      return false;
    }
  }
  return true;
}

bool DecodeMemory(Reader* r, TopoMap* map) {
  algorithms::TopoMemory& m = map->memory;
  uint32_t n = 0;
  if (!r->GetCount(&m.dims, kMaxDims, "memory dims") ||
      !r->GetCount(&n, kMaxNodes, "memory entry count")) {
    return false;
  }
  m.means.resize(n);
  m.frames.resize(n);
  m.pi.resize(n);
  m.lambda.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    const size_t at = r->pos();
    if (!r->Get(&m.frames[i], "memory frames") || !r->Get(&m.pi[i], "memory pi") ||
        !r->Get(&m.lambda[i], "memory lambda") ||
        !r->GetFloats(m.dims, &m.means[i], "memory mean")) {
      return false;
    }
    // Sibson's pointer representation: pi(i) > i at a finite height, the last entry points to
    // itself at +inf.
    const bool last = i + 1 == n;
    const bool ok = last ? (m.pi[i] == static_cast<int32_t>(i) && std::isinf(m.lambda[i]))
                         : (m.pi[i] > static_cast<int32_t>(i) &&
                            m.pi[i] < static_cast<int32_t>(n) && std::isfinite(m.lambda[i]));
    if (!ok) return r->FailAt(at, "memory entry " + std::to_string(i) + ": not a SLINK pointer");
  }
  return true;
}

bool DecodeLevels(Reader* r, TopoMap* map) {
  uint32_t n = 0, places = 0;
  if (!r->GetCount(&n, 64, "level count") || !r->GetCount(&places, kMaxNodes, "level places")) {
    return false;
  }
  if (places != map->places.size()) {
    return r->Fail("SLNK covers " + std::to_string(places) + " places, PLAC has " +
                   std::to_string(map->places.size()));
  }
  map->levels.resize(n);
  for (algorithms::TopoLevel& l : map->levels) {
    if (!r->GetFinite(&l.height_m, "level height") || !r->GetCount(&l.size, places, "level size")) {
      return false;
    }
    l.cluster.resize(places);
    for (int32_t& c : l.cluster) {
      if (!r->Get(&c, "level cluster")) return false;
      if (c < 0 || static_cast<uint32_t>(c) >= l.size) {
        return r->FailAt(r->pos() - 4, "cluster " + std::to_string(c) + " is not below the " +
                                           "level's size " + std::to_string(l.size));
      }
    }
  }
  return true;
}

// Cross-section checks, after every section parsed.
std::string CheckReferences(const TopoMap& map) {
  for (size_t i = 0; i < map.edges.size(); ++i) {
    const algorithms::TopoEdge& e = map.edges[i];
    if (e.from >= map.nodes.size() || e.to >= map.nodes.size()) {
      return "EDGE: edge " + std::to_string(i) + " names node " +
             std::to_string(std::max(e.from, e.to)) + " of " + std::to_string(map.nodes.size());
    }
  }
  for (size_t i = 0; i < map.nodes.size(); ++i) {
    const int32_t p = map.nodes[i].place;
    if (p < -1 || p >= static_cast<int32_t>(map.places.size())) {
      return "NODE: node " + std::to_string(i) + " names place " + std::to_string(p) + " of " +
             std::to_string(map.places.size());
    }
  }
  for (size_t i = 0; i < map.places.size(); ++i) {
    const int32_t m = map.places[i].memory;
    if (m < -1 || m >= static_cast<int32_t>(map.memory.means.size())) {
      return "PLAC: place " + std::to_string(i) + " names memory entry " + std::to_string(m) +
             " of " + std::to_string(map.memory.means.size());
    }
  }
  return {};
}

}  // namespace

std::vector<uint8_t> EncodeMap(const TopoMap& map) {
  Writer file;
  for (char c : kMapFileMagic) file.Put(c);
  file.Put(kMapFileVersion);
  file.Put(static_cast<uint32_t>(kTags.size()));
  void (*const encoders[])(const TopoMap&, Writer*) = {EncodeMeta,   EncodeNodes,  EncodeEdges,
                                                       EncodePlaces, EncodeMemory, EncodeLevels};
  for (size_t s = 0; s < kTags.size(); ++s) {
    Writer section;
    encoders[s](map, &section);
    const std::vector<uint8_t>& payload = section.bytes();
    for (int i = 0; i < 4; ++i) file.Put(kTags[s][i]);
    file.Put(Crc32(payload.data(), payload.size()));
    file.Put(static_cast<uint64_t>(payload.size()));
    file.bytes().insert(file.bytes().end(), payload.begin(), payload.end());
  }
  return std::move(file.bytes());
}

exec::Status DecodeMap(const std::vector<uint8_t>& bytes, const std::string& name, TopoMap* out) {
  *out = TopoMap{};
  Reader header(bytes.data(), bytes.size(), 0, name);
  std::array<char, 8> magic{};
  for (char& c : magic) {
    if (!header.Get(&c, "the header")) return exec::Status::Error(header.error());
  }
  if (std::memcmp(magic.data(), kMapFileMagic, 8) != 0) {
    header.FailAt(0, "not a toponav map file (no TOPONAVM magic)");
    return exec::Status::Error(header.error());
  }
  uint32_t version = 0, sections = 0;
  if (!header.Get(&version, "the version")) return exec::Status::Error(header.error());
  if (version != kMapFileVersion) {
    header.FailAt(8, "map file version " + std::to_string(version) + ", this build reads " +
                         std::to_string(kMapFileVersion));
    return exec::Status::Error(header.error());
  }
  if (!header.Get(&sections, "the section count")) return exec::Status::Error(header.error());
  if (sections != kTags.size()) {
    header.FailAt(
        12, std::to_string(sections) + " sections, version 1 has " + std::to_string(kTags.size()));
    return exec::Status::Error(header.error());
  }
  size_t at = kHeaderBytes;
  for (size_t s = 0; s < kTags.size(); ++s) {
    Reader sh(bytes.data() + at, bytes.size() - at, at, name);
    std::array<char, 4> tag{};
    uint32_t crc = 0;
    uint64_t length = 0;
    for (char& c : tag) {
      if (!sh.Get(&c, "a section header")) return exec::Status::Error(sh.error());
    }
    if (std::memcmp(tag.data(), kTags[s], 4) != 0) {
      sh.FailAt(0, "section '" + std::string(tag.data(), 4) + "' where '" + kTags[s] + "' belongs");
      return exec::Status::Error(sh.error());
    }
    if (!sh.Get(&crc, "a section header") || !sh.Get(&length, "a section header")) {
      return exec::Status::Error(sh.error());
    }
    const size_t payload_at = at + kSectionHeaderBytes;
    if (length > bytes.size() - payload_at) {
      return exec::Status::Error(name + ": byte offset " + std::to_string(payload_at) +
                                 ": truncated: section " + kTags[s] + " holds " +
                                 std::to_string(length) + " bytes, the file has " +
                                 std::to_string(bytes.size() - payload_at) + " after its header");
    }
    const uint8_t* payload = bytes.data() + payload_at;
    if (Crc32(payload, length) != crc) {
      return exec::Status::Error(name + ": byte offset " + std::to_string(payload_at) +
                                 ": section " + kTags[s] + " is corrupt (checksum mismatch)");
    }
    Reader r(payload, length, payload_at, name + " (section " + kTags[s] + ")");
    bool ok = false;
    switch (s) {
      case 0:
        ok = DecodeMeta(&r, length, out);
        break;
      case 1:
        ok = DecodeNodes(&r, out);
        break;
      case 2:
        ok = DecodeEdges(&r, out);
        break;
      case 3:
        ok = DecodePlaces(&r, out);
        break;
      case 4:
        ok = DecodeMemory(&r, out);
        break;
      default:
        ok = DecodeLevels(&r, out);
        break;
    }
    if (!ok || !r.AtEnd()) return exec::Status::Error(r.error());
    at = payload_at + length;
  }
  if (at != bytes.size()) {
    return exec::Status::Error(name + ": byte offset " + std::to_string(at) +
                               ": unexpected bytes after the last section");
  }
  if (const std::string e = CheckReferences(*out); !e.empty()) {
    return exec::Status::Error(name + ": " + e);
  }
  return exec::Status::Ok();
}

exec::Status WriteMapFile(const std::string& path, const TopoMap& map) {
  // A failed save leaves the previous map file as it was (atomic_file.h).
  return exec::WriteFileAtomically(path, EncodeMap(map), "map");
}

exec::Status ReadMapFile(const std::string& path, TopoMap* out) {
  if (exec::Status s = exec::CheckInputFile(path, "map"); !s.ok()) return s;
  std::ifstream in(path, std::ios::binary);
  if (!in) return exec::Status::Error(path + ": cannot read map");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  return DecodeMap(bytes, path, out);
}

}  // namespace toponav::app::mapfile
