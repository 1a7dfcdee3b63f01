// frame_source.h: where a real robot's camera frames come from, behind one interface: a camera
// OpenCV opens (capture_source.h: a V4L2 device, a video file or a stream URL such as MJPEG over
// HTTP) or a ROS 2 robot's image topic (ros2_camera.h). The frame grabber (frame_grabber.h) reads
// one on a thread of its own; real_agent's body (real_body.h) picks which (open_frame_source).
// The simulator's frames come from camera_renderer.h instead.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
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
  virtual ~FrameSource() = default;

  // Next frame (BGR), blocking until there is one. Returns false at the end of a file; a live
  // source that stops delivering is reported as false too after `retries` failed reads (what a
  // failed read is, each source says).
  virtual bool next(cv::Mat& bgr, int retries = 30) = 0;
  // Opens a live source that dropped again; false when it cannot be.
  virtual bool reopen() = 0;
  // From another thread: a next() blocked in it returns false soon (the grabber stopping).
  virtual void interrupt() {}

  virtual bool is_file() const { return false; }
  virtual double fps() const { return 0; }  // frames per second the source reports, 0 if unknown
  virtual const std::string& name() const = 0;
  virtual long long frames() const = 0;     // frames delivered
  virtual long long refused() const { return 0; }  // samples that were no usable image (counted, never delivered)
};

}  // namespace vbrl
