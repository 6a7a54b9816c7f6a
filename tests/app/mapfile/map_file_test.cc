// The map file (docs/map_format.md): a round trip keeps every value, and every kind of damage is
// refused with the byte offset or the version; the atomic write leaves no temporary behind.
// The places built over an explored node sequence (topo_map_build.h); the PGM export.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "algorithms/topomap/topo_map_build.h"
#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/map_tools.h"
#include "tests/support/temp_dir.h"

namespace toponav::app::mapfile {
namespace {

namespace fs = std::filesystem;
using algorithms::TopoMap;

fs::path TempDir(const std::string& name) { return toponav::testing::TempDir("map_file", name); }

// A scan from (ox, 0) inside a circular room of radius r centred at the origin (720 beams).
void RingScan(double ox, double r, std::vector<float>* xs, std::vector<float>* ys) {
  for (int i = 0; i < 720; ++i) {
    const double a = i * M_PI / 360.0, ux = std::cos(a), uy = std::sin(a);
    const double b = ox * ux, t = -b + std::sqrt(b * b - (ox * ox - r * r));
    xs->push_back(static_cast<float>(t * ux));
    ys->push_back(static_cast<float>(t * uy));
  }
}

// A small map with every section filled.
TopoMap SmallMap() {
  TopoMap m;
  m.frame = "odom at the mission's start";
  m.has_world_origin = true;
  m.world_origin = {5.0, 3.0, 0.25};
  for (int i = 0; i < 3; ++i) {
    algorithms::TopoNode n;
    n.pose = {1.5 * i, 0.25 * i, 0.1 * i};
    n.xs = {1.0f, 2.0f + static_cast<float>(i), -0.5f};
    n.ys = {0.0f, 1.0f, 3.0f};
    if (i == 1) n.descriptor = {0.5f, 0.25f};
    n.place = i < 2 ? 0 : 1;
    m.nodes.push_back(n);
  }
  m.edges = {{0, 1, {1.5, 0.25, 0.1}, 1.52}, {1, 2, {1.5, 0.25, 0.1}, 1.52}};
  m.places = {{0.75, 0.125, 2, 0}, {3.0, 0.5, 1, 1}};
  m.memory.dims = 2;
  m.memory.means = {{0.1f, 0.2f}, {0.3f, 0.4f}};
  m.memory.frames = {2, 1};
  m.memory.pi = {1, 1};
  m.memory.lambda = {0.28, std::numeric_limits<double>::infinity()};
  m.levels = {{0.0, 2, {0, 1}}, {2.3, 1, {0, 0}}};
  return m;
}

std::string Decoded(const std::vector<uint8_t>& bytes, TopoMap* out = nullptr) {
  TopoMap m;
  const exec::Status s = DecodeMap(bytes, "m.tpm", out == nullptr ? &m : out);
  return s.ok() ? "ok" : s.message();
}

TEST(MapFileTest, RoundTripKeepsEveryValue) {
  const TopoMap m = SmallMap();
  TopoMap back;
  ASSERT_EQ(Decoded(EncodeMap(m), &back), "ok");
  EXPECT_EQ(back.frame, m.frame);
  ASSERT_TRUE(back.has_world_origin);
  EXPECT_EQ(back.world_origin.yaw_rad, 0.25);
  ASSERT_EQ(back.nodes.size(), 3u);
  EXPECT_EQ(back.nodes[2].pose.x_m, 3.0);
  EXPECT_EQ(back.nodes[2].xs, m.nodes[2].xs);
  EXPECT_EQ(back.nodes[1].descriptor, m.nodes[1].descriptor);
  EXPECT_EQ(back.nodes[2].place, 1);
  ASSERT_EQ(back.edges.size(), 2u);
  EXPECT_EQ(back.edges[1].to, 2u);
  EXPECT_EQ(back.edges[1].cost_m, 1.52);
  ASSERT_EQ(back.places.size(), 2u);
  EXPECT_EQ(back.places[1].centroid_x_m, 3.0);
  EXPECT_EQ(back.memory.means[1], m.memory.means[1]);
  EXPECT_TRUE(std::isinf(back.memory.lambda[1]));
  ASSERT_EQ(back.levels.size(), 2u);
  EXPECT_EQ(back.levels[1].height_m, 2.3);
  EXPECT_EQ(back.levels[1].cluster, (std::vector<int32_t>{0, 0}));
  EXPECT_EQ(EncodeMap(back), EncodeMap(m));  // bit for bit
}

TEST(MapFileTest, EveryTruncationIsRefusedWithAnOffset) {
  const std::vector<uint8_t> bytes = EncodeMap(SmallMap());
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<ptrdiff_t>(n));
    const std::string e = Decoded(cut);
    EXPECT_NE(e.find("m.tpm: byte offset "), std::string::npos) << n << ": " << e;
  }
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_NE(Decoded(longer).find("unexpected bytes after the last section"), std::string::npos);
}

