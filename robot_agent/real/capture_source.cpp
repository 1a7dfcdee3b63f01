// capture_source.cpp: OpenCV VideoCapture behind the frame source interface.
#include "robot_agent/real/capture_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

namespace vbrl {

CaptureSource::CaptureSource(const std::string& source, const CameraMode& mode) : name_(source), mode_(mode) {
  const bool device_index = !source.empty() && std::all_of(source.begin(), source.end(), ::isdigit);
  device_ = device_index || source.rfind("/dev/video", 0) == 0;
  is_file_ = !device_ && source.find("://") == std::string::npos;
  if ((mode.width_px > 0) != (mode.height_px > 0)) throw CameraError("camera source " + source + ": give both width and height, or neither");
  if (is_file_ && !std::filesystem::exists(source)) throw CameraError("camera source " + source + ": no such file");
  if (!open()) throw CameraError("camera source " + source + ": cannot be opened");
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  if (device_ && (mode.width_px > 0 || mode.fps > 0)) {
    spdlog::info("camera {}: asked for {}x{} at {} frames/s, gives {}x{} at {} frames/s", source, mode.width_px, mode.height_px, mode.fps,
                 capture_.get(cv::CAP_PROP_FRAME_WIDTH), capture_.get(cv::CAP_PROP_FRAME_HEIGHT), fps_);
  }
}

bool CaptureSource::open() {
  const bool index = std::all_of(name_.begin(), name_.end(), ::isdigit);
  const bool opened = !device_ ? capture_.open(name_) : index ? capture_.open(std::stoi(name_), cv::CAP_V4L2) : capture_.open(name_, cv::CAP_V4L2);
  if (!opened || !capture_.isOpened()) return false;
  if (device_ && mode_.width_px > 0) {
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, mode_.width_px);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, mode_.height_px);
  }
  if (device_ && mode_.fps > 0) capture_.set(cv::CAP_PROP_FPS, mode_.fps);
  return true;
}

bool CaptureSource::reopen() {
  capture_.release();
  return open();
}

bool CaptureSource::next(cv::Mat& bgr, int retries) {
  for (int attempt = 0; attempt <= (is_file_ ? 0 : retries); ++attempt) {
    if (capture_.read(bgr) && !bgr.empty()) {
      const bool resize = mode_.width_px > 0 && (bgr.cols != mode_.width_px || bgr.rows != mode_.height_px);
      if (resize) cv::resize(bgr, bgr, cv::Size(mode_.width_px, mode_.height_px), 0, 0, cv::INTER_AREA);
      ++frames_;
      return true;
    }
  }
  return false;
}

}  // namespace vbrl
