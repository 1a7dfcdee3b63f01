// real_body.cpp: motors out through the watchdog, fresh frames in, timed.
#include "robot_agent/real/real_body.h"

#include "robot_agent/real/capture_source.h"
#include "robot_agent/real/line_motor_sink.h"
#include "robot_agent/real/ros2_camera.h"
#include "robot_agent/real/twist_sink.h"

namespace vbrl {
namespace {

using Clock = std::chrono::steady_clock;

WatchdogConfig with_signal(WatchdogConfig w, const std::atomic<bool>* stop) {
  w.stop_signal = stop;
  return w;
}

std::unique_ptr<MotorSink> open_motors(const RealBodyConfig& c) {
  if (c.ros2.cmd_vel_topic.empty()) return std::make_unique<LineMotorSink>(c.motors);
  return std::make_unique<TwistSink>(TwistSinkConfig{c.ros2.cmd_vel_topic, c.ros2.domain, c.ros2.twist, c.ros2.twist_stamped});
}

std::unique_ptr<Ros2Odometry> open_odometry(const Ros2BodyConfig& c) {
  if (c.odom_topic.empty()) return nullptr;
  Ros2OdometryConfig o = c.odometry;
  o.topic = c.odom_topic;
  o.domain = c.domain;
  return std::make_unique<Ros2Odometry>(o);
}

}  // namespace

// The camera the config names; a ROS 2 image that is refused stops the wheels, and the watchdog
// holds them stopped until a good frame arrives.
std::unique_ptr<FrameSource> RealBody::open_camera(const RealBodyConfig& c) {
  if (c.ros2.camera_topic.empty()) return std::make_unique<CaptureSource>(c.camera, c.camera_mode);
  Ros2CameraConfig r;
  r.topic = c.ros2.camera_topic;
  try {
    r.kind = image_kind(c.ros2.image_type, r.topic);
  } catch (const std::invalid_argument& e) {
    throw CameraError("camera " + r.topic + ": " + e.what());
  }
  r.domain = c.ros2.domain;
  r.mode = c.camera_mode;
  r.on_refused = [this](const std::string&) { watchdog_.frame_refused(); };
  return std::make_unique<Ros2Camera>(r);
}

RealBody::RealBody(const RealBodyConfig& config)
    : config_(config),
      motors_(open_motors(config)),
      odometry_(open_odometry(config.ros2)),
      watchdog_(*motors_, with_signal(config.watchdog, config.stop)),
      grabber_(
          [&] {
            auto source = open_camera(config);  // throws CameraError: motors_ stops
            camera_name_ = source->name();
            file_ = source->is_file();
            recorded_frame_s_ = 1.0 / (source->fps() > 0 ? source->fps() : 30.0);
            return source;
          }(),
          config.fps, config.reconnect_s, [this] { watchdog_.frame_arrived(); }),
      detector_([&] {
        BlobDetectorConfig d = config.detector;
        d.count_lines = true;  // whatever the layout: a layout with lines reads them, the others never do
        return d;
      }()) {
  if (config.lens_k1 != 0.0) undistort_.emplace(config.lens_k1);
}

Sight RealBody::first() {
  if (!grab(std::chrono::duration<double>(config_.first_frame_s))) throw CameraError("camera " + camera_name_ + " gave no first frame");
  camera_config_.image_width_px = frame_.bgr.cols;
  camera_config_.image_height_px = frame_.bgr.rows;
  camera_config_.hfov_deg = config_.hfov_deg;
  detect();
  odometry_pose_ = odometry_ ? odometry_->pose_at(frame_.arrived) : std::nullopt;
  return {seen_, std::nullopt, Outcome::kRunning, std::nullopt};
}

Sight RealBody::primitive(const WheelCommand& command) {
  if (config_.stop && *config_.stop) {
    watchdog_.stop();
    return {seen_, 0.0, Outcome::kTruncated, std::nullopt};
  }
  watchdog_.drive(command);
  if (!grab(std::chrono::duration<double>(config_.stall_s))) {
    watchdog_.stop();
    return {seen_, 0.0, Outcome::kTruncated, std::nullopt};
  }
  detect();
  return {seen_, held_s_, Outcome::kRunning, measured_motion()};
}

Sight RealBody::fresh() {
  if ((config_.stop && *config_.stop) || !grab(std::chrono::duration<double>(config_.stall_s))) return {seen_, 0.0, Outcome::kTruncated, std::nullopt};
  detect();
  odometry_pose_ = odometry_ ? odometry_->pose_at(frame_.arrived) : std::nullopt;
  return {seen_, std::nullopt, Outcome::kRunning, std::nullopt};
}

std::optional<OwnMotion> RealBody::measured_motion() {
  if (!odometry_) return std::nullopt;
  const std::optional<RobotPose> previous = odometry_pose_;
  odometry_pose_ = odometry_->pose_at(frame_.arrived);
  if (!previous || !odometry_pose_) {
    ++odometry_gaps_;
    return std::nullopt;
  }
  ++odometry_frames_;
  return motion_between(*previous, *odometry_pose_);
}

void RealBody::detect() {
  const auto t0 = Clock::now();
  age_ms_ = std::chrono::duration<double, std::milli>(t0 - frame_.arrived).count();
  seen_ = detector_.detect(undistort_ ? undistort_->apply(frame_.bgr) : frame_.bgr);
  vision_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// What a stall may be made of: frames that came but were refused.
std::string RealBody::refused_note() const {
  const long long n = grabber_.refused();
  return n == 0 ? std::string() : " (" + std::to_string(n) + " images refused as unusable)";
}

// The next fresh frame; false at the source's end. A camera that stalls is an error.
bool RealBody::grab(std::chrono::duration<double> stall) {
  const Clock::time_point previous = frame_.arrived;
  const auto max_age = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.max_frame_age_s));
  switch (grabber_.next(frame_, max_age, std::chrono::duration_cast<Clock::duration>(stall))) {
    case FrameGrabber::Got::kEnded:
      ended_ = true;
      return false;
    case FrameGrabber::Got::kStalled:
      watchdog_.trip();
      throw CameraError("camera " + camera_name_ + " stalled: no frame for " + std::to_string(stall.count()) + " s after " +
                        std::to_string(frames_) + " frames" + refused_note());
    case FrameGrabber::Got::kFrame:
      break;
  }
  held_s_ = file_ ? recorded_frame_s_ : config_.time_scale * std::chrono::duration<double>(frame_.arrived - previous).count();
  ++frames_;
  return true;
}

}  // namespace vbrl
