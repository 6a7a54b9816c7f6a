// The topological map file (docs/map_format.md): a versioned header and one section per part of
// algorithms::TopoMap, each with its length and a CRC-32 of its bytes, little-endian. Written
// atomically (a temporary file beside the target, fsync, rename): a crash leaves the old file or
// the new one, never half of one. Reading trusts nothing: a wrong magic, another version, a
// truncated or corrupt section, or a value out of range (a node index, a count, a non-finite
// pose) is refused with the file's name and the byte offset where it was found.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/topomap/topo_map.h"
#include "exec/status.h"

namespace toponav::app::mapfile {

inline constexpr uint32_t kMapFileVersion = 1;
inline constexpr char kMapFileMagic[8] = {'T', 'O', 'P', 'O', 'N', 'A', 'V', 'M'};

// The file's bytes.
std::vector<uint8_t> EncodeMap(const algorithms::TopoMap& map);
// Parses `bytes` (named `name` in messages) into *out.
exec::Status DecodeMap(const std::vector<uint8_t>& bytes, const std::string& name,
                       algorithms::TopoMap* out);

// EncodeMap, then the atomic write.
exec::Status WriteMapFile(const std::string& path, const algorithms::TopoMap& map);
exec::Status ReadMapFile(const std::string& path, algorithms::TopoMap* out);

}  // namespace toponav::app::mapfile
