// frame_source.cpp: OpenCV VideoCapture behind one small interface.
#include "robot_agent/frame_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace vbrl {

FrameSource::FrameSource(const std::string& source) : name_(source) {
  const bool device_index = !source.empty() && std::all_of(source.begin(), source.end(), ::isdigit);
  const bool device_path = source.rfind("/dev/video", 0) == 0;
  is_file_ = !device_index && !device_path && source.find("://") == std::string::npos;
  if (is_file_ && !std::filesystem::exists(source)) throw CameraError("camera source " + source + ": no such file");
  const bool opened = device_index ? capture_.open(std::stoi(source), cv::CAP_V4L2)
                      : device_path ? capture_.open(source, cv::CAP_V4L2)
                                    : capture_.open(source);
  if (!opened || !capture_.isOpened()) throw CameraError("camera source " + source + ": cannot be opened");
  fps_ = capture_.get(cv::CAP_PROP_FPS);
}

bool FrameSource::reopen() {
  capture_.release();
  const bool device_index = !name_.empty() && std::all_of(name_.begin(), name_.end(), ::isdigit);
  const bool device_path = name_.rfind("/dev/video", 0) == 0;
  const bool opened = device_index ? capture_.open(std::stoi(name_), cv::CAP_V4L2)
                      : device_path ? capture_.open(name_, cv::CAP_V4L2)
                                    : capture_.open(name_);
  return opened && capture_.isOpened();
}

bool FrameSource::next(cv::Mat& bgr, int retries) {
  for (int attempt = 0; attempt <= (is_file_ ? 0 : retries); ++attempt) {
    if (capture_.read(bgr) && !bgr.empty()) {
      ++frames_;
      return true;
    }
  }
  return false;
}

}  // namespace vbrl
