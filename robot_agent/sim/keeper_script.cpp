// keeper_script.cpp: the scripted keeper's place and its follow rule (see the header).
#include "robot_agent/sim/keeper_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "common/field.h"

namespace vbrl {

std::string KeeperLevel::name() const {
  if (speed_fraction == 0.0) return "still";
  char text[32];
  std::snprintf(text, sizeof text, "%g", speed_fraction);
  return text;
}

std::optional<KeeperLevel> parse_keeper_level(std::string_view text) {
  if (text == "still") return KeeperLevel{0.0};
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !(v > 0.0 && v <= 1.0)) return std::nullopt;
  return KeeperLevel{v};
}

RobotPose keeper_start_pose() {
  return {field::kGoalCentreX, field::kGoalLineY - field::kRobotLength / 2.0, 270.0};
}

KeeperScript::KeeperScript(KeeperLevel level, const PhysicsConfig& physics)
    : level_(level), top_speed_(level.speed_fraction * physics.wheel_speed) {}

int KeeperScript::join(SimWorld& world, int agent_id) const {
  FieldRobot keeper;
  keeper.agent_id = agent_id;
  keeper.pose = keeper_start_pose();
  keeper.slides = true;
  return world.add_robot(keeper);
}

void KeeperScript::reset(SimWorld& world, int index) const {
  FieldRobot& keeper = world.other(index);
  keeper.pose = keeper_start_pose();
  keeper.slide_speed = 0.0;
}

// Facing the field (heading 270), the keeper's left is +x: the slide speed is the x speed.
double KeeperScript::slide_speed(double keeper_x, double ball_x) const {
  const double target = std::clamp(ball_x, field::kGoalLeftPostX, field::kGoalRightPostX);
  const double gap = target - keeper_x;  // field units
  const double speed = std::min(top_speed_, std::abs(gap) / field::kPrimitiveSeconds);
  return gap >= 0 ? speed : -speed;
}

void KeeperScript::command(SimWorld& world, int index) const {
  FieldRobot& keeper = world.other(index);
  keeper.slide_speed = slide_speed(keeper.pose.x, world.ball_x());
}

}  // namespace vbrl
