#include "exec/app/report/place_scores.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "exec/app/datasets/floor_labels.h"

namespace toponav::app::report {
namespace {

// Boundary F1: detected place starts against true room changes, one to one within +-1 frame.
double BoundaryF1(const std::vector<int>& truth, const std::vector<int>& detected, double* p,
                  double* r) {
  std::vector<bool> used(truth.size(), false);
  int matched = 0;
  for (int d : detected) {
    for (size_t i = 0; i < truth.size(); ++i) {
      if (!used[i] && std::abs(truth[i] - d) <= 1) {
        used[i] = true;
        ++matched;
        break;
      }
    }
  }
  *p = detected.empty() ? (truth.empty() ? 1.0 : 0.0)
                        : static_cast<double>(matched) / static_cast<double>(detected.size());
  *r = truth.empty() ? 1.0 : static_cast<double>(matched) / static_cast<double>(truth.size());
  return *p + *r > 0.0 ? 2.0 * *p * *r / (*p + *r) : 0.0;
}

}  // namespace

std::vector<int32_t> TrueRooms(const algorithms::RoomMap& map,
                               std::span<const std::pair<double, double>> xy,
                               std::span<const std::string> names) {
  std::map<std::string, int32_t> index;
  for (size_t r = 0; r < map.rooms().size(); ++r)
    index[map.rooms()[r].name] = static_cast<int32_t>(r);
  std::vector<int32_t> truth(xy.size(), -1);
  for (size_t k = 0; k < xy.size(); ++k) {
    int32_t r = map.RoomAt(xy[k].first, xy[k].second);
    if (r < 0 && k < names.size() && index.count(names[k])) r = index[names[k]];
    if (r < 0 && k > 0) r = truth[k - 1];
    truth[k] = r;
  }
  auto doorway = [&](int32_t r) {
    return r >= 0 && datasets::IsDoorway(map.rooms()[static_cast<size_t>(r)].name);
  };
  int32_t next = -1;
  for (size_t k = xy.size(); k-- > 0;) {
    if (doorway(truth[k])) {
      if (next >= 0) truth[k] = next;
    } else {
      next = truth[k];
    }
  }
  for (size_t k = 1; k < xy.size(); ++k)
    if (doorway(truth[k]) && !doorway(truth[k - 1])) truth[k] = truth[k - 1];
  return truth;
}

std::vector<PlaceRecord> RecordPlaces(const std::vector<int32_t>& truth,
                                      std::span<const algorithms::LearnedPlace> places) {
  std::vector<PlaceRecord> out;
  std::map<int32_t, int32_t> memory_room;  // the room each memory place was learned in
  std::set<int32_t> rooms_seen;            // majority rooms of earlier places
  for (const algorithms::LearnedPlace& d : places) {
    std::map<int32_t, int> votes;
    for (uint32_t k = d.first; k <= d.last && k < truth.size(); ++k) ++votes[truth[k]];
    int32_t room = -1;
    int best = -1;
    for (const auto& [r, v] : votes)
      if (v > best) best = v, room = r;
    PlaceRecord rec{d.first, d.last, room, d.entry, rooms_seen.count(room) > 0, false, false};
    if (d.recognized && d.entry >= 0) {
      rec.recognized = true;
      const auto it = memory_room.find(d.entry);
      rec.correct = it != memory_room.end() && it->second == room;
    } else if (d.entry >= 0) {
      memory_room[d.entry] = room;
    }
    rooms_seen.insert(room);
    out.push_back(rec);
  }
  return out;
}

std::vector<int> TrueStarts(const std::vector<int32_t>& truth) {
  std::vector<int> starts;
  for (size_t k = 1; k < truth.size(); ++k)
    if (truth[k] != truth[k - 1]) starts.push_back(static_cast<int>(k));
  return starts;
}

nlohmann::json PlaceScoresJson(const std::vector<int32_t>& truth,
                               const std::vector<PlaceRecord>& places) {
  std::vector<int> detected_starts;
  for (const PlaceRecord& p : places)
    if (p.first > 0) detected_starts.push_back(static_cast<int>(p.first));
  double bp = 0.0, br = 0.0;
  const double f1 = BoundaryF1(TrueStarts(truth), detected_starts, &bp, &br);
  // Segments: maximal runs of one true room.
  std::vector<std::pair<int, int>> segments;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (k == 0 || truth[k] != truth[k - 1])
      segments.push_back({static_cast<int>(k), static_cast<int>(k)});
    segments.back().second = static_cast<int>(k);
  }
  auto overlaps = [](int a0, int a1, int b0, int b1) { return a0 <= b1 && b0 <= a1; };
  double over = 0.0, under = 0.0;
  for (const auto& [s0, s1] : segments) {
    int c = 0;
    for (const PlaceRecord& p : places)
      c += overlaps(s0, s1, static_cast<int>(p.first), static_cast<int>(p.last));
    over += std::max(0, c - 1);
  }
  for (const PlaceRecord& p : places) {
    int c = 0;
    for (const auto& [s0, s1] : segments)
      c += overlaps(s0, s1, static_cast<int>(p.first), static_cast<int>(p.last));
    under += std::max(0, c - 1);
  }
  int revisits = 0, recognized = 0, correct = 0, correct_on_revisit = 0;
  for (const PlaceRecord& p : places) {
    revisits += p.revisit;
    recognized += p.recognized;
    correct += p.correct;
    correct_on_revisit += p.correct && p.revisit;
  }
  std::set<int32_t> visited(truth.begin(), truth.end());
  visited.erase(-1);
  nlohmann::json j;
  j["rooms_visited"] = visited.size();
  j["room_visits"] = segments.size();
  j["places_detected"] = places.size();
  j["boundary_f1"] = f1;
  j["boundary_precision"] = bp;
  j["boundary_recall"] = br;
  j["over_segmentation"] = segments.empty() ? 0.0 : over / static_cast<double>(segments.size());
  j["under_segmentation"] = places.empty() ? 0.0 : under / static_cast<double>(places.size());
  j["revisits"] = revisits;
  j["recognized"] = recognized;
  j["recognition_precision"] = recognized > 0
                                   ? nlohmann::json(static_cast<double>(correct) / recognized)
                                   : nlohmann::json(nullptr);
  j["recognition_recall"] = revisits > 0
                                ? nlohmann::json(static_cast<double>(correct_on_revisit) / revisits)
                                : nlohmann::json(nullptr);
  return j;
}

}  // namespace toponav::app::report
