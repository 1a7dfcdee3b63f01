// overhead_view.h: robot_emulator's second camera, fixed above the field looking down, as a
// real field's referee camera would be (referee camera, overhead_referee.h): the carpet with
// its white side lines, the goal mouth as a white frame beyond the far line, the red ball and
// the robot's top painted blue (the colours the blob detector knows: the ball is its "ball",
// the robot its "goal"). Field frame to image: x to the right, y upwards (the goal at the top),
// kScalePxPerUnit pixels per field unit, a kMarginUnits border around the field.
#pragma once

#include <opencv2/core.hpp>

#include "robot_agent/sim/sim_world.h"

namespace vbrl {

class OverheadView {
 public:
  static constexpr double kScalePxPerUnit = 2.0;
  static constexpr double kMarginUnits = 20.0;  // field units of floor beyond each side line

  cv::Mat draw(const SimWorld& world) const;  // BGR, size() pixels

  cv::Size size() const;
  cv::Point2d to_px(double x, double y) const;  // field units -> image pixels
  // The field [0, 200]^2 and the goal mouth (between the posts, up to 15 units beyond the goal
  // line) in image pixels, for `referee camera --field / --goal`.
  cv::Rect2d field_px() const;
  cv::Rect2d goal_px() const;
};

}  // namespace vbrl
