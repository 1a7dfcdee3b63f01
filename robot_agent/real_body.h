// real_body.h: a real robot's body (body.h): its camera (frame_source.h) through the blob
// detector, and its motors (motor_sink.h). A primitive sends the wheel command and waits
// for the next frame; the time between the two frames is the time the command was held,
// which the bearing layouts dead-reckon with (a file's recorded frame period, whatever pace
// it is replayed at). Used by real_agent, the same agent loop as sim_agent's robots.
#pragma once

#include <atomic>
#include <chrono>
#include <opencv2/core.hpp>
#include <string>

#include "common/blob_detector.h"
#include "common/camera.h"
#include "robot_agent/body.h"
#include "robot_agent/frame_source.h"
#include "robot_agent/motor_sink.h"

namespace vbrl {

struct RealBodyConfig {
  std::string camera;       // V4L2 device (/dev/video0 or 0), video file, or stream URL
  std::string motors;       // serial device, udp://HOST:PORT or tcp://HOST:PORT
  double fps = 0;           // pacing for files; 0 = the file's own rate (30 if unknown)
  double hfov_deg = 36.0;   // the camera's horizontal visual angle, degrees
  const std::atomic<bool>* stop = nullptr;  // the operator's signal: the run ends at the next primitive
};

class RealBody final : public Body {
 public:
  // Opens camera and motors; throws CameraError or MotorError naming the one that failed.
  explicit RealBody(const RealBodyConfig& config);

  // The first frame (its size fixes camera()); throws CameraError when there is none.
  Sight first();
  // Sends the command, then the next frame. A file that ends, or the operator's signal, gives
  // kTruncated with the last frame seen (a normal end, the motors stopped); a live camera that
  // stops delivering throws CameraError (the motors stopped).
  Sight primitive(const WheelCommand& command) override;
  void stop() noexcept { motors_.stop(); }

  const CameraConfig& camera() const { return camera_config_; }
  long long frames() const { return frames_; }
  bool ended() const { return ended_; }  // the video file has ended

 private:
  bool grab();

  RealBodyConfig config_;
  FrameSource camera_;
  MotorSink motors_;
  BlobDetector detector_;
  CameraConfig camera_config_;
  cv::Mat frame_;
  ImageFeatures seen_;      // the last frame's detections
  std::chrono::duration<double> frame_period_{1.0 / 30.0};  // pace of a file's replay
  double recorded_frame_s_ = 1.0 / 30.0;                    // a file's own frame period, s
  std::chrono::steady_clock::time_point last_frame_ = std::chrono::steady_clock::now();     // when the last frame was asked for
  std::chrono::steady_clock::time_point frame_arrived_ = std::chrono::steady_clock::now();  // when it came
  double held_s_ = 0;       // seconds between the last two frames
  long long frames_ = 0;
  bool ended_ = false;
};

}  // namespace vbrl
