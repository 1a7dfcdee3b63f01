// referee_call.cpp: the call bytes and the checks of referee_call.h.
#include "robot_agent/referee/referee_call.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/dds.h"
#include "common/wire_string.h"

namespace vbrl {
namespace {

// An id of 1..63 printable ASCII characters without spaces, NUL-terminated within N bytes.
template <std::size_t N>
bool good_id(const char (&s)[N]) {
  const std::size_t n = wire_view(s).size();
  if (n == 0 || n == N) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (s[i] <= ' ' || s[i] > '~') return false;
  }
  return true;
}

}  // namespace

std::optional<RefereeSignal> referee_signal(std::uint8_t call) {
  if (call < vbrl_msg_REFEREE_GOAL || call > vbrl_msg_REFEREE_READY) return std::nullopt;
  return RefereeSignal(call);
}

const char* referee_signal_name(RefereeSignal s) {
  switch (s) {
    case RefereeSignal::kGoal: return "goal";
    case RefereeSignal::kBallOut: return "ball out";
    case RefereeSignal::kRobotOut: return "robot out";
    case RefereeSignal::kTimeUp: return "time up";
    case RefereeSignal::kReady: return "ready";
  }
  return "?";
}

std::optional<Outcome> outcome_of(RefereeSignal s) {
  switch (s) {
    case RefereeSignal::kGoal: return Outcome::kGoal;
    case RefereeSignal::kBallOut: return Outcome::kBallOut;
    case RefereeSignal::kRobotOut: return Outcome::kRobotOut;
    case RefereeSignal::kTimeUp: return Outcome::kTruncated;
    case RefereeSignal::kReady: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<RefereeSignal> signal_for(Outcome o) {
  switch (o) {
    case Outcome::kGoal: return RefereeSignal::kGoal;
    case Outcome::kBallOut: return RefereeSignal::kBallOut;
    case Outcome::kRobotOut: return RefereeSignal::kRobotOut;
    case Outcome::kTruncated: return RefereeSignal::kTimeUp;
    case Outcome::kRunning: return std::nullopt;
  }
  return std::nullopt;
}

vbrl_msg_RefereeCall make_referee_call(const std::string& robot, const std::string& referee_id, std::uint32_t seq,
                                       RefereeSignal s, double field_time_s) {
  vbrl_msg_RefereeCall c{};
  if (robot.size() >= sizeof c.robot) throw std::invalid_argument("referee: robot name '" + robot + "' is longer than 63 characters");
  if (referee_id.size() >= sizeof c.referee_id) throw std::invalid_argument("referee: referee id '" + referee_id + "' is longer than 63 characters");
  to_wire(c.robot, robot);
  to_wire(c.referee_id, referee_id);
  if (!good_id(c.robot)) throw std::invalid_argument("referee: robot name '" + robot + "' must be 1 to 63 printable characters, no spaces");
  if (!good_id(c.referee_id)) throw std::invalid_argument("referee: referee id '" + referee_id + "' must be 1 to 63 printable characters, no spaces");
  c.call_seq = seq;
  c.call = std::uint8_t(s);
  c.field_time_s = field_time_s;
  return c;
}

std::optional<std::string> referee_call_problem(const vbrl_msg_RefereeCall& c) {
  if (!good_id(c.robot)) return "bad robot name";
  if (!good_id(c.referee_id)) return "bad referee id";
  if (!referee_signal(c.call)) return "unknown call " + std::to_string(int(c.call));
  if (c.call_seq == 0) return "call_seq 0";
  if (!std::isfinite(c.field_time_s)) return "non-finite field time";
  return std::nullopt;
}

}  // namespace vbrl
