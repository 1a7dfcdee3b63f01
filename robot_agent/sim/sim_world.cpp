// sim_world.cpp: PWS kinematics, ball contact and friction, end rules.
#include "robot_agent/sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/field.h"

namespace vbrl {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
bool on_field(double x, double y) { return x >= 0 && x <= field::kSide && y >= 0 && y <= field::kSide; }

}  // namespace

// The substep and its friction decay depend on the config only: taken once, not per primitive.
SimWorld::SimWorld(const PhysicsConfig& config)
    : config_(config),
      substep_s_(field::kPrimitiveSeconds / config.substeps),
      substep_decay_(std::exp(-config.friction_per_s * substep_s_)) {}

void SimWorld::reset(const StartConfig& start) {
  robot_ = start.robot;
  ball_x_ = start.ball_x;
  ball_y_ = start.ball_y;
  ball_vx_ = ball_vy_ = 0;
  primitives_ = 0;
  outcome_ = Outcome::kRunning;
}

Outcome SimWorld::step(WheelCommand command) {
  if (outcome_ != Outcome::kRunning) return outcome_;
  const double v_left = motor_sign(command.left) * config_.wheel_speed * config_.left_wheel_gain;
  const double v_right = motor_sign(command.right) * config_.wheel_speed * config_.right_wheel_gain;
  const double dt = substep_s_;
  const double decay = substep_decay_;
  for (int i = 0; i < config_.substeps && outcome_ == Outcome::kRunning; ++i) {
    const double prev_x = ball_x_, prev_y = ball_y_;
    move_robot(v_left, v_right, dt);
    move_ball(decay, dt);
    collide((v_left + v_right) / 2.0, (v_right - v_left) / field::kRobotWidth);
    outcome_ = judge(prev_x, prev_y);
  }
  ++primitives_;
  if (outcome_ == Outcome::kRunning && primitives_ >= field::kEpisodePrimitiveLimit) outcome_ = Outcome::kTruncated;
  return outcome_;
}

// PWS kinematics: v = (v_l + v_r) / 2 along the heading, omega = (v_r - v_l) / track
// (counter-clockwise). Integrated exactly along the arc of radius v / omega.
void SimWorld::move_robot(double v_left, double v_right, double dt) {
  const double v = (v_left + v_right) / 2.0;
  const double omega = (v_right - v_left) / field::kRobotWidth;  // rad / s
  const double theta = robot_.heading_deg / kDegPerRad;
  const HeadingTrig& now = heading_trig();
  if (std::abs(omega) < 1e-9) {
    robot_.x += v * now.cos * dt;
    robot_.y += v * now.sin * dt;
  } else {
    const double radius = v / omega;
    robot_.x += radius * (std::sin(theta + omega * dt) - now.sin);
    robot_.y -= radius * (std::cos(theta + omega * dt) - now.cos);
  }
  robot_.heading_deg = std::fmod(robot_.heading_deg + omega * dt * kDegPerRad + 360.0, 360.0);
}

const SimWorld::HeadingTrig& SimWorld::heading_trig() {
  if (heading_trig_.heading_deg != robot_.heading_deg) {
    const double theta = robot_.heading_deg / kDegPerRad;
    heading_trig_ = {robot_.heading_deg, std::cos(theta), std::sin(theta)};
  }
  return heading_trig_;
}

// Viscous friction dv/dt = -k v, integrated exactly over dt: v <- v exp(-k dt).
void SimWorld::move_ball(double decay, double dt) {
  ball_vx_ *= decay;
  ball_vy_ *= decay;
  ball_x_ += ball_vx_ * dt;
  ball_y_ += ball_vy_ * dt;
}

// Ball (circle) against robot (rectangle, 20 long, 16 wide). In the robot frame (x forward,
// y left) the closest point p of the rectangle to the ball centre c gives the contact
// normal n = (c - p) / |c - p|. The ball is pushed out to touch, and if it is approaching
// the robot surface, whose velocity at p is v_p = v + omega x (p - centre), its normal
// relative speed is reversed and scaled by e: (v_b - v_p).n <- -e (v_b - v_p).n.
void SimWorld::collide(double v_forward, double omega) {
  const HeadingTrig& trig = heading_trig();
  const double c = trig.cos, s = trig.sin;
  const double dx = ball_x_ - robot_.x, dy = ball_y_ - robot_.y;
  const double bx = c * dx + s * dy, by = -s * dx + c * dy;  // ball in robot frame
  const double hx = field::kRobotLength / 2.0, hy = field::kRobotWidth / 2.0;
  double px = std::clamp(bx, -hx, hx), py = std::clamp(by, -hy, hy);
  double nx = bx - px, ny = by - py;
  // hypot(nx, ny) >= max(|nx|, |ny|): a ball that far off in either axis does not touch.
  if (std::abs(nx) >= field::kBallRadius || std::abs(ny) >= field::kBallRadius) return;
  double dist = std::hypot(nx, ny);
  if (dist >= field::kBallRadius) return;
  if (dist < 1e-9) {  // centre inside the body: leave through the nearest face
    const double to_front = hx - bx, to_back = bx + hx, to_left = hy - by, to_right = by + hy;
    const double m = std::min({to_front, to_back, to_left, to_right});
    nx = ny = 0;
    if (m == to_front) { nx = 1; px = hx; }
    else if (m == to_back) { nx = -1; px = -hx; }
    else if (m == to_left) { ny = 1; py = hy; }
    else { ny = -1; py = -hy; }
    dist = 0;
  } else {
    nx /= dist;
    ny /= dist;
  }
  const double new_bx = px + nx * field::kBallRadius, new_by = py + ny * field::kBallRadius;
  ball_x_ = robot_.x + c * new_bx - s * new_by;
  ball_y_ = robot_.y + s * new_bx + c * new_by;
  // Surface velocity at p in the robot frame: (v - omega p_y, omega p_x).
  const double vpx = v_forward - omega * py, vpy = omega * px;
  const double vbx = c * ball_vx_ + s * ball_vy_, vby = -s * ball_vx_ + c * ball_vy_;
  const double rel_n = (vbx - vpx) * nx + (vby - vpy) * ny;
  if (rel_n >= 0) return;
  const double impulse = -(1.0 + config_.restitution) * rel_n;
  const double nvbx = vbx + impulse * nx, nvby = vby + impulse * ny;
  ball_vx_ = c * nvbx - s * nvby;
  ball_vy_ = s * nvbx + c * nvby;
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
  return Outcome::kRunning;
}

}  // namespace vbrl
