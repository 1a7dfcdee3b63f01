// overhead_view.cpp: the top-down drawing.
#include "robot_agent/emulator/overhead_view.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/field.h"

namespace vbrl {
namespace {

const cv::Scalar kCarpet{50, 150, 60}, kLine{235, 235, 235}, kBall{30, 30, 210}, kRobotTop{200, 60, 20};
constexpr double kGoalDepthUnits = 15.0;

}  // namespace

cv::Size OverheadView::size() const {
  const int side = int(std::lround((field::kSide + 2 * kMarginUnits) * kScalePxPerUnit));
  return {side, side};
}

cv::Point2d OverheadView::to_px(double x, double y) const {
  return {(x + kMarginUnits) * kScalePxPerUnit, (field::kSide + kMarginUnits - y) * kScalePxPerUnit};
}

cv::Rect2d OverheadView::field_px() const {
  const cv::Point2d a = to_px(0, field::kSide), b = to_px(field::kSide, 0);
  return {a, b};
}

cv::Rect2d OverheadView::goal_px() const {
  const cv::Point2d a = to_px(field::kGoalLeftPostX, field::kGoalLineY + kGoalDepthUnits), b = to_px(field::kGoalRightPostX, field::kGoalLineY);
  return {a, b};
}

cv::Mat OverheadView::draw(const SimWorld& w) const {
  cv::Mat img(size(), CV_8UC3, kCarpet);
  const auto pt = [&](double x, double y) { return cv::Point(int(std::lround(to_px(x, y).x)), int(std::lround(to_px(x, y).y))); };
  cv::rectangle(img, pt(0, field::kSide), pt(field::kSide, 0), kLine, 2);
  cv::rectangle(img, pt(field::kGoalLeftPostX, field::kGoalLineY + kGoalDepthUnits), pt(field::kGoalRightPostX, field::kGoalLineY), kLine, 2);
  // The robot: its footprint, kRobotLength along the heading and kRobotWidth across it.
  const RobotPose& r = w.robot();
  const double h = r.heading_deg * M_PI / 180.0, c = std::cos(h), s = std::sin(h);
  const double l = field::kRobotLength / 2, wd = field::kRobotWidth / 2;
  std::vector<cv::Point> corners;
  for (const auto& [u, v] : {std::pair{l, wd}, {l, -wd}, {-l, -wd}, {-l, wd}}) corners.push_back(pt(r.x + u * c - v * s, r.y + u * s + v * c));
  cv::fillConvexPoly(img, corners, kRobotTop, cv::LINE_AA);
  cv::circle(img, pt(w.ball_x(), w.ball_y()), int(std::lround(field::kBallRadius * kScalePxPerUnit)), kBall, cv::FILLED, cv::LINE_AA);
  return img;
}

}  // namespace vbrl
