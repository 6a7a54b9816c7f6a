#include "hal/camera/opencv_camera.h"

#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "hal/camera.h"
#include "hal/camera/frame_codec.h"

namespace toponav::hal::camera {

void BuildUnwrapMaps(cv::Size size, const UnwrapParams& p, int width, int height, cv::Mat* map_x,
                     cv::Mat* map_y) {
  const double shorter = std::min(size.width, size.height);
  const double cx = p.center_x_px >= 0 ? p.center_x_px : 0.5 * size.width;
  const double cy = p.center_y_px >= 0 ? p.center_y_px : 0.5 * size.height;
  const double r_min = p.radius_min_px >= 0 ? p.radius_min_px : 0.12 * shorter;
  const double r_max = p.radius_max_px >= 0 ? p.radius_max_px : 0.48 * shorter;
  map_x->create(height, width, CV_32FC1);
  map_y->create(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v) {
    const double r = r_max - (r_max - r_min) * v / std::max(1, height - 1);
    for (int u = 0; u < width; ++u) {
      const double theta = 2.0 * M_PI * u / width - M_PI;
      map_x->at<float>(v, u) = static_cast<float>(cx + r * std::cos(theta));
      map_y->at<float>(v, u) = static_cast<float>(cy - r * std::sin(theta));
    }
  }
}

OpenCvCameraSource::OpenCvCameraSource(int index, const UnwrapParams& params)
    : index_(index), params_(params) {}

OpenCvCameraSource::~OpenCvCameraSource() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

bool OpenCvCameraSource::Start(std::string* error) {
  try {
    capture_ = std::make_unique<cv::VideoCapture>(index_);
    if (!capture_->isOpened()) {
      *error = "camera " + std::to_string(index_) + ": cannot open (VideoCapture)";
      return false;
    }
  } catch (const cv::Exception& e) {
    *error = "camera " + std::to_string(index_) + ": " + e.what();
    return false;
  }
  thread_ = std::thread([this] { Loop(); });
  return true;
}

void OpenCvCameraSource::Loop() {
  cv::Mat frame, gray, map_x, map_y, panorama;
  uint32_t seq = 0;
  std::vector<uint8_t> encoded;
  while (!stop_) {
    try {
      if (!capture_->read(frame) || frame.empty()) continue;
      if (frame.channels() == 3) {
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
      } else {
        gray = frame;
      }
      if (map_x.empty() || map_x.cols != Panorama::kWidth || gray.size() != frame.size()) {
        BuildUnwrapMaps(gray.size(), params_, Panorama::kWidth, Panorama::kHeight, &map_x, &map_y);
      }
      cv::remap(gray, panorama, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
      encoded.clear();
      EncodeFrame(panorama.cols, panorama.rows, seq++,
                  {panorama.data, static_cast<size_t>(panorama.total())}, &encoded);
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.size() >= 2) {
        queue_.pop_front();
        front_offset_ = 0;
      }
      queue_.push_back(encoded);
    } catch (const cv::Exception&) {
      // A failed grab is a missing frame; the StreamCamera's timeout reports it.
    }
  }
}

size_t OpenCvCameraSource::Read(std::span<uint8_t> out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (queue_.empty()) return 0;
  const std::vector<uint8_t>& f = queue_.front();
  const size_t n = std::min(out.size(), f.size() - front_offset_);
  std::memcpy(out.data(), f.data() + front_offset_, n);
  front_offset_ += n;
  if (front_offset_ == f.size()) {
    queue_.pop_front();
    front_offset_ = 0;
  }
  return n;
}

}  // namespace toponav::hal::camera