TEST(MapFileTest, AFlippedByteInASectionIsACorruptSectionAtItsOffset) {
  const std::vector<uint8_t> bytes = EncodeMap(SmallMap());
  // The NODE section's payload starts after the header (16), META's header (16) and payload.
  uint64_t meta_len = 0;
  std::memcpy(&meta_len, bytes.data() + 16 + 8, 8);
  const size_t node_payload = 16 + 16 + meta_len + 16;
  std::vector<uint8_t> bad = bytes;
  bad[node_payload + 5] ^= 0x40;
  EXPECT_EQ(Decoded(bad), "m.tpm: byte offset " + std::to_string(node_payload) +
                              ": section NODE is corrupt (checksum mismatch)");
}

TEST(MapFileTest, OtherVersionsAndOtherFilesAreNamed) {
  std::vector<uint8_t> bytes = EncodeMap(SmallMap());
  bytes[8] = 2;
  EXPECT_EQ(Decoded(bytes), "m.tpm: byte offset 8: map file version 2, this build reads 1");
  bytes[0] = 'X';
  EXPECT_NE(Decoded(bytes).find("byte offset 0: not a toponav map file"), std::string::npos);
}

TEST(MapFileTest, ReferencesOutOfRangeAreRefusedThoughTheChecksumsHold) {
  TopoMap m = SmallMap();
  m.edges[1].to = 7;
  EXPECT_EQ(Decoded(EncodeMap(m)), "m.tpm: EDGE: edge 1 names node 7 of 3");
  m = SmallMap();
  m.nodes[0].place = 5;
  EXPECT_EQ(Decoded(EncodeMap(m)), "m.tpm: NODE: node 0 names place 5 of 2");
  m = SmallMap();
  m.levels[1].cluster[1] = 3;  // level 1 has one cluster
  EXPECT_NE(Decoded(EncodeMap(m)).find("cluster 3 is not below the level's size 1"),
            std::string::npos);
  m = SmallMap();
  m.memory.pi[0] = 0;  // a pointer must point up
  EXPECT_NE(Decoded(EncodeMap(m)).find("memory entry 0: not a SLINK pointer"), std::string::npos);
  m = SmallMap();
  m.nodes[1].pose.x_m = std::nan("");
  EXPECT_NE(Decoded(EncodeMap(m)).find("node pose is not finite"), std::string::npos);
}

TEST(MapFileTest, WriteIsAtomicAndReadNamesTheFile) {
  const fs::path dir = TempDir("write");
  const std::string path = (dir / "m.tpm").string();
  ASSERT_TRUE(WriteMapFile(path, SmallMap()).ok());
  TopoMap two = SmallMap();
  two.nodes.pop_back();
  two.edges.pop_back();
  ASSERT_TRUE(WriteMapFile(path, two).ok());  // replaces the first
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  TopoMap back;
  ASSERT_TRUE(ReadMapFile(path, &back).ok());
  EXPECT_EQ(back.nodes.size(), 2u);
  const exec::Status missing = ReadMapFile((dir / "none.tpm").string(), &back);
  EXPECT_NE(missing.message().find("none.tpm: cannot read map: no such file"), std::string::npos);
  EXPECT_FALSE(WriteMapFile((dir / "no" / "such" / "m.tpm").string(), two).ok());
}

