// field_markings.cpp: the field's white lines as floor strips, projected and painted (see the header).
#include "robot_agent/emulator/field_markings.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

#include "common/field.h"
#include "common/vision/scene_palette.h"
#include "common/scene_projection.h"

namespace vbrl {
namespace {

using Strip = std::array<Eigen::Vector2d, 4>;

// The strip of width w along the segment a -> b, on its left (counter-clockwise corners).
Strip strip(Eigen::Vector2d a, Eigen::Vector2d b, double w) {
  const Eigen::Vector2d along = (b - a).normalized();
  const Eigen::Vector2d left(-along.y(), along.x());
  return {a, b, b + w * left, a + w * left};
}

std::vector<Strip> field_lines() {
  const double s = field::kSide, w = FieldMarkings::kLineWidth;
  std::vector<Strip> lines = {
      strip({0, 0}, {s, 0}, w), strip({s, 0}, {s, s}, w), strip({s, s}, {0, s}, w), strip({0, s}, {0, 0}, w),  // sides, inside
      strip({0, s / 2 - w / 2}, {s, s / 2 - w / 2}, w),                                                          // half-way line
  };
  // The goal area: 30 deep and 30 wider than the mouth on each side.
  const double x0 = field::kGoalLeftPostX - 30, x1 = field::kGoalRightPostX + 30, y0 = s - 30;
  lines.push_back(strip({x0, s}, {x0, y0}, w));
  lines.push_back(strip({x0, y0}, {x1, y0}, w));
  lines.push_back(strip({x1, y0}, {x1, s}, w));
  // The centre circle, radius 25, as 36 short strips.
  constexpr int kArcs = 36;
  const Eigen::Vector2d centre(s / 2, s / 2);
  for (int k = 0; k < kArcs; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kArcs, a1 = 2 * std::numbers::pi * (k + 1) / kArcs;
    lines.push_back(strip(centre + 25.0 * Eigen::Vector2d(std::cos(a0), std::sin(a0)),
                          centre + 25.0 * Eigen::Vector2d(std::cos(a1), std::sin(a1)), w));
  }
  return lines;
}

}  // namespace

FieldMarkings::FieldMarkings(const CameraConfig& camera) : camera_(camera), strips_(field_lines()) {}

const cv::Mat& FieldMarkings::draw(const cv::Mat& frame, const RobotPose& robot) {
  constexpr int kShift = 4;  // sub-pixel bits of the vertices given to fillConvexPoly
  const CameraView view(camera_, robot);
  lines_.create(frame.size(), CV_8UC1);
  lines_.setTo(0);
  std::vector<cv::Point> pts;
  for (const Strip& s : strips_) {
    const ConvexPolygon poly = project_floor_quad(view, s);
    if (poly.empty()) continue;
    pts.clear();
    for (int i = 0; i < poly.size(); ++i) pts.emplace_back(int(std::lround(poly[i].x() * (1 << kShift))), int(std::lround(poly[i].y() * (1 << kShift))));
    cv::fillConvexPoly(lines_, pts, 255, cv::LINE_8, kShift);
  }
  cv::inRange(frame, palette::kField, palette::kField, floor_);  // only the floor is painted: ball and goal stay in front
  cv::bitwise_and(lines_, floor_, lines_);
  frame.copyTo(out_);
  out_.setTo(cv::Scalar(235, 235, 235), lines_);
  return out_;
}

}  // namespace vbrl
