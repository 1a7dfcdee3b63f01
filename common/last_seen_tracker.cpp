// last_seen_tracker.cpp: image -> robot-frame point, and the PWS dead reckoning (last_seen_tracker.h).
#include "common/last_seen_tracker.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numbers>

#include "common/field.h"

namespace vbrl {
namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The gate's tolerances (header, "Gate"): field units, and fractions of the range from the camera.
constexpr double kRangeSlack = 6.0, kRangeFraction = 0.375;
constexpr double kAcrossSlack = 4.5, kAcrossFraction = 0.12;
}  // namespace

LastSeenTracker::LastSeenTracker(const CameraConfig& camera, const OdometryConfig& odometry, int gate, const PushConfig& push,
                                 bool wary)
    : camera_(camera),
      gated_(gate > 0),
      known_frames_(gate == 3 ? kHoldFrames : kGateFrames),
      new_frames_(gate == 3 && wary ? kWaryFrames : kGateFrames),
      push_(push),
      odometry_(odometry),
      focal_px_(focal_length_px(camera)) {}

void LastSeenTracker::reset() {
  ball_known_ = goal_known_ = posts_known_ = false;
  ball_pending_ = goal_pending_ = posts_pending_ = {};
  ball_velocity_ = Eigen::Vector2d::Zero();
}

// Seen from the camera c: ranges within kRangeSlack + kRangeFraction r, and across the line of
// sight |u x v| / max(|u|, |v|) (the nearer point's offset from the farther's ray) within
// kAcrossSlack + kAcrossFraction r, r the farther range; never for points on opposite sides.
bool LastSeenTracker::agree(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
  const Eigen::Vector2d c(camera_.forward_offset, 0.0);
  const Eigen::Vector2d u = p - c, v = q - c;
  const double ru = u.norm(), rv = v.norm(), r = std::max(ru, rv);
  if (r < 1e-9) return true;
  if (u.dot(v) < 0.0) return false;
  const double across = std::abs(u.x() * v.y() - u.y() * v.x()) / r;
  return std::abs(ru - rv) <= kRangeSlack + kRangeFraction * r && across <= kAcrossSlack + kAcrossFraction * r;
}

// Taken when it agrees with the memory, or with the sighting waiting, which it then replaces
// (new_frames_ running agreeing take it, known_frames_ against a known object's memory);
// otherwise it waits in its place.
bool LastSeenTracker::gate_takes(Pending& pending, bool known, const Eigen::Vector2d& p, const Eigen::Vector2d& known_at,
                                 const Eigen::Vector2d* q, const Eigen::Vector2d* known_other) {
  const auto both_agree = [&](const Eigen::Vector2d& at, const Eigen::Vector2d* other) {
    return agree(p, at) && (q == nullptr || agree(*q, *other));
  };
  if (known && both_agree(known_at, known_other)) {
    pending.count = 0;
    return true;
  }
  pending.count = pending.count > 0 && both_agree(pending.at, &pending.other) ? pending.count + 1 : 1;
  pending.at = p;
  if (q != nullptr) pending.other = *q;
  if (pending.count < (known ? known_frames_ : new_frames_)) return false;
  pending.count = 0;
  return true;
}

// a = forward_offset + z, b = -(u - W/2) z / f.
Eigen::Vector2d LastSeenTracker::from_image(double centroid_x_px, double depth) const {
  const double lateral_right = (centroid_x_px - camera_.image_width_px / 2.0) * depth / focal_px_;
  return {camera_.forward_offset + depth, -lateral_right};
}

// Half a pixel: the detector's extent is whole columns [x0, x1), the projection's is clipped to [0, W].
bool LastSeenTracker::at_edge(const BlobFeatures& blob) const {
  return blob.min_x_px <= 0.5 || blob.max_x_px >= camera_.image_width_px - 0.5;
}

