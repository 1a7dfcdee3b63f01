// camera_renderer.h: draws what the simulated camera sees, for sim_agent --vision render
// and the vision tests: the image the blob detector then segments, exactly as it would a
// real camera frame.
//
// The scene is flat colours (scene_palette.h): grey above the horizon (row H/2, the optical
// axis is horizontal), green field below, the blue goal, then the red ball over it. The
// field's white lines are not drawn: they are neither red nor blue, the detector ignores
// them. Shapes are the polygons of scene_projection.h filled with cv::fillConvexPoly in
// 8-connected, non-anti-aliased mode, so every pixel keeps a pure palette colour, and with
// 8 fractional bits (shift) for sub-pixel vertices. OpenCV puts pixel centres at integer
// coordinates while camera.h puts them at i + 0.5: vertices are shifted by -0.5 px.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "camera.h"
#include "polygon2d.h"
#include "pose.h"

namespace vbrl {

class CameraRenderer {
 public:
  explicit CameraRenderer(const CameraConfig& config);

  // Draws the frame into the renderer's buffer (CV_8UC3, BGR, W x H) and returns it; the
  // reference stays valid, and the content unchanged, until the next call.
  const cv::Mat& render(const RobotPose& robot, double ball_x, double ball_y);

 private:
  void fill(const ConvexPolygon& poly, const cv::Scalar& colour);

  CameraConfig config_;
  cv::Mat image_;
  std::vector<cv::Point> vertices_;  // fixed-point vertices, reused between frames
};

}  // namespace vbrl
