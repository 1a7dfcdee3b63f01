// expert_controller.cpp: push / orbit / go towards the point behind the ball, then steer.
#include "research/expert_controller.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/action_space.h"
#include "common/field.h"

namespace vbrl {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kTargetMargin = 12.0;  // field units: targets are kept this far inside the lines

using Vec = Eigen::Vector2d;  // field frame, field units
double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
double length(const Vec& a) { return std::hypot(a.x(), a.y()); }
Vec at_angle(double rad) { return {std::cos(rad), std::sin(rad)}; }

double wrap_deg(double deg) {  // into (-180, 180]
  deg = std::fmod(deg + 180.0, 360.0);
  if (deg < 0) deg += 360.0;
  return deg - 180.0;
}

Vec inside_field(const Vec& p) {
  return {std::clamp(p.x(), kTargetMargin, field::kSide - kTargetMargin),
          std::clamp(p.y(), kTargetMargin, field::kSide - kTargetMargin)};
}

// Heading error (degrees, counter-clockwise positive) -> spin, arc or straight.
int steer(const ExpertConfig& c, double error_deg) {
  using M = MotorCommand;
  if (error_deg > c.spin_deg) return action_index({M::kBack, M::kForward});      // BF: spin left
  if (error_deg < -c.spin_deg) return action_index({M::kForward, M::kBack});     // FB: spin right
  if (error_deg > c.arc_deg) return action_index({M::kStop, M::kForward});       // SF: arc left
  if (error_deg < -c.arc_deg) return action_index({M::kForward, M::kStop});      // FS: arc right
  return action_index({M::kForward, M::kForward});                               // FF
}

// The orbit target: orbit_step_deg further round the ball from the robot, towards the behind
// side, or the behind point itself once the robot is within one step of it.
Vec orbit_target(const ExpertConfig& c, const Vec& ball, const Vec& robot_from_ball, const Vec& behind_dir) {
  const double here = std::atan2(robot_from_ball.y(), robot_from_ball.x());
  const double goal_side = std::atan2(behind_dir.y(), behind_dir.x());
  const double gap = wrap_deg((goal_side - here) * kDegPerRad);
  if (std::abs(gap) <= c.orbit_step_deg) return ball + c.behind * behind_dir;
  const double step = (gap > 0 ? c.orbit_step_deg : -c.orbit_step_deg) / kDegPerRad;
  return ball + c.orbit_radius * at_angle(here + step);
}

}  // namespace

int expert_action(const ExpertConfig& c, const RobotPose& robot, double ball_x, double ball_y) {
  const Vec ball(ball_x, ball_y), me(robot.x, robot.y);
  const Vec goal(field::kGoalCentreX, field::kGoalLineY);
  const Vec from_goal = ball - goal;
  const Vec behind_dir = (1.0 / std::max(length(from_goal), 1e-9)) * from_goal;  // unit, goal -> ball
  const Vec rel = me - ball;
  const double along = rel.dot(behind_dir);            // field units behind the ball
  const double lateral = cross(behind_dir, rel);       // field units off the goal-ball line
  Vec target;
  if (along > 0 && std::abs(lateral) < c.push_lateral)
    target = ball;                                                   // push
  else if (length(rel) < c.orbit_radius)
    target = inside_field(orbit_target(c, ball, rel, behind_dir));  // orbit
  else
    target = inside_field(ball + c.behind * behind_dir);             // go
  const Vec to = target - me;
  return steer(c, wrap_deg(std::atan2(to.y(), to.x()) * kDegPerRad - robot.heading_deg));
}

ExpertRun run_expert_episode(const ExpertConfig& config, const StartConfig& start, const ExpertObserver& observe) {
  SimWorld world;
  world.reset(start);
  ExpertRun run;
  while (run.outcome == Outcome::kRunning) {
    const int action = expert_action(config, world.robot(), world.ball_x(), world.ball_y());
    if (observe) observe(world, action);
    run.outcome = world.step(wheel_command(action));
    ++run.primitives;
  }
  return run;
}

}  // namespace vbrl
