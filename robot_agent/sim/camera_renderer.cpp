// camera_renderer.cpp: background, goal, ball (see the header for the conventions).
#include "robot_agent/sim/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "common/field_lines.h"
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

CameraRenderer::CameraRenderer(const CameraConfig& config, bool field_lines)
    : config_(config), field_lines_(field_lines), image_(config.image_height_px, config.image_width_px, CV_8UC3) {}

// Sky, floor and, when asked, the lines on the floor: the background everything else stands on.
void CameraRenderer::floor_and_sky(const CameraView& view) {
  const int horizon_row = config_.image_height_px / 2;
  image_.rowRange(0, horizon_row).setTo(palette::kSky);
  image_.rowRange(horizon_row, config_.image_height_px).setTo(palette::kField);
  if (!field_lines_) return;
  for (const FloorStrip& s : field_line_strips()) fill(project_floor_quad(view, s), palette::kLine);
}

// A pixel is painted when its centre (i + 0.5, j + 0.5) lies in the polygon: in row j the
// columns with x_left <= i + 0.5 < x_right, i.e. ceil(x_left - 0.5) <= i < ceil(x_right - 0.5).
// Only the rows whose centres the polygon's vertical extent spans can meet it.
void CameraRenderer::fill(const ConvexPolygon& poly, const cv::Scalar& colour) {
  if (poly.empty()) return;
  const cv::Vec3b pixel = to_pixel(colour);
  double y_min = poly[0].y(), y_max = poly[0].y();
  for (int i = 1; i < poly.size(); ++i) y_min = std::min(y_min, poly[i].y()), y_max = std::max(y_max, poly[i].y());
  const int j_end = std::min(image_.rows, int(std::floor(y_max - 0.5)) + 1);
  for (int j = std::max(0, int(std::ceil(y_min - 0.5))); j < j_end; ++j) {
    const auto span = horizontal_slice(poly, j + 0.5);
    if (!span) continue;
    const int first = std::max(0, int(std::ceil(span->first - 0.5)));
    const int end = std::min(image_.cols, int(std::ceil(span->second - 0.5)));
    cv::Vec3b* row = image_.ptr<cv::Vec3b>(j);
    if (first < end) std::fill(row + first, row + end, pixel);
  }
}

const cv::Mat& CameraRenderer::render(const RobotPose& robot, double ball_x, double ball_y) {
  const CameraView view(config_, robot);
  floor_and_sky(view);
  const SceneProjection scene = project_scene(view, ball_x, ball_y);
  fill(scene.goal, palette::kGoal);
  fill(scene.ball, palette::kBall);
  return image_;
}

}  // namespace vbrl

namespace vbrl {

const cv::Mat& CameraRenderer::render(const RobotPose& robot, double ball_x, double ball_y,
                                      std::span<const RobotPose> others) {
  if (others.empty()) return render(robot, ball_x, ball_y);
  floor_and_sky(CameraView(config_, robot));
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
