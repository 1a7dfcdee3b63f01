// pose.h: where a robot stands on the field. Shared by the simulator (which moves it), the
// camera model (which places the camera on it) and the start sampler.
#pragma once

namespace vbrl {

// Robot pose in the field frame of field.h.
struct RobotPose {
  double x = 0.0;            // robot centre, field units
  double y = 0.0;            // robot centre, field units (towards the goal)
  double heading_deg = 0.0;  // 0 = +x, 90 = towards the goal, counter-clockwise positive
};

}  // namespace vbrl
