// camera_renderer.cpp: background, goal, ball (see the header for the conventions).
#include "robot_agent/sim/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "common/vision/scene_palette.h"
#include "common/scene_projection.h"

namespace vbrl {
namespace {

cv::Vec3b to_pixel(const cv::Scalar& bgr) {
  return {cv::saturate_cast<uchar>(bgr[0]), cv::saturate_cast<uchar>(bgr[1]),
          cv::saturate_cast<uchar>(bgr[2])};
}

// Horizontal slice [x_left, x_right] of a convex polygon at height y; nullopt when it misses.
// Horizontal edges are skipped: their end points are also end points of the adjacent edges.
std::optional<std::pair<double, double>> horizontal_slice(const ConvexPolygon& poly, double y) {
  std::optional<std::pair<double, double>> span;
  for (int i = 0, n = poly.size(); i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    if ((a.y() - y) * (b.y() - y) > 0.0 || a.y() == b.y()) continue;
    const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    span = span ? std::make_pair(std::min(span->first, x), std::max(span->second, x))
                : std::make_pair(x, x);
  }
  return span;
}

}  // namespace

CameraRenderer::CameraRenderer(const CameraConfig& config)
    : config_(config), image_(config.image_height_px, config.image_width_px, CV_8UC3) {}

// A pixel is painted when its centre (i + 0.5, j + 0.5) lies in the polygon: in row j the
// columns with x_left <= i + 0.5 < x_right, i.e. ceil(x_left - 0.5) <= i < ceil(x_right - 0.5).
void CameraRenderer::fill(const ConvexPolygon& poly, const cv::Scalar& colour) {
  if (poly.empty()) return;
  const cv::Vec3b pixel = to_pixel(colour);
  for (int j = 0; j < image_.rows; ++j) {
    const auto span = horizontal_slice(poly, j + 0.5);
    if (!span) continue;
    const int first = std::max(0, int(std::ceil(span->first - 0.5)));
    const int end = std::min(image_.cols, int(std::ceil(span->second - 0.5)));
    cv::Vec3b* row = image_.ptr<cv::Vec3b>(j);
    if (first < end) std::fill(row + first, row + end, pixel);
  }
}

const cv::Mat& CameraRenderer::render(const RobotPose& robot, double ball_x, double ball_y) {
  const int horizon_row = config_.image_height_px / 2;
  image_.rowRange(0, horizon_row).setTo(palette::kSky);
  image_.rowRange(horizon_row, config_.image_height_px).setTo(palette::kField);
  const SceneProjection scene = project_scene(config_, robot, ball_x, ball_y);
  fill(scene.goal, palette::kGoal);
  fill(scene.ball, palette::kBall);
  return image_;
}

}  // namespace vbrl

namespace vbrl {

const cv::Mat& CameraRenderer::render(const RobotPose& robot, double ball_x, double ball_y,
                                      std::span<const RobotPose> others) {
  if (others.empty()) return render(robot, ball_x, ball_y);
  const int horizon_row = config_.image_height_px / 2;
  image_.rowRange(0, horizon_row).setTo(palette::kSky);
  image_.rowRange(horizon_row, config_.image_height_px).setTo(palette::kField);
  const SceneProjection scene = project_scene(config_, robot, ball_x, ball_y, others);
  fill(scene.goal, palette::kGoal);
  for (const RobotSilhouette& r : scene.robots) {
    if (!r.in_front_of_ball) fill(r.polygon, palette::kRobot);
  }
  fill(scene.ball, palette::kBall);
  for (const RobotSilhouette& r : scene.robots) {
    if (r.in_front_of_ball) fill(r.polygon, palette::kRobot);
  }
  return image_;
}

}  // namespace vbrl
