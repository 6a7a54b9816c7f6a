// Localization's reference nodes (pose, 360-degree scan, camera DFC) as JSON: the log's meta
// record and explored_map.json carry them, so a replay localizes on the very same nodes.
#pragma once

#include <nlohmann/json.hpp>

#include "algorithms/localization/reference_map.h"
#include "exec/status.h"

namespace toponav::app {

nlohmann::json ReferenceMapJson(const algorithms::ReferenceMap& map);
// Refuses (naming the entry) a malformed map.
exec::Status ReferenceMapFromJson(const nlohmann::json& j, algorithms::ReferenceMap* map);

}  // namespace toponav::app
