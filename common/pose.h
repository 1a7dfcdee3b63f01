// pose.h: where a robot stands on the field. Shared by the simulator (which moves it), the
// camera model (which places the camera on it) and the start sampler; and how far it moved
// between two poses, in its own frame (what odometry tells the dead reckoning,
// last_seen_tracker.h).
#pragma once

#include <cmath>
#include <numbers>

namespace vbrl {

// Robot pose in the field frame of field.h.
struct RobotPose {
  double x = 0.0;            // robot centre, field units
  double y = 0.0;            // robot centre, field units (towards the goal)
  double heading_deg = 0.0;  // 0 = +x, 90 = towards the goal, counter-clockwise positive
};

// The robot's own motion from one pose to the next, in its frame at the first (the robot
// frame of last_seen_tracker.h: a forward along the heading, b to the left).
struct OwnMotion {
  double forward = 0.0;   // field units
  double left = 0.0;      // field units
  double turn_rad = 0.0;  // counter-clockwise positive, in (-pi, pi]
};

// from -> to, both in one fixed frame (a field's, an odometry frame's): the centre's step
// rotated by -heading of `from`, i.e. (a, b) = Rot(-theta_from) (p_to - p_from), and the
// heading's change wrapped to (-pi, pi].
inline OwnMotion motion_between(const RobotPose& from, const RobotPose& to) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  const double theta = from.heading_deg * kRadPerDeg, dx = to.x - from.x, dy = to.y - from.y;
  const double turn = std::remainder((to.heading_deg - from.heading_deg) * kRadPerDeg, 2.0 * std::numbers::pi);
  return {std::cos(theta) * dx + std::sin(theta) * dy, -std::sin(theta) * dx + std::cos(theta) * dy, turn};
}

}  // namespace vbrl
