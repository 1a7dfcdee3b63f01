// field_markings.cpp: the field's white lines (field_lines.h) projected and painted (see the header).
#include "robot_agent/emulator/field_markings.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "common/field_lines.h"
#include "common/vision/scene_palette.h"
#include "common/scene_projection.h"

namespace vbrl {

FieldMarkings::FieldMarkings(const CameraConfig& camera) : camera_(camera) {}

const cv::Mat& FieldMarkings::draw(const cv::Mat& frame, const RobotPose& robot) {
  constexpr int kShift = 4;  // sub-pixel bits of the vertices given to fillConvexPoly
  const CameraView view(camera_, robot);
  lines_.create(frame.size(), CV_8UC1);
  lines_.setTo(0);
  std::vector<cv::Point> pts;
  for (const FloorStrip& s : field_line_strips()) {
    const ConvexPolygon poly = project_floor_quad(view, s);
    if (poly.empty()) continue;
    pts.clear();
    for (int i = 0; i < poly.size(); ++i) pts.emplace_back(int(std::lround(poly[i].x() * (1 << kShift))), int(std::lround(poly[i].y() * (1 << kShift))));
    cv::fillConvexPoly(lines_, pts, 255, cv::LINE_8, kShift);
  }
  cv::inRange(frame, palette::kField, palette::kField, floor_);  // only the floor is painted: ball and goal stay in front
  cv::bitwise_and(lines_, floor_, lines_);
  frame.copyTo(out_);
  out_.setTo(palette::kLine, lines_);
  return out_;
}

}  // namespace vbrl