// Uncut: the size cue's depth. Cut and known: the centroid's ray, at the remembered range from
// the camera (c = (forward_offset, 0)): p = c + |known - c| (f, -(u - W/2)) / |(f, -(u - W/2))|.
Eigen::Vector2d LastSeenTracker::place(const BlobFeatures& blob, bool cut, double depth, bool known,
                                       const Eigen::Vector2d& known_at) const {
  if (!cut) return from_image(blob.centroid_x_px, depth);
  if (!known) return from_image(blob.centroid_x_px, std::min(depth, kMaxDepth));
  const Eigen::Vector2d camera(camera_.forward_offset, 0.0);
  const Eigen::Vector2d ray(focal_px_, -(blob.centroid_x_px - camera_.image_width_px / 2.0));
  return camera + (known_at - camera).norm() * ray.normalized();
}

// Ball: z = f * 6 / D, D = 2 sqrt(area / pi) the equivalent diameter (the discretiser's size cue).
void LastSeenTracker::see_ball(const BlobFeatures& ball) {
  const double diameter_px = std::max(1.0, 2.0 * std::sqrt(ball.area_px2 / std::numbers::pi));
  const Eigen::Vector2d seen = place(ball, at_edge(ball), focal_px_ * 2.0 * field::kBallRadius / diameter_px, ball_known_, ball_);
  if (gated_ && !gate_takes(ball_pending_, ball_known_, seen, ball_)) return;
  ball_ = seen;
  ball_velocity_ = Eigen::Vector2d::Zero();
  ball_known_ = true;
}

// Goal: z = f * 10 / h, h = area / extent the mean height (the discretiser's size cue).
void LastSeenTracker::see_goal(const BlobFeatures& goal, const BlobFeatures& ball) {
  const double extent_px = goal.max_x_px - goal.min_x_px;
  const double height_px = std::max(1.0, extent_px > 0.0 ? goal.area_px2 / extent_px : 0.0);
  const bool hidden = ball.visible && ball.max_x_px > goal.min_x_px && ball.min_x_px < goal.max_x_px;
  const bool cut = at_edge(goal) || hidden;
  if (!cut) see_posts(goal);
  const Eigen::Vector2d seen = place(goal, cut, goal_depth(height_px), goal_known_, goal_);
  if (gated_ && !gate_takes(goal_pending_, goal_known_, seen, goal_)) return;
  goal_ = seen;
  goal_known_ = true;
}

// h(min_x) = h_l - (h_r - h_l) / 8, h(max_x) = h_r + (h_r - h_l) / 8; z = f 10 / h at each end.
void LastSeenTracker::see_posts(const BlobFeatures& goal) {
  const double slope = (goal.right_height_px - goal.left_height_px) / 8.0;
  const double h_left = goal.left_height_px - slope, h_right = goal.right_height_px + slope;
  if (goal.max_x_px <= goal.min_x_px || h_left < 1.0 || h_right < 1.0) return;
  const Eigen::Vector2d left = from_image(goal.min_x_px, goal_depth(h_left));
  const Eigen::Vector2d right = from_image(goal.max_x_px, goal_depth(h_right));
  if (gated_ && !gate_takes(posts_pending_, posts_known_, left, left_post_, &right, &right_post_)) return;
  left_post_ = left;
  right_post_ = right;
  posts_known_ = true;
}

// theta = -atan2(v_b, v_a) with v = right - left (the field's +x); centre = m_field - Rot(theta) m.
RobotPose LastSeenTracker::field_pose() const {
  const Eigen::Vector2d v = right_post_ - left_post_, m = (left_post_ + right_post_) / 2.0;
  const double theta = -std::atan2(v.y(), v.x());
  const double c = std::cos(theta), s = std::sin(theta);
  const double x = field::kGoalCentreX - (c * m.x() - s * m.y());
  const double y = field::kGoalLineY - (s * m.x() + c * m.y());
  return {x, y, std::fmod(theta * kDegPerRad + 360.0, 360.0)};
}

