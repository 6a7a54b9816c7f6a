// DecodeMap (map_file.h): the header, each section in file order with its checksum, and the
// references between sections; every refusal names the file and the byte offset.
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "exec/app/mapfile/map_codec.h"
#include "exec/app/mapfile/map_file.h"

namespace toponav::app::mapfile {
namespace {

using algorithms::TopoMap;
using codec::Crc32;
using codec::kHeaderBytes;
using codec::kMaxDims;
using codec::kMaxNodes;
using codec::kMaxPoints;
using codec::kSectionHeaderBytes;
using codec::kTags;
using codec::Reader;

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

// The file header: magic, version and section count.
exec::Status DecodeHeader(const std::vector<uint8_t>& bytes, const std::string& name) {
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
  return exec::Status::Ok();
}

// Section s's payload decoded into *out, in file order (kTags).
bool DecodeSection(size_t s, Reader* r, size_t length, TopoMap* out) {
  switch (s) {
    case 0:
      return DecodeMeta(r, length, out);
    case 1:
      return DecodeNodes(r, out);
    case 2:
      return DecodeEdges(r, out);
    case 3:
      return DecodePlaces(r, out);
    case 4:
      return DecodeMemory(r, out);
    default:
      return DecodeLevels(r, out);
  }
}

}  // namespace

exec::Status DecodeMap(const std::vector<uint8_t>& bytes, const std::string& name, TopoMap* out) {
  *out = TopoMap{};
  if (exec::Status s = DecodeHeader(bytes, name); !s.ok()) return s;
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
    const bool ok = DecodeSection(s, &r, length, out);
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

}  // namespace toponav::app::mapfile
