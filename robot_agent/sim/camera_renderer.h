// camera_renderer.h: draws what the simulated camera sees, for sim_agent --vision render
// and the vision tests: the image the blob detector then segments, exactly as it would a
// real camera frame.
//
// The scene is flat colours (scene_palette.h): grey above the horizon (row H/2, the optical
// axis is horizontal), green field below, with field_lines: the field's white lines on it
// (field_lines.h, for layouts with lines), the blue goal, then the red ball over it.
//
// Shapes are the polygons of scene_projection.h, filled by point sampling: a pixel takes the
// shape's colour when its centre lies inside (camera.h: pixel (i, j) covers [i, i+1) x
// [j, j+1), centre (i + 0.5, j + 0.5)). No anti-aliasing, so every pixel keeps a pure palette
// colour, and the pixel count of a shape is an unbiased estimate of its area, which is what
// lets render + detect agree with the geometric mode. cv::fillConvexPoly (LINE_8, with
// sub-pixel shift) was measured not to be: it also paints the polygon's outline, adding about
// half a pixel along every edge (a 30 x 20 rectangle fills 651 pixels), and cost 1% of state
// agreement (98.2% against 99.3%). The scanline fill is about as fast (20 us a frame).
#pragma once

#include <span>

#include <opencv2/core.hpp>

#include "common/camera.h"
#include "common/polygon2d.h"
#include "common/pose.h"

namespace vbrl {

class CameraRenderer {
 public:
  explicit CameraRenderer(const CameraConfig& config, bool field_lines = false);

  // Draws the frame into the renderer's buffer (CV_8UC3, BGR, W x H) and returns it; the
  // reference stays valid, and the content unchanged, until the next call.
  const cv::Mat& render(const RobotPose& robot, double ball_x, double ball_y);
  // With other robots on the field (field-frame poses), painted yellow (scene_palette.h):
  // those behind the ball before it, those in front of it after.
  const cv::Mat& render(const RobotPose& robot, double ball_x, double ball_y, std::span<const RobotPose> others);

 private:
  void fill(const ConvexPolygon& poly, const cv::Scalar& colour);

  void floor_and_sky(const CameraView& view);

  CameraConfig config_;
  bool field_lines_;
  cv::Mat image_;
};

}  // namespace vbrl
