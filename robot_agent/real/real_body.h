// real_body.h: a real robot's body (body.h): its camera (frame_source.h, read on a thread of
// its own by frame_grabber.h) through the blob detector, and its motors (motor_sink.h) behind
// the motor watchdog (motor_watchdog.h), which stops them whenever frames stop, the server is
// late or anything fails. A primitive sends the wheel command and takes the next fresh frame;
// the time between the two frames is the time the command was held, which the bearing
// layouts dead-reckon with (a file's recorded frame period, whatever pace it is replayed at),
// unless the robot's odometry (ROS 2, ros2_odometry.h) measured how far it moved between them.
// Used by real_agent's loop (real_loop.h), the same agent loop as sim_agent's robots.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <opencv2/core.hpp>
#include <string>

#include "common/vision/blob_detector.h"
#include "common/vision/lens_undistort.h"
#include "common/camera.h"
#include "robot_agent/link/body.h"
#include "robot_agent/real/frame_grabber.h"
#include "robot_agent/real/frame_source.h"
#include "robot_agent/real/motor_sink.h"
#include "robot_agent/real/motor_watchdog.h"
#include "robot_agent/real/ros2_odometry.h"
#include "robot_agent/real/twist_drive.h"

namespace vbrl {

// A ROS 2 robot's topics, for its camera, its wheels or both (real_agent --ros2-*).
struct Ros2BodyConfig {
  int domain = 0;             // the robot's ROS_DOMAIN_ID
  std::string camera_topic;   // sensor_msgs Image or CompressedImage; empty: the camera is `camera`
  std::string image_type = "auto";  // raw, compressed, or auto (compressed when the name ends in /compressed)
  std::string cmd_vel_topic;  // geometry_msgs Twist; empty: the motors are `motors`
  bool twist_stamped = false; // geometry_msgs TwistStamped on it instead
  TwistConfig twist;          // wheel base and top speed
  // nav_msgs Odometry; empty: none, the dead reckoning follows the commands. Its units_per_m
  // and max_skew_s apply (its topic and domain are the two above).
  std::string odom_topic;
  Ros2OdometryConfig odometry;
};

struct RealBodyConfig {
  std::string camera;       // V4L2 device (/dev/video0 or 0), video file, or stream URL
  CameraMode camera_mode;   // size (and, for a device, rate) to ask for
  BlobDetectorConfig detector;  // colour thresholds (vision_config.h: real_agent calibrate writes them)
  double lens_k1 = 0.0;     // the lens's radial distortion taken out before detection (lens_undistort.h); 0 = none
  std::string motors;       // serial device, udp://HOST:PORT or tcp://HOST:PORT
  Ros2BodyConfig ros2;      // a ROS 2 robot's camera and wheels, in place of camera and motors
  double fps = 0;           // pacing for files; 0 = the file's own rate (30 if unknown)
  double hfov_deg = 36.0;   // the camera's horizontal visual angle, degrees
  // The world's seconds per wall-clock second of a live source: 1 for a real robot; an
  // emulated one run faster (robot_emulator --speed S) moves S seconds' worth between frames
  // S times closer together, and the dead reckoning (bearing layouts) must count them so.
  double time_scale = 1.0;
  const std::atomic<bool>* stop = nullptr;  // the operator's signal: the run ends at the next primitive
  WatchdogConfig watchdog;   // when the motors stop by themselves (its stop_signal is `stop`)
  double max_frame_age_s = 0.1;  // a frame older than this when the agent gets to it is dropped
  double stall_s = 2.0;      // no frame for this long: the camera has stalled (CameraError)
  double first_frame_s = 10.0;  // how long the first frame may take (a stream connecting)
  double reconnect_s = 10.0;    // a live stream that drops is opened again for up to this long
};

class RealBody final : public Body {
 public:
  // Opens motors, then camera (motor lines or Twist; a capture device, file or stream, or a ROS
  // 2 image topic); throws MotorError or CameraError naming the one that failed (the motors,
  // when open, are stopped). A ROS 2 image refused as no usable image stops the wheels at once.
  explicit RealBody(const RealBodyConfig& config);

  // The first frame (its size fixes camera()); throws CameraError when there is none.
  Sight first();
  // Sends the command, then the next fresh frame. The source's end (a file's, or a stream
  // that closed), or the operator's signal, gives kTruncated with the last frame seen (a normal
  // end, the motors stopped); a camera that stalls throws CameraError (the motors stopped).
  Sight primitive(const WheelCommand& command) override;
  // The next fresh frame with the motors left as they are (stopped, between two episodes);
  // kTruncated at the source's end or the operator's signal; a camera that stalls throws.
  Sight fresh();
  void stop() { watchdog_.stop(); }
  MotorWatchdog& watchdog() { return watchdog_; }

  const CameraConfig& camera() const { return camera_config_; }
  long long frames() const { return frames_; }
  long long stale_frames() const { return grabber_.dropped_stale(); }
  long long reconnects() const { return grabber_.reconnects(); }
  long long refused_frames() const { return grabber_.refused(); }
  // With odometry: frames whose motion it measured, frames it did not (none arrived near the
  // frame, or none for the frame before: the commands counted instead), messages refused.
  long long odometry_frames() const { return odometry_frames_; }
  long long odometry_gaps() const { return odometry_gaps_; }
  long long odometry_refused() const { return odometry_ ? odometry_->refused() : 0; }
  bool ended() const { return ended_; }  // the source has ended
  // The last frame: what it showed, how old it was when taken and how long detection took.
  const ImageFeatures& seen() const { return seen_; }
  double frame_age_ms() const { return age_ms_; }
  double vision_ms() const { return vision_ms_; }
  const std::string& camera_name() const { return camera_name_; }

 private:
  std::unique_ptr<FrameSource> open_camera(const RealBodyConfig& c);
  std::string refused_note() const;
  bool grab(std::chrono::duration<double> stall);
  void detect();  // seen_ from frame_, timed
  // With odometry: the motion between the last frame and this one (frame_), if it measured both.
  std::optional<OwnMotion> measured_motion();

  RealBodyConfig config_;
  std::unique_ptr<MotorSink> motors_;  // first: open before the camera, so a camera that fails stops them
  std::unique_ptr<Ros2Odometry> odometry_;  // none without --ros2-odom
  MotorWatchdog watchdog_;
  std::string camera_name_;
  bool file_ = false;
  double recorded_frame_s_ = 1.0 / 30.0;  // a file's own frame period, s
  FrameGrabber grabber_;
  BlobDetector detector_;
  std::optional<LensUndistort> undistort_;  // with lens_k1
  CameraConfig camera_config_;
  FrameGrabber::Frame frame_;
  ImageFeatures seen_;      // the last frame's detections
  double held_s_ = 0;       // seconds between the last two frames
  double age_ms_ = 0, vision_ms_ = 0;
  long long frames_ = 0;
  std::optional<RobotPose> odometry_pose_;  // the odometry's pose at the last frame, if it had one
  long long odometry_frames_ = 0, odometry_gaps_ = 0;
  bool ended_ = false;
};

}  // namespace vbrl
