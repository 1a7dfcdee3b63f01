// keeper_eye.cpp: the keeper's bins, its memory of the ball's side and its dead-reckoned place
// (see the header).
#include "common/keeper_eye.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/field.h"

namespace vbrl {

double keeper_slide_fraction(WheelCommand command) { return (motor_sign(command.left) + motor_sign(command.right)) / 2.0; }

KeeperEye::KeeperEye(const KeeperEyeConfig& config, const KeeperLayout& layout, const CameraConfig& camera)
    : config_(config), layout_(layout), image_width_px_(camera.image_width_px), focal_px_(focal_length_px(camera)) {
  reset();
}

void KeeperEye::reset() {
  believed_x_ = config_.start_x;
  ball_lost_ = 0;
}

int KeeperEye::position_bin(double centroid_x_px) const {
  const int p = layout_.positions;
  return std::clamp(int(centroid_x_px / image_width_px_ * p), 0, p - 1);
}

// z = 2 f r / D with D = 2 sqrt(area / pi): the depth the blob's size gives, field units.
int KeeperEye::size_bin(double area_px2) const {
  const double diameter_px = 2.0 * std::sqrt(area_px2 / std::numbers::pi);
  const double depth = 2.0 * focal_px_ * field::kBallRadius / diameter_px;
  return depth < config_.near_depth ? 0 : depth > config_.far_depth ? 2 : 1;
}

int KeeperEye::place_bin() const {
  const int k = layout_.places;
  const double along = (believed_x_ - field::kGoalLeftPostX) / field::kGoalWidth;  // 0 at the left post, 1 at the right
  return std::clamp(int(along * k), 0, k - 1);
}

KeeperBins KeeperEye::bins(const BlobFeatures& ball, const BlobFeatures& shooter) const {
  KeeperBins b;
  b.ball_visible = ball.visible;
  if (b.ball_visible) {
    b.ball_pos = position_bin(ball.centroid_x_px);
    b.ball_size = size_bin(ball.area_px2);
  } else {
    b.ball_lost = ball_lost_;
  }
  b.shooter_visible = shooter.visible;
  if (b.shooter_visible) b.shooter_pos = position_bin(shooter.centroid_x_px);
  b.place = place_bin();
  return b;
}

int KeeperEye::look(const BlobFeatures& ball, const BlobFeatures& shooter) {
  const KeeperBins b = bins(ball, shooter);
  if (ball.visible) ball_lost_ = ball.centroid_x_px < 0.5 * image_width_px_ ? 0 : 1;
  return layout_.index(b);
}

double KeeperEye::slide(WheelCommand command, double dt_s) {
  const double wanted = keeper_slide_fraction(command) * config_.top_speed;  // field units/s, + = +x
  const double target = std::clamp(believed_x_ + wanted * dt_s, field::kGoalLeftPostX, field::kGoalRightPostX);
  const double speed = dt_s > 0 ? (target - believed_x_) / dt_s : 0.0;
  believed_x_ = target;
  return speed;
}

}  // namespace vbrl
