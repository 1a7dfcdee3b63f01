// start_sampler.cpp: the start distribution of docs/EVALUATION.md.
#include "common/start_sampler.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "common/field.h"
#include "common/random_draws.h"

namespace vbrl {
namespace {

constexpr double kLineMargin = 15.0;     // field units from every line (docs/EVALUATION.md)
constexpr double kMinSeparation = 20.0;  // robot-ball centre distance at d = 1 (docs/EVALUATION.md)

double uniform(std::mt19937_64& rng, double a, double b) { return uniform_draw(rng, a, b); }
double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }
bool inside_margin(double x, double y) {
  return x >= kLineMargin && x <= field::kSide - kLineMargin && y >= kLineMargin &&
         y <= field::kSide - kLineMargin;
}

StartConfig draw_near_goal(double d, std::mt19937_64& rng) {
  StartConfig s;
  // Ball: polar around the goal centre, angle measured from the goal's normal (-y).
  const double ball_dist = uniform(rng, 20.0, 20.0 + 150.0 * d);
  const double ball_off = deg2rad(uniform(rng, -1.0, 1.0) * (5.0 + 75.0 * d));
  s.ball_x = field::kGoalCentreX + ball_dist * std::sin(ball_off);
  s.ball_y = field::kGoalLineY - ball_dist * std::cos(ball_off);
  // Robot: behind the ball on the goal-ball line, rotated around the ball.
  const double robot_dist = uniform(rng, 20.0, 25.0 + 50.0 * d);
  const double line_angle = std::atan2(s.ball_y - field::kGoalLineY, s.ball_x - field::kGoalCentreX);
  const double around = line_angle + deg2rad(uniform(rng, -1.0, 1.0) * (10.0 + 170.0 * d));
  s.robot.x = s.ball_x + robot_dist * std::cos(around);
  s.robot.y = s.ball_y + robot_dist * std::sin(around);
  const double to_ball_deg = std::atan2(s.ball_y - s.robot.y, s.ball_x - s.robot.x) * 180.0 / std::numbers::pi;
  s.robot.heading_deg = to_ball_deg + uniform(rng, -1.0, 1.0) * (10.0 + 170.0 * d);
  return s;
}

StartConfig draw_anywhere(std::mt19937_64& rng) {
  StartConfig s;
  s.robot.x = uniform(rng, kLineMargin, field::kSide - kLineMargin);
  s.robot.y = uniform(rng, kLineMargin, field::kSide - kLineMargin);
  s.ball_x = uniform(rng, kLineMargin, field::kSide - kLineMargin);
  s.ball_y = uniform(rng, kLineMargin, field::kSide - kLineMargin);
  s.robot.heading_deg = uniform(rng, 0.0, 360.0);
  return s;
}

}  // namespace

StartConfig sample_start(double d, std::mt19937_64& rng) {
  assert(d >= 0.0 && d <= 1.0);
  for (;;) {
    const StartConfig s = d < 1.0 ? draw_near_goal(d, rng) : draw_anywhere(rng);
    if (!inside_margin(s.robot.x, s.robot.y) || !inside_margin(s.ball_x, s.ball_y)) continue;
    if (d >= 1.0 && std::hypot(s.robot.x - s.ball_x, s.robot.y - s.ball_y) < kMinSeparation) continue;
    return s;
  }
}

}  // namespace vbrl
