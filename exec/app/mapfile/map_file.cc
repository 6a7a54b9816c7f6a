#include "exec/app/mapfile/map_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "exec/app/mapfile/map_codec.h"
#include "exec/atomic_file.h"
#include "exec/input_file.h"

namespace toponav::app::mapfile {
namespace {

using algorithms::TopoMap;
using codec::Crc32;
using codec::kTags;
using codec::Writer;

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
