// camera.cpp: pinhole model and camera placement; the derivation is in camera.h.
#include "common/camera.h"

#include <bit>
#include <cassert>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>

namespace vbrl {

namespace {

// What the intrinsics give, for one config: f = (W/2) / tan(hfov/2) and the frustum's side
// normals' lengths hypot(f, W/2), hypot(f, H/2), pixels.
struct Intrinsics {
  double hfov_deg = -1.0;  // the config they are of; -1: none yet
  int width_px = -1, height_px = -1;
  double focal_px = 0.0, side_normal_w = 0.0, side_normal_h = 0.0;
};

// Every frame builds a CameraView, and a robot's camera config does not change: the last
// config's intrinsics are kept (per thread) so the tangent and the roots are taken once,
// not per frame.
const Intrinsics& intrinsics(const CameraConfig& config) {
  thread_local Intrinsics last;
  if (config.hfov_deg != last.hfov_deg || config.image_width_px != last.width_px || config.image_height_px != last.height_px) {
    const double half_fov_rad = 0.5 * config.hfov_deg * std::numbers::pi / 180.0;
    const double f = 0.5 * config.image_width_px / std::tan(half_fov_rad);
    last = {config.hfov_deg, config.image_width_px, config.image_height_px, f, std::hypot(f, 0.5 * config.image_width_px),
            std::hypot(f, 0.5 * config.image_height_px)};
  }
  return last;
}

// cos and sin of a heading (degrees). A robot driving straight keeps its heading from frame
// to frame, so the last heading's pair is kept (per thread) and reused when it comes again.
HeadingTrig heading_trig(double heading_deg) {
  thread_local double last_heading_deg = std::numeric_limits<double>::quiet_NaN();  // equal to none
  thread_local HeadingTrig last;
  // Bitwise: -0 and +0 compare equal but their sines differ in sign; NaN (none yet) matches nothing.
  if (std::bit_cast<std::uint64_t>(heading_deg) != std::bit_cast<std::uint64_t>(last_heading_deg)) {
    last = HeadingTrig::of_degrees(heading_deg);
    last_heading_deg = heading_deg;
  }
  return last;
}

}  // namespace

double focal_length_px(const CameraConfig& config) { return intrinsics(config).focal_px; }

CameraView::CameraView(const CameraConfig& config, const RobotPose& robot)
    : CameraView(config, robot, heading_trig(robot.heading_deg)) {}

// The heading h turns the forward axis to (cos h, sin h, 0); the image's right is the heading
// turned clockwise by 90 deg, (sin h, -cos h, 0); image down is field -z.
CameraView::CameraView(const CameraConfig& config, const RobotPose& robot, const HeadingTrig& heading)
    : config_(config) {
  const Intrinsics& k = intrinsics(config);
  focal_px_ = k.focal_px;
  side_normal_w_ = k.side_normal_w;
  side_normal_h_ = k.side_normal_h;
  const auto [c, s] = heading;
  forward_ = {c, s, 0.0};
  right_ = {s, -c, 0.0};
  centre_ = {robot.x + config.forward_offset * c, robot.y + config.forward_offset * s,
             config.height};
}

std::optional<Eigen::Vector2d> camera_to_pixel(const CameraConfig& config,
                                               const Eigen::Vector3d& camera_point) {
  if (camera_point.z() <= kNearPlaneDepth) return std::nullopt;
  return pinhole(config, focal_length_px(config), camera_point);
}

}  // namespace vbrl
