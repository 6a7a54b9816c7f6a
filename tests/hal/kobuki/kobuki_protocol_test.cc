// Vectors from ../shared/docs/protocols.md section 1.
#include "hal/kobuki/kobuki_protocol.h"
#include "hal/kobuki/kobuki_base.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace toponav::hal::kobuki {
namespace {

using Bytes = std::vector<uint8_t>;

Bytes Control(double v, double w) {
  std::array<uint8_t, kMaxFrameBytes> out{};
  const size_t n = EncodeBaseControl(ToBaseControl(v, w), out);
  return Bytes(out.begin(), out.begin() + static_cast<ptrdiff_t>(n));
}

TEST(KobukiProtocolTest, BaseControlVectors) {
  EXPECT_EQ(Control(0.1, 0.0), (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x64, 0x00, 0x00, 0x00, 0x67}));
  EXPECT_EQ(Control(0.0, 1.0), (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x73, 0x00, 0x01, 0x00, 0x71}));
  EXPECT_EQ(Control(0.0, -1.0),
            (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x8D, 0xFF, 0x01, 0x00, 0x70}));
  EXPECT_EQ(Control(0.2, 0.5), (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x01, 0x01, 0x90, 0x01, 0x92}));
  EXPECT_EQ(Control(0.0, 0.0), (Bytes{0xAA, 0x55, 0x06, 0x01, 0x04, 0x00, 0x00, 0x00, 0x00, 0x03}));
}

TEST(KobukiProtocolTest, BaseControlClampsAndRejectsNaN) {
  const BaseControl big = ToBaseControl(100.0, 0.0);
  EXPECT_EQ(big.speed_mm_s, 32767);
  const BaseControl nan = ToBaseControl(std::nan(""), 1.0);
  EXPECT_EQ(nan.speed_mm_s, 0);
  EXPECT_EQ(nan.radius_mm, 0);
}

TEST(KobukiProtocolTest, MockInverseRecoversCommand) {
  for (auto [v, w] : {std::pair{0.3, 0.0}, {0.0, 1.2}, {0.2, 0.5}, {-0.2, 0.4}, {0.25, -0.8}}) {
    double v2 = 0, w2 = 0;
    FromBaseControl(ToBaseControl(v, w), &v2, &w2);
    EXPECT_NEAR(v2, v, 0.003) << v << " " << w;
    EXPECT_NEAR(w2, w, 0.01) << v << " " << w;
  }
}

TEST(KobukiProtocolTest, OtherCommandVectors) {
  std::array<uint8_t, kMaxFrameBytes> out{};
  size_t n = EncodeRequestExtra(0x0B, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<ptrdiff_t>(n)),
            (Bytes{0xAA, 0x55, 0x04, 0x09, 0x02, 0x0B, 0x00, 0x04}));
  n = EncodeGpOutput(0x00F0 | 0x0200, out);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + static_cast<ptrdiff_t>(n)),
            (Bytes{0xAA, 0x55, 0x04, 0x0C, 0x02, 0xF0, 0x02, 0xF8}));
}

const Bytes kFeedback81 = {0xAA, 0x55, 0x4D, 0x01, 0x0F, 0xC0, 0xE8, 0x00, 0x00, 0x00, 0xE8, 0x03,
                           0xFA, 0xFF, 0x00, 0x00, 0x00, 0x00, 0xA5, 0x00, 0x03, 0x03, 0x00, 0x00,
                           0x00, 0x04, 0x07, 0x28, 0x23, 0x6A, 0xFF, 0x00, 0x00, 0x00, 0x05, 0x06,
                           0xD0, 0x07, 0x34, 0x08, 0x02, 0x08, 0x06, 0x02, 0x05, 0x06, 0x0D, 0x0E,
                           0x12, 0x06, 0x0A, 0x00, 0xEC, 0xFF, 0x2C, 0x01, 0x0C, 0x00, 0xEE, 0xFF,
                           0x2A, 0x01, 0x10, 0x10, 0,    0,    0,    0,    0,    0,    0,    0,
                           0,    0,    0,    0,    0,    0,    0,    0,    0x4D};

