// agent_id.h: agent ids nobody can take (docs/PROTOCOL.md "Agent ids"). The server binds an
// id to the first participant that uses it and refuses it to every other, silently: a
// refused report or mission request is simply not answered. So an id must not be guessable
// before its agent uses it: the default ids of sim_agent (sim-<host>-<pid>-<random>-<k>) and
// real_agent (real-<host>-<random>) carry 64 random bits a peer cannot predict, and an agent
// whose opening report or mission request goes unanswered through kResendsBeforeFreshId
// resends while its server is live takes a fresh id by itself (fresh_agent_id) and says so.
#pragma once

#include <string>

namespace vbrl {

// Resends of an episode's opening report (seq 0) or mission request, unanswered while the
// attached server is live, after which the id is taken to be refused (resend_after_s apart:
// 3 s at the default 1 s; a server answers a live agent's report in milliseconds).
inline constexpr int kResendsBeforeFreshId = 3;

// 16 hex digits (64 bits) from std::random_device, the operating system's entropy source.
std::string random_id_part();

// The host name, cut to at most `max_chars` characters so ids stay within 63.
std::string short_host_name(std::size_t max_chars = 24);

// `base` with a new random part, then `suffix`: "<base>-<random><suffix>", base cut so the
// result has at most 63 characters.
std::string fresh_agent_id(const std::string& base, const std::string& suffix = "");

}  // namespace vbrl
