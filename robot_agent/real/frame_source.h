// frame_source.h: where a real robot's camera frames come from: a V4L2 device
// ("/dev/video0" or "0"), a video file, or a stream URL (for example MJPEG over HTTP,
// "http://robot.local:8080/stream.mjpg"), all through OpenCV's VideoCapture. Used by
// real_agent; the simulator's frames come from camera_renderer.h instead. A device is asked for
// the size and rate the operator sets (V4L2 may give the nearest it has: what it gives is
// logged); frames of any other source are scaled to the set size.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

namespace vbrl {

struct CameraError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What to ask a camera for; 0 = whatever it gives.
struct CameraMode {
  int width_px = 0, height_px = 0;  // both or neither
  double fps = 0;                   // frames per second (devices only)
};

class FrameSource {
 public:
  // Opens the source; throws CameraError naming it when it cannot be opened.
  explicit FrameSource(const std::string& source, const CameraMode& mode = {});

  // Next frame (BGR). Returns false at the end of a file; a live device or stream that
  // stops delivering is reported as false too after `retries` failed reads.
  bool next(cv::Mat& bgr, int retries = 30);

  // Closes and opens the source again (a live stream that dropped); false when it cannot be.
  bool reopen();

  bool is_file() const { return is_file_; }
  bool is_device() const { return device_; }
  double fps() const { return fps_; }  // frames per second the source reports, 0 if unknown
  const std::string& name() const { return name_; }
  long long frames() const { return frames_; }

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
