// Rooms of a floor as polygons (the labelled rooms of ../shared/data/floorplans/*/labels.json),
// and which room holds a point: a raster of room indices over the rooms' bounding box, filled by
// the even-odd rule at each cell centre. Two rooms claiming the same cells overlap; the area they
// share is reported so the reader can reject a labels file whose rooms overlap.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace toponav::algorithms {

struct RoomPolygon {
  std::string name;
  std::vector<std::pair<double, double>> vertices_m;  // closed: the last joins the first
};

// Even-odd point-in-polygon test.
bool PolygonContains(const RoomPolygon& room, double x_m, double y_m);

class RoomMap {
 public:
  RoomMap() = default;
  RoomMap(std::vector<RoomPolygon> rooms, double cell_m = 0.05);

  // The room holding (x, y), -1 for none.
  int32_t RoomAt(double x_m, double y_m) const;
  const std::vector<RoomPolygon>& rooms() const { return rooms_; }
  // Every pair of rooms that share cells, with the area they share (m^2).
  struct Overlap {
    double area_m2 = 0.0;
    int32_t a = -1, b = -1;
  };
  const std::vector<Overlap>& overlaps() const { return overlaps_; }

 private:
  std::vector<RoomPolygon> rooms_;
  double cell_m_ = 0.05, x0_ = 0.0, y0_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<int16_t> cells_;
  std::vector<Overlap> overlaps_;
};

}  // namespace toponav::algorithms
