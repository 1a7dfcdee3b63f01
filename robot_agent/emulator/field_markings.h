// field_markings.h: the white lines of robot_emulator's field as its camera sees them (the
// simulator's renderer draws none, camera_renderer.h): the four side lines, the half-way
// line, the centre circle and the goal area in front of the goal, each a strip on the floor
// (scene_projection.h's project_floor_quad). They are painted only over floor pixels, so the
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
  static constexpr double kLineWidth = 2.0;  // field units, painted inside the field's edges

  explicit FieldMarkings(const CameraConfig& camera);

  // `frame` (CV_8UC3 BGR, the renderer's output) with the lines seen from `robot` painted on
  // its floor; the reference stays valid until the next call.
  const cv::Mat& draw(const cv::Mat& frame, const RobotPose& robot);

 private:
  CameraConfig camera_;
  std::vector<std::array<Eigen::Vector2d, 4>> strips_;  // every line as floor quads
  cv::Mat out_, lines_, floor_;
};

}  // namespace vbrl
