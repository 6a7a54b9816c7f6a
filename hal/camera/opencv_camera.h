// The real omnidirectional camera over OpenCV's VideoCapture. A capture thread grabs frames
// (VideoCapture::read blocks for up to a frame period, so it never runs in the frame loop),
// unwraps the mirror image to a 640 x 142 panorama and queues it as an encoded frame
// (frame_codec.h); Read() hands the bytes to StreamCamera without blocking. Old frames are
// dropped when the reader falls behind (at most two are queued).
//
// Unwrapping: panorama column u looks at azimuth theta = 2 pi u / W - pi, row v at radius
// r = r_max - (r_max - r_min) v / (H - 1) around the mirror centre (cx, cy); the pixel is
// sampled bilinearly at (cx + r cos theta, cy - r sin theta) (image y points down).
#pragma once

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <thread>
#include <vector>

#include "exec/byte_stream.h"

namespace toponav::hal::camera {

struct UnwrapParams {
  double center_x_px = -1.0;  // < 0: the image centre
  double center_y_px = -1.0;
  double radius_min_px = -1.0;  // < 0: 12 % of the shorter side
  double radius_max_px = -1.0;  // < 0: 48 % of the shorter side
};

// The remap tables for an input of `size` (CV_32FC1 maps of the panorama's size).
void BuildUnwrapMaps(cv::Size size, const UnwrapParams& params, int width, int height,
                     cv::Mat* map_x, cv::Mat* map_y);

class OpenCvCameraSource final : public exec::ByteStream {
 public:
  OpenCvCameraSource(int index, const UnwrapParams& params);
  ~OpenCvCameraSource() override;
  // Opens the device and starts the capture thread; false with *error when it cannot.
  bool Start(std::string* error);
  size_t Read(std::span<uint8_t> out) override;
  bool Write(std::span<const uint8_t> /*bytes*/) override { return true; }

 private:
  void Loop();
  int index_;
  UnwrapParams params_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::deque<std::vector<uint8_t>> queue_;
  size_t front_offset_ = 0;
  std::unique_ptr<cv::VideoCapture> capture_;
};

}  // namespace toponav::hal::camera
