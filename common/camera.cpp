// camera.cpp: pinhole model and camera placement; the derivation is in camera.h.
#include "common/camera.h"

#include <bit>
#include <cassert>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>

namespace vbrl {

// Every frame builds a CameraView, and a robot's camera config does not change: the last
// config's focal length is kept (per thread) so the tangent is taken once, not per frame.
double focal_length_px(const CameraConfig& config) {
  thread_local double last_hfov_deg = -1.0;
  thread_local int last_width_px = -1;
  thread_local double last_focal_px = 0.0;
  if (config.hfov_deg != last_hfov_deg || config.image_width_px != last_width_px) {
    const double half_fov_rad = 0.5 * config.hfov_deg * std::numbers::pi / 180.0;
    last_focal_px = 0.5 * config.image_width_px / std::tan(half_fov_rad);
    last_hfov_deg = config.hfov_deg;
    last_width_px = config.image_width_px;
  }
  return last_focal_px;
}

namespace {

struct HeadingTrig {
  double cos, sin;
};

// cos and sin of a heading (degrees). A robot driving straight keeps its heading from frame
// to frame, so the last heading's pair is kept (per thread) and reused when it comes again.
HeadingTrig heading_trig(double heading_deg) {
  thread_local double last_heading_deg = std::numeric_limits<double>::quiet_NaN();  // equal to none
  thread_local HeadingTrig last{1.0, 0.0};
  // Bitwise: -0 and +0 compare equal but their sines differ in sign; NaN (none yet) matches nothing.
  if (std::bit_cast<std::uint64_t>(heading_deg) != std::bit_cast<std::uint64_t>(last_heading_deg)) {
    const double h_rad = heading_deg * std::numbers::pi / 180.0;
    last = {std::cos(h_rad), std::sin(h_rad)};
    last_heading_deg = heading_deg;
  }
  return last;
}

}  // namespace

// The heading h turns the forward axis to (cos h, sin h, 0); the image's right is the heading
// turned clockwise by 90 deg, (sin h, -cos h, 0); image down is field -z.
CameraView::CameraView(const CameraConfig& config, const RobotPose& robot)
    : config_(config), focal_px_(focal_length_px(config)) {
  const auto [c, s] = heading_trig(robot.heading_deg);
  forward_ = {c, s, 0.0};
  right_ = {s, -c, 0.0};
  down_ = {0.0, 0.0, -1.0};
  centre_ = {robot.x + config.forward_offset * c, robot.y + config.forward_offset * s,
             config.height};
}

Eigen::Vector3d CameraView::to_camera(const Eigen::Vector3d& field_point) const {
  const Eigen::Vector3d d = field_point - centre_;
  return {right_.dot(d), down_.dot(d), forward_.dot(d)};
}

std::optional<Eigen::Vector2d> camera_to_pixel(const CameraConfig& config,
                                               const Eigen::Vector3d& camera_point) {
  if (camera_point.z() <= kNearPlaneDepth) return std::nullopt;
  return pinhole(config, focal_length_px(config), camera_point);
}

}  // namespace vbrl
