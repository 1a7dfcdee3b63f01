// real_body.cpp: motors out, frames in, paced and timed.
#include "robot_agent/real_body.h"

#include <thread>

namespace vbrl {

using Clock = std::chrono::steady_clock;

RealBody::RealBody(const RealBodyConfig& config) : config_(config), camera_(config.camera), motors_(config.motors) {
  const double source_fps = camera_.fps() > 0 ? camera_.fps() : 30.0;
  frame_period_ = std::chrono::duration<double>(1.0 / (config.fps > 0 ? config.fps : source_fps));
  recorded_frame_s_ = 1.0 / source_fps;
}

Sight RealBody::first() {
  if (!grab()) throw CameraError("camera " + camera_.name() + " gave no first frame");
  camera_config_.image_width_px = frame_.cols;
  camera_config_.image_height_px = frame_.rows;
  camera_config_.hfov_deg = config_.hfov_deg;
  seen_ = detector_.detect(frame_);
  return {seen_, std::nullopt, Outcome::kRunning};
}

Sight RealBody::primitive(const WheelCommand& command) {
  if (config_.stop && *config_.stop) {
    motors_.stop();
    return {seen_, 0.0, Outcome::kTruncated};
  }
  motors_.send(command);
  if (!grab()) {
    motors_.stop();
    return {seen_, 0.0, Outcome::kTruncated};
  }
  seen_ = detector_.detect(frame_);
  return {seen_, held_s_, Outcome::kRunning};
}

// Next frame. A file is replayed at its pace; a live camera that stops delivering is an error.
bool RealBody::grab() {
  const auto due = last_frame_ + std::chrono::duration_cast<Clock::duration>(frame_period_);
  if (camera_.is_file()) std::this_thread::sleep_until(due);
  last_frame_ = Clock::now();
  if (!camera_.next(frame_)) {
    if (!camera_.is_file()) {
      motors_.stop();
      throw CameraError("camera " + camera_.name() + " stopped delivering frames after " + std::to_string(camera_.frames()));
    }
    ended_ = true;
    return false;
  }
  const auto previous = frame_arrived_;
  frame_arrived_ = Clock::now();
  held_s_ = camera_.is_file() ? recorded_frame_s_ : std::chrono::duration<double>(frame_arrived_ - previous).count();
  ++frames_;
  return true;
}

}  // namespace vbrl