// Two rooms of different size (a scan of a 1.2 m and of a 3.5 m circle), visited A, B, A: two
// places, the second visit of A recognized as A, and a level above with one cluster.
TEST(TopoMapBuildTest, RoomsBecomePlacesAndARevisitIsRecognized) {
  TopoMap m;
  const std::vector<int> room = {0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < room.size(); ++i) {
    algorithms::TopoNode n;
    const double k = static_cast<double>(i);
    n.pose = {room[i] == 0 ? 0.1 * k : 10.0 + 0.1 * k, 0.0, 0.0};
    RingScan(0.05 * static_cast<double>(i % 3), room[i] == 0 ? 1.2 : 3.5, &n.xs, &n.ys);
    m.nodes.push_back(n);
    if (i > 0) m.edges.push_back({static_cast<uint32_t>(i - 1), static_cast<uint32_t>(i), {}, 1.0});
  }
  algorithms::TopoBuildParams p;
  p.detect_features.harmonics = 1;
  p.detect_features.w_camera = 0.0;
  p.detect_features.w_laser = 1.0;
  p.memory_features = p.detect_features;
  p.detector.tau_c = 0.3;
  p.detector.tau_w = 2;
  p.detector.tau_n = 1;
  p.detector.tau_p = 3;
  p.detector.tau_m = 0.0;  // appearance alone: no mean test, no visual connectivity
  p.boundary.tau_v = 0.0;
  p.memory.tau_r = 0.3;
  algorithms::BuildPlaces(p, {}, &m);
  ASSERT_EQ(m.places.size(), 2u);
  for (size_t i = 0; i < room.size(); ++i) {
    EXPECT_EQ(m.nodes[i].place, m.nodes[room[i] == 0 ? 0 : 5].place) << "node " << i;
  }
  EXPECT_NE(m.nodes[0].place, m.nodes[5].place);
  EXPECT_EQ(m.places[static_cast<size_t>(m.nodes[0].place)].nodes, 10u);
  ASSERT_GE(m.levels.size(), 2u);
  EXPECT_EQ(m.levels.back().size, 1u);
  EXPECT_EQ(Decoded(EncodeMap(m)), "ok");
}

// The export: the node's cell is free, a wall return's cell occupied, in map_server's values.
TEST(MapExportTest, ScansBecomeAMapServerGrid) {
  TopoMap m;
  algorithms::TopoNode n;
  n.pose = {2.0, 1.0, 0.0};
  RingScan(0.0, 2.0, &n.xs, &n.ys);
  m.nodes.push_back(n);
  const fs::path dir = TempDir("export");
  const std::string stem = (dir / "grid").string();
  ASSERT_TRUE(ExportPgm(m, stem, 0.1, 5.6).ok());
  std::ifstream yaml(stem + ".yaml");
  std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("image: grid.pgm"), std::string::npos);
  EXPECT_NE(text.find("resolution: 0.1"), std::string::npos);
  std::ifstream pgm(stem + ".pgm", std::ios::binary);
  std::string magic, comment;
  int w = 0, h = 0, max = 0;
  pgm >> magic;
  pgm.ignore(1);
  std::getline(pgm, comment);
  pgm >> w >> h >> max;
  pgm.ignore(1);
  ASSERT_EQ(magic, "P5");
  EXPECT_NEAR(w, 41, 2);  // the 2 m circle's diameter plus its wall, at 0.1 m
  std::vector<unsigned char> px(static_cast<size_t>(w * h));
  pgm.read(reinterpret_cast<char*>(px.data()), static_cast<std::streamsize>(px.size()));
  auto at = [&](double fx, double fy) {  // fractions of the image, from the bottom left
    const int cx = static_cast<int>(fx * (w - 1)), cy = static_cast<int>(fy * (h - 1));
    return px[static_cast<size_t>((h - 1 - cy) * w + cx)];
  };
  EXPECT_EQ(at(0.5, 0.5), 254);    // the node
  EXPECT_EQ(at(0.0, 0.5), 0);      // the wall on the left
  EXPECT_EQ(at(0.02, 0.02), 205);  // outside the circle: never seen
}

}  // namespace
}  // namespace toponav::app::mapfile
