// action_space.h: the 9 action primitives of the paper (section 4.1b): left motor x right
// motor, each Forward / Stop / Back. Labels as in the paper's Table 1, left letter first:
// "FF", "FS", "FB", "SF", ... "BB". Index = left * 3 + right with F = 0, S = 1, B = 2.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace vbrl {

inline constexpr int kNumActions = 9;

enum class MotorCommand { kForward = 0, kStop = 1, kBack = 2 };

struct WheelCommand {
  MotorCommand left;
  MotorCommand right;
};

WheelCommand wheel_command(int action);  // action must be in [0, 9)
int action_index(WheelCommand w);
double motor_sign(MotorCommand m);       // +1 forward, 0 stop, -1 back
std::string action_label(int action);    // "FB": left forward, right back (spins right)
std::optional<int> parse_action_label(std::string_view label);
inline bool valid_action_index(long long a) { return a >= 0 && a < kNumActions; }

}  // namespace vbrl
