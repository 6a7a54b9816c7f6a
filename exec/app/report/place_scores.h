// Detected places scored against the true rooms of a labelled floor (docs/benchmarks/places.md,
// "Places"), for `bench places` (a real robot's node sequence) and for an exploration's own
// appearance stream (`sim --mission explore --labels L`, summary.json's
// exploration.online_places.against_rooms):
//   boundary F1        detected place starts against true room changes, one to one within +-1
//                      frame (the first frame is no boundary);
//   over-segmentation  per visit to a room (a run of frames in one room), the places it
//                      overlaps, less one, averaged; under-segmentation: per place, the room
//                      visits it overlaps, less one, averaged;
//   recognition        a place whose majority room was the majority room of an earlier place is
//                      a revisit. Precision: recognized places whose memory place was learned in
//                      the same room, over all recognized; recall: correctly recognized revisits
//                      over revisits.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/geometry/room_map.h"
#include "algorithms/places/place_learner.h"

namespace toponav::app::report {

// The true room of each frame at (x, y) (indices into map.rooms(), -1 for none): the polygon
// holding it, else `names[k]`'s room (when given), else the previous frame's; doorways are merged
// into the next room entered (a doorway at the end, into the room before it).
std::vector<int32_t> TrueRooms(const algorithms::RoomMap& map,
                               std::span<const std::pair<double, double>> xy,
                               std::span<const std::string> names);

// A detected place with its majority true room, and how recognition did on it.
struct PlaceRecord {
  uint32_t first = 0, last = 0;
  int32_t room = -1;       // majority true room
  int32_t memory_id = -1;  // the place memory's id (recognized or learned)
  bool revisit = false, recognized = false, correct = false;
};
std::vector<PlaceRecord> RecordPlaces(const std::vector<int32_t>& truth,
                                      std::span<const algorithms::LearnedPlace> places);

// The frames where the true room changes.
std::vector<int> TrueStarts(const std::vector<int32_t>& truth);

// rooms_visited, room_visits, places_detected, boundary_f1 (and its precision and recall),
// over_segmentation, under_segmentation, revisits, recognized, recognition_precision and
// recognition_recall (null when undefined).
nlohmann::json PlaceScoresJson(const std::vector<int32_t>& truth,
                               const std::vector<PlaceRecord>& places);

}  // namespace toponav::app::report
