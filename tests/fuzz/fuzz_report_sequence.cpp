// fuzz_report_sequence.cpp: libFuzzer target for the Learner's report validation.
// Feeds: the bytes, read as a sequence of up to kMaxMessages wire messages from a handful of
// agents: StateReports (decoded as qserver decodes them, wire_codec.h, an unknown mode counted
// as the server counts it) and MissionRequests, with episode and seq mostly near the agent's
// last ones (resends, the next step, steps skipped or going back, a new episode) and every
// other field anything; each sequence goes to a fresh Learner of every preset (paper, beyond,
// rich), whose layouts and learning rules differ.
// Must hold after every message: no crash (AddressSanitizer, UBSan), every Q finite, an
// answered action in 0..8, a refused report counted once, and the table changed only by a
// report the Learner took whole in a learning episode (no rejection, one more update
// counted); a mission request never changes it.
#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "server/learner.h"
#include "common/wire_string.h"
#include "server/preset.h"
#include "server/wire_codec.h"

namespace vbrl {
namespace {

constexpr int kMaxMessages = 100;
constexpr std::array<const char*, 3> kAgents = {"sim-a", "sim-b", "sim-c"};

// What the generator remembers of each agent so its next message can follow on.
struct AgentCursor {
  std::uint32_t episode = 1;
  std::uint32_t seq = 0;
};

[[noreturn]] void violated(const char* what) {
  std::fputs(what, stderr);
  std::fputc('\n', stderr);
  std::abort();
}

template <std::size_t N>
void fill_agent_id(FuzzedDataProvider& in, char (&id)[N], int* agent) {
  const int pick = in.ConsumeIntegralInRange<int>(0, int(kAgents.size()) + 1);
  *agent = pick < int(kAgents.size()) ? pick : -1;
  if (pick < int(kAgents.size())) std::strncpy(id, kAgents[pick], N);  // a known agent
  else if (pick == int(kAgents.size())) id[0] = '\0';                   // the empty id
  else {                                                                // any bytes, maybe unterminated
    const std::string bytes = in.ConsumeBytesAsString(N);
    std::memcpy(id, bytes.data(), bytes.size());
  }
}

std::uint32_t next_episode(FuzzedDataProvider& in, const AgentCursor& c) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: return c.episode;
    case 1: return c.episode + 1;
    case 2: return c.episode - 1;
    default: return in.ConsumeIntegral<std::uint32_t>();
  }
}

std::uint32_t next_seq(FuzzedDataProvider& in, const AgentCursor& c) {
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: return 0;            // opens an episode
    case 1: return c.seq + 1;    // the next step
    case 2: return c.seq;        // a resend
    case 3: return c.seq + 2;    // a step skipped
    case 4: return c.seq - 1;    // going back (wraps at 0)
    default: return in.ConsumeIntegral<std::uint32_t>();
  }
}

std::int32_t any_state(FuzzedDataProvider& in, const StateLayout& layout) {
  const std::int32_t raw = in.ConsumeIntegral<std::int32_t>();
  if (in.ConsumeBool()) return raw;
  return std::int32_t(std::uint32_t(raw) % std::uint32_t(layout.count()));  // in range, maybe not a valid index
}

double any_reward(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return std::numeric_limits<double>::quiet_NaN();
    case 3: return in.ConsumeBool() ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    case 4: return in.ConsumeProbability<double>();
    default: {
      const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
  }
}

vbrl_msg_StateReport any_report(FuzzedDataProvider& in, const StateLayout& layout, std::array<AgentCursor, kAgents.size()>& cursors) {
  vbrl_msg_StateReport m{};
  int agent = -1;
  fill_agent_id(in, m.agent_id, &agent);
  AgentCursor scratch;
  AgentCursor& c = agent >= 0 ? cursors[agent] : scratch;
  m.episode = next_episode(in, c);
  m.seq = next_seq(in, c);
  m.state = any_state(in, layout);
  m.reward = any_reward(in);
  m.terminated = in.ConsumeBool();
  m.truncated = in.ConsumeBool();
  m.capped = in.ConsumeBool();
  m.primitives = in.ConsumeIntegral<std::uint32_t>();
  m.mode = in.ConsumeBool() ? in.ConsumeIntegral<std::uint8_t>() : std::uint8_t(in.ConsumeBool());
  m.state_layout = in.ConsumeIntegralInRange<int>(0, 7) ? layout.code() : in.ConsumeIntegral<std::uint32_t>();
  c = {m.episode, m.seq};
  return m;
}

// The table as it was before the message being fed, to tell whether the message changed it.
class TableWatch {
 public:
  explicit TableWatch(const Learner& learner) : learner_(learner), before_(learner.table().values()) {}
  // Fails the run when the table changed without `may_change`, or holds a non-finite value.
  void check(bool may_change) {
    const QValues& q = learner_.table().values();
    const bool changed = std::memcmp(q.data(), before_.data(), sizeof(double) * std::size_t(q.size())) != 0;
    if (changed && !may_change) violated("the table changed on a message that may not change it");
    if (changed && !q.allFinite()) violated("a Q value is not finite");
    if (changed) before_ = q;
  }

 private:
  const Learner& learner_;
  QValues before_;
};

// One report, as qserver takes it: decoded, refused if its mode is unknown (by the answer path,
// before the Learner), else learned from.
void feed_report(Learner& learner, TableWatch& table, const vbrl_msg_StateReport& wire) {
  const std::uint64_t updates = learner.updates(), rejected = learner.rejected_total();
  const std::optional<StateMsg> m = decode(wire);
  if (!m) {
    table.check(false);
    return;
  }
  const Answer answer = learner.on_state(*m);
  if (answer.action && !valid_action_index(*answer.action)) violated("an answered action is out of range");
  if (answer.action) action_command(wire, *answer.action);
  if (answer.rejected && learner.rejected_total() != rejected + 1) violated("a refused report was not counted once");
  const bool learned = !answer.rejected && m->mode == Mode::kLearn && learner.updates() == updates + 1;
  if (learner.updates() != updates && !learned) violated("an update was counted for a report not taken in learning");
  table.check(learned);
}

void feed_mission_request(Learner& learner, TableWatch& table, FuzzedDataProvider& in,
                          std::array<AgentCursor, kAgents.size()>& cursors) {
  vbrl_msg_MissionRequest m{};
  int agent = -1;
  fill_agent_id(in, m.agent_id, &agent);
  AgentCursor scratch;
  m.episode = next_episode(in, agent >= 0 ? cursors[agent] : scratch);
  RejectReason why{};
  if (const std::optional<MissionAnswer> mission = learner.on_mission_request(from_wire(m.agent_id), m.episode, &why)) {
    if (!(mission->difficulty >= 0.0 && mission->difficulty <= 1.0)) violated("a mission's difficulty is outside [0, 1]");
    mission_message(m, *mission);
  }
  table.check(false);
}

void run_sequence(const std::string& preset, const std::uint8_t* data, std::size_t size) {
  Learner learner(preset_config(preset));
  TableWatch table(learner);
  const StateLayout& layout = learner.config().states;
  FuzzedDataProvider in(data, size);
  std::array<AgentCursor, kAgents.size()> cursors{};
  for (int i = 0; i < kMaxMessages && in.remaining_bytes() > 0; ++i) {
    if (in.ConsumeIntegralInRange<int>(0, 7) == 0) feed_mission_request(learner, table, in, cursors);
    else feed_report(learner, table, any_report(in, layout, cursors));
  }
}

}  // namespace
}  // namespace vbrl

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const std::string& preset : vbrl::preset_names()) vbrl::run_sequence(preset, data, size);
  return 0;
}
