// Vectors from ../shared/docs/protocols.md section 2 and the real URG-04LX capture in
// ../shared/data/hokuyo_scip2/.
#include "hal/urg/scip_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace toponav::hal::urg {
namespace {

std::span<const uint8_t> Bytes(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kData = TOPONAV_SHARED_DIR "/data/hokuyo_scip2/";

TEST(ScipProtocolTest, SumsOfTheWikiSamples) {
  EXPECT_EQ(ScipSum("00"), 'P');
  EXPECT_EQ(ScipSum("99"), 'b');
  EXPECT_EQ(ScipSum("DMIN:20"), '4');
  EXPECT_EQ(ScipSum("AMIN:44"), '7');
  EXPECT_EQ(ScipSum("AMAX:725"), 'o');
  EXPECT_EQ(ScipSum("AFRT:384"), '6');
  EXPECT_EQ(ScipSum("SCAN:600"), 'e');
}

TEST(ScipProtocolTest, CharacterEncodingRoundTrips) {
  std::string s;
  ScipEncode(1234, 2, &s);
  EXPECT_EQ(s, "CB");
  s.clear();
  ScipEncode(5432, 3, &s);
  EXPECT_EQ(s, "1Dh");
  s.clear();
  ScipEncode(16000000, 4, &s);
  EXPECT_EQ(s, "m2@0");
  uint32_t v = 0;
  ASSERT_TRUE(ScipDecode("m2@0", &v));
  EXPECT_EQ(v, 16000000U);
  EXPECT_FALSE(
      ScipDecode("\x7f"
                 "0",
                 &v));
}

TEST(ScipProtocolTest, CommandBuilders) {
  EXPECT_EQ(GdCommand(384, 386, 1), "GD0384038601\n");
  EXPECT_EQ(MdCommand(44, 725, 0, 0, 0), "MD0044072500000\n");
}

TEST(ScipProtocolTest, GdVectorDecodes) {
  const std::string reply = "GD0384038601\n00P\n0N90W\n0?X0?Y1Dh\\\n\n";
  ReplyParser parser;
  parser.Push(Bytes(reply));
  ScipReply r;
  ASSERT_TRUE(parser.Next(&r));
  EXPECT_EQ(r.error, ScipReply::Error::kNone);
  EXPECT_EQ(r.status, "00");
  ScipScan scan;
  ASSERT_TRUE(DecodeScan(r, &scan));
  EXPECT_EQ(scan.timestamp_ms, 123456U);
  EXPECT_EQ(scan.values, (std::vector<uint32_t>{1000, 1001, 5432}));
  EXPECT_FALSE(parser.Next(&r));
}

TEST(ScipProtocolTest, BadSumIsRejected) {
  ReplyParser parser;
  parser.Push(Bytes(std::string("PP\n00P\nAMAX:725;j\n\n")));
  ScipReply r;
  ASSERT_TRUE(parser.Next(&r));
  EXPECT_EQ(r.error, ScipReply::Error::kSum);
  parser.Push(Bytes(std::string("PP\n00P\nAMAX:725;o\n\n")));
  ASSERT_TRUE(parser.Next(&r));
  EXPECT_EQ(r.error, ScipReply::Error::kNone);
  ASSERT_EQ(r.line_count, 1U);
  EXPECT_EQ(r.lines[0], "AMAX:725");
}

TEST(ScipProtocolTest, RealUrg04lxCaptureDecodesExactly) {
  const std::string capture = ReadFile(kData + "urg04lx_ug01_GD0044072501_capture_A.txt");
  ASSERT_FALSE(capture.empty());
  std::ifstream expected_in(kData + "capture_A_decoded_mm.txt");
  std::vector<uint32_t> expected;
  for (std::string line; std::getline(expected_in, line);) {
    if (!line.empty() && line[0] != '#')
      expected.push_back(static_cast<uint32_t>(std::stoul(line)));
  }
  ASSERT_EQ(expected.size(), 682U);
  ReplyParser parser;
  // In pieces of 13 bytes, as a serial port would deliver them.
  for (size_t i = 0; i < capture.size(); i += 13) {
    parser.Push(Bytes(capture.substr(i, 13)));
  }
  parser.Push(Bytes(std::string("\n")));  // the capture file may lack the final empty line
  ScipReply r;
  ASSERT_TRUE(parser.Next(&r));
  ASSERT_EQ(r.error, ScipReply::Error::kNone);
  ScipScan scan;
  ASSERT_TRUE(DecodeScan(r, &scan));
  EXPECT_EQ(scan.timestamp_ms, 11149560U);
  EXPECT_EQ(scan.start_step, 44);
  EXPECT_EQ(scan.end_step, 725);
  EXPECT_EQ(scan.values, expected);
}

TEST(ScipProtocolTest, SpecExampleRepliesAllCheck) {
  const std::string text = ReadFile(kData + "scip2_spec_example_responses.txt");
  std::string replies;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("#") || line.starts_with("===")) continue;
    replies += line + "\n";
  }
  ReplyParser parser;
  parser.Push(Bytes(replies));
  ScipReply r;
  int n = 0;
  while (parser.Next(&r)) {
    EXPECT_EQ(r.error, ScipReply::Error::kNone) << r.echo;
    ++n;
  }
  EXPECT_EQ(n, 8);
}

TEST(ScipProtocolTest, ErrorCodesMapToNaNOrInfNeverZero) {
  EXPECT_TRUE(std::isinf(ScipRangeToMetres(0)));
  for (uint32_t code = 1; code < 20; ++code) EXPECT_TRUE(std::isnan(ScipRangeToMetres(code)));
  EXPECT_FLOAT_EQ(ScipRangeToMetres(20), 0.02F);
  EXPECT_FLOAT_EQ(ScipRangeToMetres(5600), 5.6F);
}

TEST(ScipProtocolTest, GarbageThenReplyResyncs) {
  ReplyParser parser;
  parser.Push(Bytes(std::string("\x01\x02zz\n\nGD0384038601\n00P\n0N90W\n0?X0?Y1Dh\\\n\n")));
  ScipReply r;
  ASSERT_TRUE(parser.Next(&r));
  EXPECT_NE(r.error, ScipReply::Error::kNone);  // the garbage line
  ASSERT_TRUE(parser.Next(&r));
  EXPECT_EQ(r.error, ScipReply::Error::kNone);
  EXPECT_EQ(r.echo, "GD0384038601");
}

}  // namespace
}  // namespace toponav::hal::urg