TEST(KobukiProtocolTest, Decodes81ByteFeedbackVector) {
  ASSERT_EQ(kFeedback81.size(), 81U);
  FrameParser parser;
  parser.Push(kFeedback81);
  ASSERT_EQ(parser.Next(), FrameParser::Event::kFrame);
  Feedback f;
  ASSERT_TRUE(DecodeFeedback(parser.payload(), &f));
  EXPECT_EQ(f.base.device_time_ms, 59584);
  EXPECT_EQ(f.base.left_encoder, 1000);
  EXPECT_EQ(f.base.right_encoder, 65530);
  EXPECT_NEAR(f.base.battery_v, 16.5, 1e-9);
  EXPECT_NEAR(f.base.gyro_angle_rad * 180.0 / M_PI, 90.0, 1e-9);
  EXPECT_NEAR(f.base.gyro_rate_radps * 180.0 / M_PI, -1.5, 1e-9);
  EXPECT_EQ(f.base.cliff_adc, (std::array<uint16_t, 3>{2000, 2100, 2050}));
  EXPECT_NEAR(f.base.current_a[0], 0.05, 1e-12);
  EXPECT_NEAR(f.base.current_a[1], 0.06, 1e-12);
  ASSERT_EQ(f.gyro_samples, 2);
  // Robot frame: x = -k*y, y = k*x, z = k*z for the raw (10, -20, 300).
  EXPECT_NEAR(f.gyro_dps[0][0], 0.175, 1e-12);
  EXPECT_NEAR(f.gyro_dps[0][1], 0.0875, 1e-12);
  EXPECT_NEAR(f.gyro_dps[0][2], 2.625, 1e-12);
  EXPECT_TRUE(f.has_dock_ir && f.has_gp_input);
}

TEST(KobukiProtocolTest, ResyncsAfterGarbageAndBadChecksum) {
  Bytes stream = {0x00, 0xAA, 0x13, 0x55, 0xAA};  // garbage, including a lone AA
  Bytes bad = kFeedback81;
  bad[10] ^= 0x01;  // checksum now wrong
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), kFeedback81.begin(), kFeedback81.end());
  FrameParser parser;
  int frames = 0, checksum_errors = 0;
  // Feed in awkward pieces to exercise partial frames.
  for (size_t i = 0; i < stream.size(); i += 7) {
    parser.Push({stream.data() + i, std::min<size_t>(7, stream.size() - i)});
    for (;;) {
      const auto e = parser.Next();
      if (e == FrameParser::Event::kNone) break;
      if (e == FrameParser::Event::kFrame) ++frames;
      if (e == FrameParser::Event::kChecksumError) ++checksum_errors;
    }
  }
  EXPECT_EQ(frames, 1);
  EXPECT_GE(checksum_errors, 1);
}

TEST(KobukiProtocolTest, MalformedSubPayloadIsRejectedUnknownIsSkipped) {
  Feedback f;
  const Bytes overrun = {0x01, 0x0F, 0x00};
  EXPECT_FALSE(DecodeFeedback(overrun, &f));
  const Bytes unknown = {0x63, 0x02, 0xAB, 0xCD, 0x06, 0x02, 0x01, 0x02};
  ASSERT_TRUE(DecodeFeedback(unknown, &f));
  EXPECT_EQ(f.unknown_subpayloads, 1);
  EXPECT_TRUE(f.has_current);
}

}  // namespace
}  // namespace toponav::hal::kobuki

namespace toponav::hal::kobuki {
namespace {

class Capture final : public exec::ByteStream {
 public:
  size_t Read(std::span<uint8_t>) override { return 0; }
  bool Write(std::span<const uint8_t> b) override {
    bytes.assign(b.begin(), b.end());
    return true;
  }
  std::vector<uint8_t> bytes;
};

TEST(KobukiBaseTest, LedsKeepThePowerRailsOnAndSoundsEncode) {
  Capture port;
  KobukiBase base(&port);
  ASSERT_TRUE(base.SetLeds(0x02));  // LED1 green: the protocols.md vector, rails 0x00F0 kept
  EXPECT_EQ(port.bytes, (std::vector<uint8_t>{0xAA, 0x55, 0x04, 0x0C, 0x02, 0xF0, 0x02, 0xF8}));
  ASSERT_TRUE(base.SetLeds(0x00));
  EXPECT_EQ(base.gp_output_word(), 0x00F0);
  ASSERT_TRUE(base.PlaySound(4));
  EXPECT_EQ(port.bytes, (std::vector<uint8_t>{0xAA, 0x55, 0x03, 0x04, 0x01, 0x04, 0x02}));
  EXPECT_FALSE(base.PlaySound(9));
}

}  // namespace
}  // namespace toponav::hal::kobuki
