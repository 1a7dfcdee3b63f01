// camera.h: the robot's camera as a pinhole model: where it sits on the robot and how a point
// of the field frame lands on the image. Used by scene_projection (hence by the renderer and
// by the geometric fast path), by the discretiser (image size) and by the tests.
//
// Frames. Field frame: see field.h. Camera frame: origin at the optical centre, x to the
// right of the image, y down, z forward along the optical axis, which is horizontal (no tilt)
// and points along the robot heading. Image: u to the right, v down, in pixels; pixel (i, j)
// covers [i, i+1) x [j, j+1), so the image is the rectangle [0, W] x [0, H] and the principal
// point (W/2, H/2) is the corner shared by the four central pixels.
//
// Pinhole projection. A camera-frame point (X, Y, Z) with Z > 0 lies on the ray through the
// image point at distance f (focal length, pixels) along the axis; by similar triangles
//   u = W/2 + f X / Z,   v = H/2 + f Y / Z.
// The horizontal visual angle hfov spans the whole width: the ray at hfov/2 to the right
// (X/Z = tan(hfov/2)) lands on the right edge u = W, hence f = (W/2) / tan(hfov/2). For the
// defaults f = 160 / tan(18 deg) = 492.4 px and the vertical visual angle is
// 2 atan(120 / 492.4) = 27.4 deg. Because the axis is horizontal, the horizon is the row
// v = H/2 and vertical lines of the field (goal posts) stay vertical in the image.
#pragma once

#include <cassert>
#include <optional>

#include <Eigen/Core>

#include "common/heading_trig.h"
#include "common/pose.h"

namespace vbrl {

// Only points at least this deep in front of the optical centre are projected (camera-frame
// z, field units); polygons are clipped against this plane before projection.
inline constexpr double kNearPlaneDepth = 0.05;

// The camera's intrinsics and its mounting on the robot. The defaults are the values run.
struct CameraConfig {
  int image_width_px = 320;   // W; 320 x 240 keeps the frame cheap to render and segment
  int image_height_px = 240;  // H; 4:3 like the paper's video camera
  double hfov_deg = 36.0;     // horizontal visual angle, degrees (paper, section 5.1)
  // Optical centre above the ground, field units: half the crossbar height (10), so the goal
  // is seen centred on the horizon; the ground is visible from 5 / tan(13.7 deg) = 20.5
  // ahead of the camera on, the ball's top (z = 6) at every distance.
  double height = 5.0;
  // Optical centre ahead of the robot centre along the heading, on the robot's centre line,
  // field units: 2 behind the front bumper (the robot is 20 long), so the body is out of view.
  double forward_offset = 8.0;
};

double focal_length_px(const CameraConfig& config);  // f = (W/2) / tan(hfov/2), pixels

// The camera placed on a robot at one pose: the rigid transform field frame -> camera frame.
// u = W/2 + f X / Z, v = H/2 + f Y / Z for a camera-frame point p with Z > 0, f in pixels.
// Inline: the ball's rim projects 40 points a frame through it (scene_projection.cpp).
inline Eigen::Vector2d pinhole(const CameraConfig& config, double f, const Eigen::Vector3d& p) {
  assert(p.z() > 0.0);
  return {0.5 * config.image_width_px + f * p.x() / p.z(), 0.5 * config.image_height_px + f * p.y() / p.z()};
}

class CameraView {
 public:
  CameraView(const CameraConfig& config, const RobotPose& robot);
  // The same with the heading's cos and sin given (those of robot.heading_deg, within
  // rounding): the simulator's own pair (SimWorld::robot_trig()), so no sine is taken.
  CameraView(const CameraConfig& config, const RobotPose& robot, const HeadingTrig& heading);

  // Camera-frame coordinates (field units) of a field-frame point (field units): the offset
  // d from the optical centre on the camera's axes, right . d, down . d, forward . d. The
  // axes are horizontal but for down = -z (the constructor), so with the heading's cos c and
  // sin s: X = s d_x - c d_y, Y = -d_z, Z = c d_x + s d_y. Inline: every frame takes several.
  Eigen::Vector3d to_camera(const Eigen::Vector3d& field_point) const {
    const Eigen::Vector3d d = field_point - centre_;
    return {right_.x() * d.x() + right_.y() * d.y(), -d.z(), forward_.x() * d.x() + forward_.y() * d.y()};
  }
  // Image point (pixels) of a camera-frame point already known to be in front of the near
  // plane (Z > kNearPlaneDepth); the hot path of scene_projection.
  Eigen::Vector2d project_in_front(const Eigen::Vector3d& camera_point) const {
    return pinhole(config_, focal_px_, camera_point);
  }
  const CameraConfig& config() const { return config_; }
  double focal_px() const { return focal_px_; }
  // |(f, W/2)| and |(f, H/2)|, pixels: the lengths of the normals (f, -W/2) and (f, -H/2) of
  // the frustum's side planes (scene_projection.cpp's out-of-view test).
  double side_normal_w() const { return side_normal_w_; }
  double side_normal_h() const { return side_normal_h_; }
  const Eigen::Vector3d& centre() const { return centre_; }  // optical centre, field frame

 private:
  CameraConfig config_;
  double focal_px_;          // f, pixels
  double side_normal_w_;     // hypot(f, W/2), pixels
  double side_normal_h_;     // hypot(f, H/2), pixels
  Eigen::Vector3d centre_;   // optical centre, field frame
  Eigen::Vector3d right_;    // camera x axis in the field frame
  Eigen::Vector3d forward_;  // camera z axis (the heading)
};

// Image point (pixels) of a camera-frame point; nullopt unless Z > kNearPlaneDepth.
std::optional<Eigen::Vector2d> camera_to_pixel(const CameraConfig& config,
                                               const Eigen::Vector3d& camera_point);

}  // namespace vbrl
