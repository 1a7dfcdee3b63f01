// keeper_body.cpp: the keeper's view, bins, slide and reward (see the header).
#include "robot_agent/sim/keeper_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/action_space.h"
#include "common/field.h"
#include "common/scene_projection.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/keeper_script.h"

namespace vbrl {

double keeper_slide_fraction(int action) {
  const WheelCommand w = wheel_command(action);
  return (motor_sign(w.left) + motor_sign(w.right)) / 2.0;
}

double keeper_reward(Outcome shooter_outcome) {
  switch (shooter_outcome) {
    case Outcome::kBallOut:
    case Outcome::kTruncated: return 1.0;
    case Outcome::kGoal:
    case Outcome::kRobotOut: return 0.0;
    case Outcome::kRunning: break;
  }
  throw std::invalid_argument("keeper_reward: the shooter's episode has not ended");
}

namespace {
BlobFeatures blob_of(const ConvexPolygon& polygon) {
  BlobFeatures b;
  if (polygon.empty()) return b;
  const AreaMoments m = area_moments(polygon);
  b.area_px2 = m.area;
  b.visible = m.area >= kMinBlobAreaPx2;
  if (m.area > 0) b.centroid_x_px = m.centroid().x(), b.centroid_y_px = m.centroid().y();
  return b;
}
}  // namespace

KeeperView keeper_view(const CameraConfig& camera, const SimWorld& world, int keeper_index) {
  const RobotPose& keeper = world.pose_of(keeper_index);
  KeeperView v;
  v.ball = geometric_features(camera, keeper, world.ball_x(), world.ball_y(), world.poses_seen_by(keeper_index)).ball;
  v.shooter = blob_of(project_robot(CameraView(camera, keeper), world.pose_of(0)));
  return v;
}

KeeperBody::KeeperBody(const KeeperBodyConfig& config) : config_(config), focal_px_(focal_length_px(config.camera)) { reset(); }

void KeeperBody::reset() {
  believed_x_ = keeper_start_pose().x;
  ball_lost_ = 0;
}

int KeeperBody::position_bin(double centroid_x_px) const {
  const int p = config_.layout.positions;
  return std::clamp(int(centroid_x_px / config_.camera.image_width_px * p), 0, p - 1);
}

// z = 2 f r / D with D = 2 sqrt(area / pi): the depth the blob's size gives, field units.
int KeeperBody::size_bin(double area_px2) const {
  const double diameter_px = 2.0 * std::sqrt(area_px2 / std::numbers::pi);
  const double depth = 2.0 * focal_px_ * field::kBallRadius / diameter_px;
  return depth < config_.near_depth ? 0 : depth > config_.far_depth ? 2 : 1;
}

int KeeperBody::place_bin() const {
  const int k = config_.layout.places;
  const double along = (believed_x_ - field::kGoalLeftPostX) / field::kGoalWidth;  // 0 at the left post, 1 at the right
  return std::clamp(int(along * k), 0, k - 1);
}

KeeperBins KeeperBody::bins(const KeeperView& view) const {
  KeeperBins b;
  b.ball_visible = view.ball.visible;
  if (b.ball_visible) {
    b.ball_pos = position_bin(view.ball.centroid_x_px);
    b.ball_size = size_bin(view.ball.area_px2);
  } else {
    b.ball_lost = ball_lost_;
  }
  b.shooter_visible = view.shooter.visible;
  if (b.shooter_visible) b.shooter_pos = position_bin(view.shooter.centroid_x_px);
  b.place = place_bin();
  return b;
}

int KeeperBody::look(const SimWorld& world, int keeper_index) {
  const KeeperView view = keeper_view(config_.camera, world, keeper_index);
  const KeeperBins b = bins(view);
  if (view.ball.visible) ball_lost_ = view.ball.centroid_x_px < 0.5 * config_.camera.image_width_px ? 0 : 1;
  return config_.layout.index(b);
}

void KeeperBody::command(SimWorld& world, int keeper_index, int action) {
  const double wanted = keeper_slide_fraction(action) * config_.top_speed;  // field units/s, + = +x
  const double target = std::clamp(believed_x_ + wanted * field::kPrimitiveSeconds, field::kGoalLeftPostX, field::kGoalRightPostX);
  world.other(keeper_index).slide_speed = (target - believed_x_) / field::kPrimitiveSeconds;
  believed_x_ = target;
}

}  // namespace vbrl
