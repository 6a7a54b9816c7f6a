#include "exec/app/session/reference_map_json.h"

namespace toponav::app {

nlohmann::json ReferenceMapJson(const algorithms::ReferenceMap& map) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const algorithms::ReferenceNode& n : map) {
    nlohmann::json dfc = nlohmann::json::array();
    for (const auto& row : n.dfc.coeff)
      for (const auto& k : row)
        for (double v : k) dfc.push_back(v);
    nodes.push_back({{"pose", {n.pose.x_m, n.pose.y_m, n.pose.yaw_rad}},
                     {"xs", n.xs},
                     {"ys", n.ys},
                     {"dfc", dfc}});
  }
  return nodes;
}

exec::Status ReferenceMapFromJson(const nlohmann::json& j, algorithms::ReferenceMap* map) {
  if (!j.is_array()) return exec::Status::Error("reference_map: not an array");
  constexpr size_t kDfcValues = algorithms::kDfcPan * algorithms::kDfcTilt * 4;
  for (size_t i = 0; i < j.size(); ++i) {
    const nlohmann::json& e = j[i];
    const std::string where = "reference_map[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("pose") || !e["pose"].is_array() || e["pose"].size() != 3 ||
        !e.contains("xs") || !e.contains("ys") || !e.contains("dfc") || !e["xs"].is_array() ||
        !e["ys"].is_array() || !e["dfc"].is_array() || e["xs"].size() != e["ys"].size() ||
        e["dfc"].size() != kDfcValues) {
      return exec::Status::Error(where + ": needs pose [x, y, yaw], xs, ys and " +
                                 std::to_string(kDfcValues) + " dfc values");
    }
    algorithms::ReferenceNode n;
    try {
      n.pose = {e["pose"][0].get<double>(), e["pose"][1].get<double>(), e["pose"][2].get<double>()};
      n.xs = e["xs"].get<std::vector<double>>();
      n.ys = e["ys"].get<std::vector<double>>();
      size_t k = 0;
      for (auto& row : n.dfc.coeff)
        for (auto& c : row)
          for (double& v : c) v = e["dfc"][k++].get<double>();
    } catch (const nlohmann::json::exception&) {
      return exec::Status::Error(where + ": a value is not a number");
    }
    n.descriptor = algorithms::Describe(n.dfc);
    map->push_back(std::move(n));
  }
  return exec::Status::Ok();
}

}  // namespace toponav::app
