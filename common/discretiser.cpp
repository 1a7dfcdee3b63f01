// discretiser.cpp: thresholds on the image features (derivations in discretiser.h).
#include "discretiser.h"

#include <cmath>
#include <numbers>

namespace vbrl {
namespace {

ImageSize size_class(double measure, double near_above, double far_below) {
  if (measure > near_above) return ImageSize::kNear;
  if (measure < far_below) return ImageSize::kFar;
  return ImageSize::kMedium;
}

}  // namespace

Discretiser::Discretiser(const DiscretiserConfig& config, const CameraConfig& camera)
    : config_(config), width_px_(camera.image_width_px), height_px_(camera.image_height_px) {}

void Discretiser::reset() {
  ball_last_side_ = LostSide::kLeft;
  goal_last_side_ = LostSide::kLeft;
}

ImagePos Discretiser::position(const BlobFeatures& blob) const {
  if (blob.centroid_x_px < width_px_ / 3.0) return ImagePos::kLeft;
  if (blob.centroid_x_px > 2.0 * width_px_ / 3.0) return ImagePos::kRight;
  return ImagePos::kCentre;
}

ImageSize Discretiser::ball_size(const BlobFeatures& ball) const {
  const double diameter_px = 2.0 * std::sqrt(ball.area_px2 / std::numbers::pi);
  return size_class(diameter_px, config_.ball_near_diameter_frac * width_px_,
                    config_.ball_far_diameter_frac * width_px_);
}

ImageSize Discretiser::goal_size(const BlobFeatures& goal) const {
  const double extent_px = goal.max_x_px - goal.min_x_px;
  const double mean_height_px = extent_px > 0.0 ? goal.area_px2 / extent_px : 0.0;
  return size_class(mean_height_px, config_.goal_near_height_frac * height_px_,
                    config_.goal_far_height_frac * height_px_);
}

GoalOrient Discretiser::goal_orientation(const BlobFeatures& goal) const {
  const double factor = 1.0 + config_.orientation_tau;
  if (goal.left_height_px > goal.right_height_px * factor) return GoalOrient::kLeft;
  if (goal.right_height_px > goal.left_height_px * factor) return GoalOrient::kRight;
  return GoalOrient::kFront;
}

LostSide Discretiser::side_of(const BlobFeatures& blob) const {
  return blob.centroid_x_px < width_px_ / 2.0 ? LostSide::kLeft : LostSide::kRight;
}

State Discretiser::discretise(const ImageFeatures& f) {
  State s;
  if (f.ball.visible) {
    s.ball = {true, position(f.ball), ball_size(f.ball), LostSide::kLeft};
    ball_last_side_ = side_of(f.ball);
  } else {
    s.ball.lost = ball_last_side_;
  }
  if (f.goal.visible) {
    s.goal = {true, position(f.goal), goal_size(f.goal), goal_orientation(f.goal), LostSide::kLeft};
    goal_last_side_ = side_of(f.goal);
  } else {
    s.goal.lost = goal_last_side_;
  }
  return s;
}

}  // namespace vbrl
