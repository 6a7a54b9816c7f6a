#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "exec/byte_stream.h"
#include "hal/camera/frame_codec.h"
#include "hal/camera/opencv_camera.h"
#include "hal/sim/sim_camera.h"

namespace toponav::hal::camera {
namespace {

std::vector<uint8_t> Frame(int w, int h, uint32_t seq, uint8_t fill) {
  std::vector<uint8_t> pixels(static_cast<size_t>(w) * h, fill);
  std::vector<uint8_t> out;
  EncodeFrame(w, h, seq, pixels, &out);
  return out;
}

TEST(CameraTest, StreamCameraDecodesResyncsAndRejectsBadFrames) {
  exec::BytePipe pipe(1 << 20);
  exec::PipeStream port(&pipe, nullptr);
  StreamCamera camera(&port);
  const auto good = Frame(Panorama::kWidth, Panorama::kHeight, 7, 99);
  auto corrupt = Frame(Panorama::kWidth, Panorama::kHeight, 8, 50);
  corrupt[5000] ^= 0x10;
  const auto small = Frame(320, 71, 9, 10);  // a frame of the wrong size
  const std::string garbage = "noise TCA";
  pipe.Push({reinterpret_cast<const uint8_t*>(garbage.data()), garbage.size()});
  pipe.Push(corrupt);
  pipe.Push(small);
  pipe.Push(good);
  Panorama p;
  int got = 0;
  for (int i = 0; i < 10; ++i) got += camera.Poll(&p) ? 1 : 0;
  EXPECT_EQ(got, 1);
  EXPECT_EQ(p.device_seq, 7U);
  EXPECT_EQ(p.gray[1234], 99);
  EXPECT_EQ(camera.health().frames_ok, 1U);
  EXPECT_EQ(camera.health().bad_frames, 2U);
}

TEST(CameraTest, UnwrapMapsARingToAColumnOfThePanorama) {
  // A raw image with one bright radial spoke at azimuth +90 degrees (straight up in the image).
  cv::Mat raw(480, 640, CV_8UC1, cv::Scalar(0));
  cv::line(raw, {320, 240}, {320, 0}, cv::Scalar(255), 3);
  cv::Mat mx, my, pano;
  BuildUnwrapMaps(raw.size(), {}, Panorama::kWidth, Panorama::kHeight, &mx, &my);
  cv::remap(raw, pano, mx, my, cv::INTER_LINEAR);
  // theta = 2 pi u / W - pi = +pi/2 at u = 3W/4.
  const int u = 3 * Panorama::kWidth / 4;
  EXPECT_GT(pano.at<uint8_t>(Panorama::kHeight / 2, u), 200);
  EXPECT_EQ(pano.at<uint8_t>(Panorama::kHeight / 2, Panorama::kWidth / 4), 0);
}

TEST(CameraTest, SimulatedPanoramaDependsOnPoseNotOnTime) {
  algorithms::OccupancyGrid room(100, 100, 0.05, 0, 0);
  for (int i = 0; i < 100; ++i) {
    room.Set(i, 0, true);
    room.Set(i, 99, true);
    room.Set(0, i, true);
    room.Set(99, i, true);
  }
  sim::SimCameraParams params;
  params.noise_stddev = 0.0;
  sim::SimCamera cam(params, 1);
  Panorama a, b, c;
  cam.Render(room, 2.5, 2.5, 0.0, &a);
  cam.Render(room, 2.5, 2.5, 0.0, &b);
  cam.Render(room, 2.5, 2.5, M_PI / 2, &c);
  EXPECT_EQ(a.gray, b.gray);
  // Turning by 90 degrees shifts the panorama by a quarter of its width.
  int same = 0;
  for (int v = 0; v < Panorama::kHeight; ++v) {
    for (int u = 0; u < Panorama::kWidth; ++u) {
      const int shifted = (u + Panorama::kWidth / 4) % Panorama::kWidth;
      same += a.gray[v * Panorama::kWidth + shifted] == c.gray[v * Panorama::kWidth + u] ? 1 : 0;
    }
  }
  EXPECT_GT(same, Panorama::kWidth * Panorama::kHeight * 95 / 100);
}

}  // namespace
}  // namespace toponav::hal::camera
