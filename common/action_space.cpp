// action_space.cpp: action index <-> wheel commands <-> labels.
#include "common/action_space.h"

#include <cassert>

namespace vbrl {
namespace {
constexpr char kLetter[] = {'F', 'S', 'B'};
}

WheelCommand wheel_command(int action) {
  assert(valid_action_index(action));
  return {MotorCommand(action / 3), MotorCommand(action % 3)};
}

int action_index(WheelCommand w) { return int(w.left) * 3 + int(w.right); }

double motor_sign(MotorCommand m) {
  switch (m) {
    case MotorCommand::kForward: return 1.0;
    case MotorCommand::kStop: return 0.0;
    case MotorCommand::kBack: return -1.0;
  }
  return 0.0;
}

std::string action_label(int action) {
  const WheelCommand w = wheel_command(action);
  return {kLetter[int(w.left)], kLetter[int(w.right)]};
}

std::optional<int> parse_action_label(std::string_view label) {
  for (int a = 0; a < kNumActions; ++a) {
    if (action_label(a) == label) return a;
  }
  return std::nullopt;
}

}  // namespace vbrl
