// key_referee.h: the referee a person plays: one key per call, read from the terminal
// without Enter (raw mode, restored on exit), or character by character from a pipe.
// g = goal, b = ball out, o = robot out, t = time up, r = ready (robot and ball placed),
// q or end of input = quit; anything else is named as not a call and ignored.
#pragma once

#include <atomic>
#include <optional>

#include "robot_agent/referee/referee_writer.h"

namespace vbrl {

// The call a key stands for; nullopt for any other key.
std::optional<RefereeSignal> key_call(char key);

// Reads keys from stdin until q, end of input or `stop`; returns the calls made.
int run_key_referee(RefereeWriter& writer, const std::atomic<bool>& stop);

}  // namespace vbrl
