// sim_world.cpp: PWS kinematics, ball contact and friction, end rules.
#include "robot_agent/sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/ball_contact.h"
#include "common/field.h"

namespace vbrl {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
bool on_field(double x, double y) { return x >= 0 && x <= field::kSide && y >= 0 && y <= field::kSide; }

// A heading in [0, 360) degrees: after a substep's turn of at most a few degrees one
// subtraction or addition; the remainder only for a start's heading further out, or what
// rounding leaves outside.
double wrapped_degrees(double heading_deg) {
  if (heading_deg >= 360.0) heading_deg -= 360.0;
  else if (heading_deg < 0.0) heading_deg += 360.0;
  if (heading_deg >= 0.0 && heading_deg < 360.0) return heading_deg;
  return std::fmod(std::fmod(heading_deg, 360.0) + 360.0, 360.0);  // -tiny + 360 rounded to 360
}

// PWS kinematics: v = (v_l + v_r) / 2 along the heading, omega = (v_r - v_l) / track
// (counter-clockwise), integrated exactly over dt. Turning, the centre runs along the arc of
// radius R = v / omega through delta = omega dt:
//   dx =  R (sin(theta + delta) - sin theta) = R (cos theta sin delta - sin theta (1 - cos delta)),
//   dy = -R (cos(theta + delta) - cos theta) = R (sin theta sin delta + cos theta (1 - cos delta)),
// and the heading's pair turns by delta's (HeadingTrig::turned_by): no sine is taken here.
// Straight on (omega = 0): dx = v cos theta dt, dy = v sin theta dt.
void drive_pws(RobotPose& pose, HeadingTrig& trig, const SubstepTurn& turn, double v_left, double v_right, double dt) {
  const double v = (v_left + v_right) / 2.0;  // field units / s
  if (std::abs(turn.omega_rad_s) < 1e-9) {
    pose.x += v * trig.cos * dt;
    pose.y += v * trig.sin * dt;
    pose.heading_deg = wrapped_degrees(pose.heading_deg);  // a start's heading may lie outside [0, 360)
    return;
  }
  const double radius = v / turn.omega_rad_s;  // field units, signed
  pose.x += radius * (trig.cos * turn.delta.sin - trig.sin * turn.one_minus_cos);
  pose.y += radius * (trig.sin * turn.delta.sin + trig.cos * turn.one_minus_cos);
  trig = trig.turned_by(turn.delta);
  pose.heading_deg = wrapped_degrees(pose.heading_deg + turn.delta_deg);
}

double turn_rate_rad_s(double v_left, double v_right) { return (v_right - v_left) / field::kRobotWidth; }

// Half-extents of the box projected on a unit axis (ax, ay), field units.
double box_radius_on(double c, double s, double ax, double ay) {
  return field::kRobotLength / 2.0 * std::abs(c * ax + s * ay) + field::kRobotWidth / 2.0 * std::abs(-s * ax + c * ay);
}

// Separating-axis test of two boxes; when they overlap, moves each half the least overlap
// apart and returns true.
bool push_apart(RobotPose& a, RobotPose& b) {
  const auto [ca, sa] = HeadingTrig::of_degrees(a.heading_deg);
  const auto [cb, sb] = HeadingTrig::of_degrees(b.heading_deg);
  const double axes[4][2] = {{ca, sa}, {-sa, ca}, {cb, sb}, {-sb, cb}};
  const double dx = b.x - a.x, dy = b.y - a.y;
  double least = std::numeric_limits<double>::infinity(), push_x = 0, push_y = 0;
  for (const auto& axis : axes) {
    const double d = dx * axis[0] + dy * axis[1];
    const double overlap = box_radius_on(ca, sa, axis[0], axis[1]) + box_radius_on(cb, sb, axis[0], axis[1]) - std::abs(d);
    if (overlap <= 0) return false;  // a separating axis: no contact
    if (overlap < least) {
      least = overlap;
      const double sign = d >= 0 ? 1.0 : -1.0;
      push_x = sign * axis[0] * overlap / 2.0;
      push_y = sign * axis[1] * overlap / 2.0;
    }
  }
  a.x -= push_x;
  a.y -= push_y;
  b.x += push_x;
  b.y += push_y;
  return true;
}

}  // namespace

SubstepTurn SubstepTurn::at(double omega_rad_s, double dt_s) {
  const double delta_rad = omega_rad_s * dt_s;
  const double half_sin = std::sin(0.5 * delta_rad);
  return {omega_rad_s, delta_rad, delta_rad * kDegPerRad, {std::cos(delta_rad), std::sin(delta_rad)}, 2.0 * half_sin * half_sin};
}

// The substep and its friction decay depend on the config only: taken once, not per primitive.
SimWorld::SimWorld(const PhysicsConfig& config)
    : config_(config),
      substep_s_(field::kPrimitiveSeconds / config.substeps),
      substep_decay_(std::exp(-config.friction_per_s * substep_s_)) {}

void SimWorld::reset(const StartConfig& start) {
  robot_ = start.robot;
  robot_trig_ = HeadingTrig::of_degrees(robot_.heading_deg);
  ball_x_ = start.ball_x;
  ball_y_ = start.ball_y;
  ball_vx_ = ball_vy_ = 0;
  primitives_ = 0;
  outcome_ = Outcome::kRunning;
  contacts_.clear();
}

long long SimWorld::contact_substeps(int i, int j) const {
  const auto it = contacts_.find({std::min(i, j), std::max(i, j)});
  return it == contacts_.end() ? 0 : it->second;
}

