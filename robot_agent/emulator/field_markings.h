// field_markings.h: the white lines of robot_emulator's field (field_lines.h: the four side
// lines, the half-way line, the centre circle and the goal area, each a strip on the floor) as
// its camera sees them, painted over a frame already drawn (scene_projection.h's
// project_floor_quad). They are painted only over floor pixels, so the
// ball and the goal stay in front of them. They are neither red nor blue: a detector that
// holds its thresholds ignores them, one that does not is caught by them.
//
// Units: field units (common/field.h), pixels.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "common/camera.h"
#include "common/pose.h"

namespace vbrl {

class FieldMarkings {
 public:
  explicit FieldMarkings(const CameraConfig& camera);

  // `frame` (CV_8UC3 BGR, the renderer's output) with the lines seen from `robot` painted on
  // its floor; the reference stays valid until the next call.
  const cv::Mat& draw(const cv::Mat& frame, const RobotPose& robot);

 private:
  CameraConfig camera_;
  cv::Mat out_, lines_, floor_;
};

}  // namespace vbrl
