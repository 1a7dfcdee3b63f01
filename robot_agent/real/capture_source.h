// capture_source.h: a camera OpenCV's VideoCapture opens: a V4L2 device ("/dev/video0" or "0"),
// a video file, or a stream URL (for example MJPEG over HTTP, "http://robot.local:8080/stream.mjpg").
// A device is asked for the size and rate the operator sets (V4L2 may give the nearest it has:
// what it gives is logged); frames of any other source are scaled to the set size. Used by
// real_agent (through frame_source.h), vbrl_calibrate and the referee camera.
#pragma once

#include <opencv2/videoio.hpp>

#include "robot_agent/real/frame_source.h"

namespace vbrl {

class CaptureSource final : public FrameSource {
 public:
  // Opens the source; throws CameraError naming it when it cannot be opened.
  explicit CaptureSource(const std::string& source, const CameraMode& mode = {});

  // A failed read is one VideoCapture::read that gave no frame.
  bool next(cv::Mat& bgr, int retries = 30) override;
  bool reopen() override;  // closes and opens the source again

  bool is_file() const override { return is_file_; }
  bool is_device() const { return device_; }
  double fps() const override { return fps_; }
  const std::string& name() const override { return name_; }
  long long frames() const override { return frames_; }

 private:
  bool open();  // by kind, asking a device for mode_

  std::string name_;
  CameraMode mode_;
  cv::VideoCapture capture_;
  bool device_ = false;
  bool is_file_ = false;
  double fps_ = 0;
  long long frames_ = 0;
};

}  // namespace vbrl
