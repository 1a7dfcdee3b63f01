// motor_line.h: the motor protocol's one line, "M <left> <right>\n" (motor_sink.h sends it):
// formatted by the agent for every primitive, parsed by whoever drives the wheels (the real
// agent's test plays that robot; tests/fuzz/fuzz_motor_line.cpp holds the two to each other).
//
// Grammar, exactly, 6 bytes (kMotorLineBytes):
//   line  = "M" SP wheel SP wheel LF
//   wheel = "F" (forward) / "S" (stop) / "B" (back)      left wheel first
// Nothing else is a motor line: no other case, no extra or missing space, no CR, no bytes
// after the LF; so parse_motor_line(s) holds a command only when motor_line of it is s.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "common/action_space.h"

namespace vbrl {

inline constexpr std::size_t kMotorLineBytes = 6;  // "M F B\n"

std::string motor_line(WheelCommand command);  // "M F B\n": left forward, right back
// The command `line` carries, nullopt unless it is exactly one line of the grammar above.
std::optional<WheelCommand> parse_motor_line(std::string_view line);

}  // namespace vbrl
