// The floor datasets' readers (labels.json, COLD nodes.dat/rooms.dat): the shared files load, and
// each kind of bad input is refused with the room's name or the file's line.
#include "exec/app/datasets/floor_labels.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace toponav::app::datasets {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string dir = ::testing::TempDir() + "floor_labels_test/";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + name) << text;
  return dir + name;
}

const char* kSquare =
    R"({"rooms": {"1-CR-1": {"outline": [[[0, 0, 0], [4, 0, 0]], [[4, 0, 0], [4, 3, 0]],
  [[4, 3, 0], [0, 3, 0]], [[0, 3, 0], [0, 0, 0]]]}, "1-PO-1": {"outline": [[[4, 0, 0], [8, 0, 0]],
  [[8, 0, 0], [8, 3, 0]], [[8, 3, 0], [4, 3, 0]], [[4, 3, 0], [4, 0, 0]]]}}})";

std::string Node(int id, double t, int neighbour = -1) {
  std::string line = std::to_string(id) + " 0 " + std::to_string(id) + ".0 1.0 0 0 0 0 CR " +
                     std::to_string(t) + " " + std::to_string(neighbour) + " 0.5 0";
  for (int k = 1; k < 8; ++k) line += " -1 -1.0 " + std::to_string(k);
  return line + "\n";
}

TEST(FloorLabelsTest, TheSharedCOLDFloorsLoadWithoutOverlapsAndTheirSequencesInTimeOrder) {
  const std::string base = std::string(TOPONAV_SHARED_DIR) + "/data/floorplans/";
  std::vector<algorithms::RoomPolygon> rooms;
  ASSERT_TRUE(LoadFloorLabels(base + "cold/Freiburg/seq1/labels.json", &rooms).ok());
  EXPECT_EQ(rooms.size(), 10u);
  const algorithms::RoomMap map(rooms);
  EXPECT_TRUE(CheckRoomOverlaps("labels", map).ok());
  std::vector<TopoNode> nodes;
  const exec::Status s =
      LoadColdTopomap(base + "cold_topomaps/Freiburg/seq1_cloudy1/nodes.dat", rooms, &nodes);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(nodes.size(), 88u);
  for (size_t i = 1; i < nodes.size(); ++i) EXPECT_LE(nodes[i - 1].time_s, nodes[i].time_s);
  EXPECT_EQ(nodes[0].room, "1-CR-1");
}

TEST(FloorLabelsTest, AnOpenOutlineNamesTheRoomAndTheSegments) {
  std::string text = kSquare;
  text.replace(text.find("[[4, 3, 0], [0, 3, 0]]"), 22, "[[4, 3, 0], [0, 2, 0]]");
  std::vector<algorithms::RoomPolygon> rooms;
  const exec::Status s = LoadFloorLabels(Write("open.json", text), &rooms);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("room '1-CR-1'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("not closed: a gap of 1.00 m"), std::string::npos) << s.message();
}

// A hand-drawn gap under 0.25 m is closed (the next segment's start is the vertex).
TEST(FloorLabelsTest, AGapOfAFewCentimetresIsClosed) {
  std::string text = kSquare;
  text.replace(text.find("[[4, 3, 0], [0, 3, 0]]"), 22, "[[4, 3, 0], [0, 2.8, 0]]");
  std::vector<algorithms::RoomPolygon> rooms;
  const exec::Status s = LoadFloorLabels(Write("gap.json", text), &rooms);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_FALSE(rooms.empty());
  EXPECT_EQ(rooms[0].vertices_m.size(), 4u);
}

TEST(FloorLabelsTest, OverlappingRoomsAreNamedButADoorwayMayStraddle) {
  std::string text = kSquare;
  text.replace(text.find("[[4, 0, 0], [8, 0, 0]]"), 22, "[[2, 0, 0], [8, 0, 0]]");
  text.replace(text.find("[[4, 3, 0], [4, 0, 0]]"), 22, "[[2, 3, 0], [2, 0, 0]]");
  text.replace(text.find("[[8, 3, 0], [4, 3, 0]]"), 22, "[[8, 3, 0], [2, 3, 0]]");
  const std::string path = Write("overlap.json", text);
  std::vector<algorithms::RoomPolygon> rooms;
  ASSERT_TRUE(LoadFloorLabels(path, &rooms).ok());
  const exec::Status s = CheckRoomOverlaps(path, algorithms::RoomMap(rooms));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'1-CR-1' and '1-PO-1' overlap"), std::string::npos) << s.message();
  rooms[1].name = "1-DW-1";
  EXPECT_TRUE(CheckRoomOverlaps(path, algorithms::RoomMap(rooms)).ok());
}

TEST(FloorLabelsTest, NotJsonGivesTheByteOffset) {
  std::vector<algorithms::RoomPolygon> rooms;
  const exec::Status s =
      LoadFloorLabels(Write("bad.json", "{\"rooms\": {\"a\": [1, 2,, ]}}"), &rooms);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("byte 23"), std::string::npos) << s.message();
}

TEST(FloorLabelsTest, BadNodeSequencesNameTheLine) {
  std::vector<algorithms::RoomPolygon> rooms;
  ASSERT_TRUE(LoadFloorLabels(Write("ok.json", kSquare), &rooms).ok());
  std::vector<TopoNode> nodes;
  const auto error = [&](const std::string& dir, const std::string& nodes_text,
                         const std::string& rooms_text) {
    std::filesystem::create_directories(::testing::TempDir() + "floor_labels_test/" + dir);
    Write(dir + "/rooms.dat", rooms_text);
    const exec::Status s = LoadColdTopomap(Write(dir + "/nodes.dat", nodes_text), rooms, &nodes);
    return s.ok() ? std::string("ok") : s.message();
  };
  EXPECT_EQ(error("good", Node(0, 5.0, 1) + Node(1, 2.0, 0), "0 1-CR-1\n1 1-PO-1\n"), "ok");
  EXPECT_EQ(nodes[0].id, 1);  // sorted by time
  EXPECT_NE(error("nb", Node(0, 1.0, 7) + Node(1, 2.0), "").find("nodes.dat:1: neighbour id 7"),
            std::string::npos);
  EXPECT_NE(error("dup", Node(0, 1.0) + Node(0, 2.0), "").find("nodes.dat:2: duplicate node id"),
            std::string::npos);
  EXPECT_NE(
      error("time", Node(0, 1.0) + "1 0 1 1 0 0 0 0 CR nan -1 -1 0\n", "").find("nodes.dat:2:"),
      std::string::npos);
  EXPECT_NE(error("room", Node(0, 1.0) + Node(1, 2.0), "0 1-CR-1\n1 1-KT-9\n")
                .find("rooms.dat:2: room '1-KT-9' is not in the labels"),
            std::string::npos);
  EXPECT_NE(error("id", Node(0, 1.0), "3 1-CR-1\n").find("rooms.dat:1: node id 3"),
            std::string::npos);
}

}  // namespace
}  // namespace toponav::app::datasets
