// referee_call.h: a referee's call (idl/vbrl.idl RefereeCall, topic vbrl/referee) as vbrl's
// programs read and write it: the episode outcomes a referee can see, "ready" for the next
// start, and the checks every received call passes before it counts. Written by the
// referees (robot_agent/referee/, robot_emulator), read by real_agent (referee_listener.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/outcome.h"
#include "vbrl.h"

namespace vbrl {

enum class RefereeSignal : std::uint8_t {
  kGoal = vbrl_msg_REFEREE_GOAL,
  kBallOut = vbrl_msg_REFEREE_BALL_OUT,
  kRobotOut = vbrl_msg_REFEREE_ROBOT_OUT,
  kTimeUp = vbrl_msg_REFEREE_TIME_UP,
  kReady = vbrl_msg_REFEREE_READY,
};

// nullopt for a byte that names no call.
std::optional<RefereeSignal> referee_signal(std::uint8_t call);
const char* referee_signal_name(RefereeSignal s);  // "goal", "ball out", "robot out", "time up", "ready"
// The episode outcome an ending call gives (kGoal -> Outcome::kGoal, kTimeUp -> kTruncated);
// nullopt for kReady.
std::optional<Outcome> outcome_of(RefereeSignal s);
// The call for a simulator outcome (robot_emulator); nullopt for kRunning.
std::optional<RefereeSignal> signal_for(Outcome o);

// A call to publish. Throws std::invalid_argument when robot or referee_id is empty, longer
// than 63 characters or not printable ASCII without spaces.
vbrl_msg_RefereeCall make_referee_call(const std::string& robot, const std::string& referee_id, std::uint32_t seq,
                                       RefereeSignal s, double field_time_s);

// Why a received call cannot be taken, nullopt when it can: a robot or referee id that is
// empty, unterminated or not printable, an unknown call byte, seq 0, a non-finite time.
std::optional<std::string> referee_call_problem(const vbrl_msg_RefereeCall& c);

}  // namespace vbrl
