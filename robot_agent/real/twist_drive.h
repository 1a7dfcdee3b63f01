// twist_drive.h: the 9 wheel commands as a ROS 2 robot's velocity command
// (geometry_msgs/msg/Twist on cmd_vel), and back. Used by the Twist sink (twist_sink.h) and by
// robot_emulator --ros2, which turns the Twist it gets into the wheel command it applies.
//
// A differential drive whose wheels run at v_l and v_r (m/s, forward positive), b apart (m),
// moves forward at v = (v_l + v_r) / 2 and turns at w = (v_r - v_l) / b (rad/s, counter-clockwise
// seen from above positive: REP 103's z up). Each wheel command is -1, 0 or +1 times the top
// speed V (motor_sign), so
//   linear.x  = (s_l + s_r) / 2 * V        (m/s; +V forward, 0 for a spin)
//   angular.z = (s_r - s_l) * V / b        (rad/s; +-2V/b for a spin on the spot)
// and every other field is 0. Back from a Twist: v_l = v - w b / 2, v_r = v + w b / 2, each
// wheel F, S or B by the nearest of +V, 0, -V (so a Twist from another driver is rounded).
#pragma once

#include <optional>

#include "common/action_space.h"
#include "robot_agent/real/ros2_topics.h"

namespace vbrl {

// The robot's kinematics; the defaults are a TurtleBot 3 Burger's (wheel separation 0.160 m,
// top linear speed 0.22 m/s; a spin at 2 x 0.22 / 0.160 = 2.75 rad/s, inside its 2.84).
struct TwistConfig {
  double wheel_base_m = 0.160;   // b: distance between the two wheels' contact points, metres
  double top_speed_m_s = 0.22;   // V: a wheel's speed under "F", metres per second
};

// Throws std::invalid_argument naming the field when a value is not finite and positive.
void check_twist_config(const TwistConfig& config);

ros2::Twist twist_for(WheelCommand command, const TwistConfig& config);
// The wheel command nearest to `twist`; nullopt when a value it uses is not finite.
std::optional<WheelCommand> wheels_for(const ros2::Twist& twist, const TwistConfig& config);
bool is_zero(const ros2::Twist& twist);  // every component 0: the robot stands still

}  // namespace vbrl
