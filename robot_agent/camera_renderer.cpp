// camera_renderer.cpp: background, goal, ball (see the header for the conventions).
#include "camera_renderer.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "scene_palette.h"
#include "scene_projection.h"

namespace vbrl {
namespace {

// Horizontal slice [x_left, x_right] of a convex polygon at height y; nullopt when it misses.
std::optional<std::pair<double, double>> horizontal_slice(const ConvexPolygon& poly, double y) {
  double lo = 0.0, hi = -1.0;
  for (int i = 0, n = poly.size(); i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    if ((a.y() - y) * (b.y() - y) > 0.0 || a.y() == b.y()) continue;
    const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    if (hi < lo) lo = hi = x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (hi < lo) return std::nullopt;
  return std::make_pair(lo, hi);
}

}  // namespace

CameraRenderer::CameraRenderer(const CameraConfig& config)
    : config_(config), image_(config.image_height_px, config.image_width_px, CV_8UC3) {
  vertices_.reserve(kMaxPolygonVertices);
}

// A pixel is painted when its centre (i + 0.5, j + 0.5) lies in the polygon: in row j, the
// columns i with x_left <= i + 0.5 < x_right, i.e. ceil(x_left - 0.5) <= i < ceil(x_right - 0.5).
void CameraRenderer::fill(const ConvexPolygon& poly, const cv::Vec3b& colour) {
  if (poly.empty()) return;
  for (int j = 0; j < image_.rows; ++j) {
    const auto span = horizontal_slice(poly, j + 0.5);
    if (!span) continue;
    const int first = std::max(0, int(std::ceil(span->first - 0.5)));
    const int end = std::min(image_.cols, int(std::ceil(span->second - 0.5)));
    cv::Vec3b* row = image_.ptr<cv::Vec3b>(j);
    std::fill(row + std::min(first, end), row + end, colour);
  }
}

void CameraRenderer::fill_opencv(const ConvexPolygon& poly, const cv::Scalar& colour) {
  const ConvexPolygon shrunk = erode(poly);
  if (shrunk.empty()) return;
  vertices_.clear();
  for (int i = 0; i < shrunk.size(); ++i) {
    vertices_.emplace_back(static_cast<int>(std::lround((shrunk[i].x() - 0.5) * kSubpixelScale)),
                           static_cast<int>(std::lround((shrunk[i].y() - 0.5) * kSubpixelScale)));
  }
  cv::fillConvexPoly(image_, vertices_, colour, cv::LINE_8, kSubpixelBits);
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
