// heading_trig.h: the cosine and sine of a robot's heading, as one value. The simulator
// (robot_agent/sim/sim_world.h) carries the learner's pair along with its heading, turning it
// by each substep's rotation instead of taking a sine; the camera (camera.h) places itself
// with that same pair, so one primitive of the geometric simulator takes no sine at all
// while the robot keeps turning at one rate (docs/DESIGN.md, "the simulated primitive").
#pragma once

#include <cmath>
#include <numbers>

namespace vbrl {

// (cos theta, sin theta) of a heading theta, counter-clockwise from the field's +x.
struct HeadingTrig {
  double cos = 1.0;  // dimensionless
  double sin = 0.0;

  static HeadingTrig of_degrees(double heading_deg) {
    const double theta_rad = heading_deg * (std::numbers::pi / 180.0);
    return {std::cos(theta_rad), std::sin(theta_rad)};
  }
  // The heading turned by delta (counter-clockwise), given delta's pair: the angle-sum rules
  //   cos(theta + delta) = cos theta cos delta - sin theta sin delta,
  //   sin(theta + delta) = sin theta cos delta + cos theta sin delta.
  HeadingTrig turned_by(const HeadingTrig& delta) const {
    return {cos * delta.cos - sin * delta.sin, sin * delta.cos + cos * delta.sin};
  }
};

}  // namespace vbrl
