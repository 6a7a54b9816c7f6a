// The PGM reader beside OpenCV's imread: kept because OpenCV (4.6) scales a P2 image by its max
// value but not a P5 one, and says no byte offset when a header or the data is bad. These tests
// pin both: the same pixels as OpenCV where OpenCV is consistent (max value 255), one scaling
// for both encodings where it is not, and the offset in each error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "hal/sim/world_loader.h"

namespace toponav::hal::sim {
namespace {

std::string Write(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::vector<uint8_t> Pixels(const std::string& path) {
  int w = 0, h = 0;
  std::vector<uint8_t> px;
  EXPECT_TRUE(LoadPgm(path, &w, &h, &px).ok()) << path;
  return px;
}

TEST(PgmTest, MaxValue255GivesOpenCvsPixelsInBothEncodings) {
  const std::string p5 = Write("toponav_p5.pgm", std::string("P5\n# a comment\n3 2\n255\n") +
                                                     std::string("\x00\x40\x80\xc0\xfe\xff", 6));
  const std::string p2 = Write("toponav_p2.pgm", "P2\n3 2\n255\n0 64 128\n192 254 255\n");
  for (const std::string& path : {p5, p2}) {
    const cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(m.empty());
    const std::vector<uint8_t> ours = Pixels(path);
    ASSERT_EQ(ours.size(), 6u);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(ours[k], m.at<uint8_t>(k / 3, k % 3)) << path << " " << k;
  }
}

TEST(PgmTest, ASmallMaxValueScalesBothEncodingsAlike) {
  const std::string p5 =
      Write("toponav_p5_100.pgm", std::string("P5\n3 1\n100\n") + std::string("\x00\x32\x64", 3));
  const std::string p2 = Write("toponav_p2_100.pgm", "P2\n3 1\n100\n0 50 100\n");
  const std::vector<uint8_t> want = {0, 127, 255};
  EXPECT_EQ(Pixels(p5), want);
  EXPECT_EQ(Pixels(p2), want);
  // OpenCV leaves the P5 values as stored: white would read as 100, a wall.
  EXPECT_EQ(cv::imread(p5, cv::IMREAD_GRAYSCALE).at<uint8_t>(0, 2), 100);
}

TEST(PgmTest, ErrorsNameTheByteOffset) {
  int w = 0, h = 0;
  std::vector<uint8_t> px;
  const exec::Status cut =
      LoadPgm(Write("toponav_cut.pgm", std::string("P5\n3 2\n255\n") + "abc"), &w, &h, &px);
  EXPECT_NE(cut.message().find("need 6 bytes at offset 11, file has 3"), std::string::npos)
      << cut.message();
  const exec::Status pixel = LoadPgm(Write("toponav_px.pgm", "P2\n2 1\n255\n7 x\n"), &w, &h, &px);
  EXPECT_NE(pixel.message().find("bad PGM pixel 1 near byte offset"), std::string::npos)
      << pixel.message();
  const exec::Status magic = LoadPgm(Write("toponav_magic.pgm", "P6\n1 1\n255\n\x00"), &w, &h, &px);
  EXPECT_NE(magic.message().find("byte offset 0"), std::string::npos) << magic.message();
}

}  // namespace
}  // namespace toponav::hal::sim
