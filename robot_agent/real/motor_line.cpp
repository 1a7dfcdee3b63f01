// motor_line.cpp: formatting and strict parsing of the motor protocol line (motor_line.h).
#include "robot_agent/real/motor_line.h"

namespace vbrl {
namespace {

constexpr char kLetter[] = {'F', 'S', 'B'};  // indexed by MotorCommand

std::optional<MotorCommand> parse_wheel(char letter) {
  for (int m = 0; m < 3; ++m) {
    if (kLetter[m] == letter) return MotorCommand(m);
  }
  return std::nullopt;
}

}  // namespace

std::string motor_line(WheelCommand c) { return {'M', ' ', kLetter[int(c.left)], ' ', kLetter[int(c.right)], '\n'}; }

std::optional<WheelCommand> parse_motor_line(std::string_view line) {
  if (line.size() != kMotorLineBytes) return std::nullopt;
  if (line[0] != 'M' || line[1] != ' ' || line[3] != ' ' || line[5] != '\n') return std::nullopt;
  const std::optional<MotorCommand> left = parse_wheel(line[2]), right = parse_wheel(line[4]);
  if (!left || !right) return std::nullopt;
  return WheelCommand{*left, *right};
}

}  // namespace vbrl
