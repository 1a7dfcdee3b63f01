// twist_drive.cpp: the differential-drive relations of twist_drive.h.
#include "robot_agent/real/twist_drive.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vbrl {
namespace {

// The wheel command whose speed (+V, 0, -V) is nearest `fraction` of V.
MotorCommand nearest(double fraction) {
  if (fraction > 0.5) return MotorCommand::kForward;
  if (fraction < -0.5) return MotorCommand::kBack;
  return MotorCommand::kStop;
}

}  // namespace

void check_twist_config(const TwistConfig& config) {
  const auto positive = [](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0) throw std::invalid_argument(std::string(what) + " " + std::to_string(v) + ": must be a positive number");
  };
  positive(config.wheel_base_m, "wheel base (m)");
  positive(config.top_speed_m_s, "top speed (m/s)");
}

ros2::Twist twist_for(WheelCommand command, const TwistConfig& config) {
  const double left = motor_sign(command.left), right = motor_sign(command.right);
  ros2::Twist t{};
  t.linear.x = (left + right) / 2.0 * config.top_speed_m_s;
  t.angular.z = (right - left) * config.top_speed_m_s / config.wheel_base_m;
  return t;
}

std::optional<WheelCommand> wheels_for(const ros2::Twist& twist, const TwistConfig& config) {
  const double v = twist.linear.x, w = twist.angular.z;
  if (!std::isfinite(v) || !std::isfinite(w)) return std::nullopt;
  const double left = v - w * config.wheel_base_m / 2.0, right = v + w * config.wheel_base_m / 2.0;
  return WheelCommand{nearest(left / config.top_speed_m_s), nearest(right / config.top_speed_m_s)};
}

bool is_zero(const ros2::Twist& t) {
  return t.linear.x == 0 && t.linear.y == 0 && t.linear.z == 0 && t.angular.x == 0 && t.angular.y == 0 && t.angular.z == 0;
}

}  // namespace vbrl