// p' = Rot(-dtheta) (p - d), d the centre's displacement along the arc, in the old frame.
void LastSeenTracker::move(WheelCommand command, double dt_s) {
  const double v_l = motor_sign(command.left) * odometry_.wheel_speed;
  const double v_r = motor_sign(command.right) * odometry_.wheel_speed;
  const double v = (v_l + v_r) / 2.0, omega = (v_r - v_l) / odometry_.track;  // units/s, rad/s
  if (push_.enabled) return move_pushing(v, omega, dt_s);
  carry_arc(v, omega, dt_s);
}

// The arc of forward speed v (units/s) and turn rate omega (rad/s) over dt_s, carried.
void LastSeenTracker::carry_arc(double v, double omega, double dt_s) {
  const TurnTrig& turn = turn_trig(omega * dt_s);
  Eigen::Vector2d d(v * dt_s, 0.0);
  if (std::abs(omega) > 1e-9) d = (v / omega) * Eigen::Vector2d(turn.sin, 1.0 - turn.cos);
  carry(d, turn.cos, turn.sin);
}

void LastSeenTracker::move(const OwnMotion& measured, double dt_s) {
  carry({measured.forward, measured.left}, std::cos(measured.turn_rad), std::sin(measured.turn_rad));
  if (push_.enabled) roll_and_bounce(measured.forward / dt_s, measured.turn_rad / dt_s, dt_s);
}

// Per substep h = dt / n, n = substeps per primitive: the arc of v, omega over h, then the
// ball's roll and bounce over h.
void LastSeenTracker::move_pushing(double v_forward, double omega, double dt_s) {
  const long primitives = std::max(1L, std::lround(dt_s / odometry_.primitive_s));
  const long n = primitives * push_.substeps;
  const double h = dt_s / double(n);
  for (long i = 0; i < n; ++i) {
    carry_arc(v_forward, omega, h);
    roll_and_bounce(v_forward, omega, h);
  }
}

// v <- v exp(-k dt), p <- p + v dt, then ball_contact.h with the box at the origin, heading (1, 0).
void LastSeenTracker::roll_and_bounce(double v_forward, double omega, double dt_s) {
  if (!ball_known_) return;
  ball_velocity_ *= std::exp(-push_.friction_per_s * dt_s);
  ball_ += ball_velocity_ * dt_s;
  bounce_ball_off_box({0.0, 0.0, 1.0, 0.0, v_forward, 0.0, omega},
                      {ball_.x(), ball_.y(), ball_velocity_.x(), ball_velocity_.y()}, push_.restitution);
}

void LastSeenTracker::carry(const Eigen::Vector2d& d, double c, double s) {
  for (Eigen::Vector2d* p : {&ball_, &goal_, &left_post_, &right_post_}) {
    const Eigen::Vector2d q = *p - d;
    *p = {c * q.x() + s * q.y(), -s * q.x() + c * q.y()};
  }
  if (push_.enabled) ball_velocity_ = {c * ball_velocity_.x() + s * ball_velocity_.y(), -s * ball_velocity_.x() + c * ball_velocity_.y()};
  if (!gated_) return;
  for (Eigen::Vector2d* p : {&ball_pending_.at, &goal_pending_.at, &posts_pending_.at, &posts_pending_.other}) {
    const Eigen::Vector2d q = *p - d;
    *p = {c * q.x() + s * q.y(), -s * q.x() + c * q.y()};
  }
}

const LastSeenTracker::TurnTrig& LastSeenTracker::turn_trig(double dtheta) {
  // Bitwise: -0 and +0 compare equal but their sines differ in sign; NaN (none yet) matches nothing.
  if (std::bit_cast<std::uint64_t>(turn_trig_.dtheta) != std::bit_cast<std::uint64_t>(dtheta)) turn_trig_ = {dtheta, std::sin(dtheta), std::cos(dtheta)};
  return turn_trig_;
}

double LastSeenTracker::bearing_deg(const Eigen::Vector2d& p) { return std::atan2(p.y(), p.x()) * kDegPerRad; }

}  // namespace vbrl