Outcome SimWorld::step(WheelCommand command) {
  if (outcome_ != Outcome::kRunning) return outcome_;
  const double v_left = motor_sign(command.left) * config_.wheel_speed * config_.left_wheel_gain;
  const double v_right = motor_sign(command.right) * config_.wheel_speed * config_.right_wheel_gain;
  const double dt = substep_s_;
  const double decay = substep_decay_;
  const SubstepTurn& turn = learner_turn(turn_rate_rad_s(v_left, v_right));
  for (int i = 0; i < config_.substeps && outcome_ == Outcome::kRunning; ++i) {
    const double prev_x = ball_x_, prev_y = ball_y_;
    move_robot(v_left, v_right, turn, dt);
    if (!others_.empty()) {
      move_others(dt);
      push_robots_apart();
    }
    move_ball(decay, dt);
    collide((v_left + v_right) / 2.0, turn.omega_rad_s);
    if (!others_.empty()) collide_others();
    outcome_ = judge(prev_x, prev_y);
  }
  ++primitives_;
  if (outcome_ == Outcome::kRunning && primitives_ >= field::kEpisodePrimitiveLimit) outcome_ = Outcome::kTruncated;
  return outcome_;
}

// The learner's PWS step (drive_pws above), its heading's pair carried along.
void SimWorld::move_robot(double v_left, double v_right, const SubstepTurn& turn, double dt) {
  drive_pws(robot_, robot_trig_, turn, v_left, v_right, dt);
}

const SubstepTurn& SimWorld::learner_turn(double omega_rad_s) {
  if (learner_turn_.omega_rad_s != omega_rad_s) learner_turn_ = SubstepTurn::at(omega_rad_s, substep_s_);
  return learner_turn_;
}

// Viscous friction dv/dt = -k v, integrated exactly over dt: v <- v exp(-k dt).
void SimWorld::move_ball(double decay, double dt) {
  ball_vx_ *= decay;
  ball_vy_ *= decay;
  ball_x_ += ball_vx_ * dt;
  ball_y_ += ball_vy_ * dt;
}

// The ball off the learner (ball_contact.h).
void SimWorld::collide(double v_forward, double omega) {
  bounce_ball_off_box({robot_.x, robot_.y, robot_trig_.cos, robot_trig_.sin, v_forward, 0.0, omega}, {ball_x_, ball_y_, ball_vx_, ball_vy_},
                      config_.restitution);
}

int SimWorld::add_robot(const FieldRobot& robot) {
  others_.push_back(robot);
  return int(others_.size());
}

void SimWorld::remove_robot(int index) { others_.erase(others_.begin() + (index - 1)); }

std::vector<RobotPose> SimWorld::poses_seen_by(int index) const {
  std::vector<RobotPose> poses;
  for (int i = 0; i <= int(others_.size()); ++i) {
    if (i != index) poses.push_back(pose_of(i));
  }
  return poses;
}

// Each other robot's wheel speeds (true to the nominal, no wheel gain) or slide, for dt.
void SimWorld::move_others(double dt) {
  for (FieldRobot& r : others_) {
    HeadingTrig trig = HeadingTrig::of_degrees(r.pose.heading_deg);
    if (r.slides) {
      r.pose.x -= trig.sin * r.slide_speed * dt;
      r.pose.y += trig.cos * r.slide_speed * dt;
    } else {
      const double vl = motor_sign(r.wheels.left) * config_.wheel_speed, vr = motor_sign(r.wheels.right) * config_.wheel_speed;
      drive_pws(r.pose, trig, SubstepTurn::at(turn_rate_rad_s(vl, vr), dt), vl, vr, dt);
    }
  }
}

void SimWorld::collide_others() {
  for (const FieldRobot& r : others_) {
    const HeadingTrig trig = HeadingTrig::of_degrees(r.pose.heading_deg);
    double v_forward = 0.0, v_left = 0.0, omega = 0.0;
    if (r.slides) {
      v_left = r.slide_speed;
    } else {
      const double vl = motor_sign(r.wheels.left) * config_.wheel_speed, vr = motor_sign(r.wheels.right) * config_.wheel_speed;
      v_forward = (vl + vr) / 2.0;
      omega = turn_rate_rad_s(vl, vr);
    }
    bounce_ball_off_box({r.pose.x, r.pose.y, trig.cos, trig.sin, v_forward, v_left, omega},
                        {ball_x_, ball_y_, ball_vx_, ball_vy_}, config_.restitution);
  }
}

// Every pair once, the learner (index 0) first; one pass per substep (a substep moves a
// robot at most 0.5 field units, so overlaps stay small and one pass resolves them).
void SimWorld::push_robots_apart() {
  for (int i = 0; i <= int(others_.size()); ++i) {
    for (int j = i + 1; j <= int(others_.size()); ++j) {
      if (push_apart(i == 0 ? robot_ : others_[i - 1].pose, others_[j - 1].pose)) ++contacts_[{i, j}];
    }
  }
}

Outcome SimWorld::judge(double prev_ball_x, double prev_ball_y) const {
  if (ball_y_ > field::kGoalLineY && prev_ball_y <= field::kGoalLineY) {
    // Where the ball centre crossed the goal line, interpolated along this substep.
    const double t = (field::kGoalLineY - prev_ball_y) / (ball_y_ - prev_ball_y);
    const double cross_x = prev_ball_x + t * (ball_x_ - prev_ball_x);
    if (cross_x > field::kGoalLeftPostX && cross_x < field::kGoalRightPostX) return Outcome::kGoal;
  }
  if (!on_field(ball_x_, ball_y_)) return Outcome::kBallOut;
  if (!on_field(robot_.x, robot_.y)) return Outcome::kRobotOut;
  for (const FieldRobot& r : others_) {
    if (r.out_ends_episode && !on_field(r.pose.x, r.pose.y)) return Outcome::kRobotOut;
  }
  return Outcome::kRunning;
}

}  // namespace vbrl
