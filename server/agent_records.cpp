// agent_records.cpp: creation, lookup, episode resets and release of agent records
// (agent_records.h).
#include "server/agent_records.h"

namespace vbrl {

AgentRecords::Lookup AgentRecords::find_or_create(const std::string& id) {
  auto [it, created] = records_.try_emplace(id);
  return {it->second, created};
}

const AgentRecord* AgentRecords::find(const std::string& id) const {
  const auto it = records_.find(id);
  return it == records_.end() ? nullptr : &it->second;
}

std::size_t AgentRecords::count(BodyKind body) const {
  std::size_t n = 0;
  for (const auto& [id, rec] : records_) n += rec.body == body;
  return n;
}

void AgentRecords::release(const std::string& id, std::uint32_t ended) {
  const auto it = records_.find(id);
  if (it == records_.end()) return;
  AgentRecord& rec = it->second;
  if (rec.mission && rec.mission->episode > ended) {
    const MissionGrant next = *rec.mission;
    rec = AgentRecord();
    rec.mission = next;
    return;
  }
  records_.erase(it);
}

void open_episode(AgentRecord& rec, std::uint32_t episode, bool eval) {
  rec.episode = episode;
  rec.seq = 0;
  rec.eval = eval;
  rec.in_episode = true;
  rec.actions = rec.primitives = 0;
  rec.trace.clear();  // credit never crosses from one episode into the next
  rec.answered.clear();
  rec.last_state.reset();
  rec.last_action.reset();
  const bool has_mission = !eval && rec.mission && rec.mission->episode == episode;
  rec.episode_stage = has_mission ? rec.mission->stage : -1;
  rec.episode_difficulty = has_mission ? rec.mission->difficulty : -1.0;
}

void adopt_episode(AgentRecord& rec, std::uint32_t episode, std::uint32_t seq, bool eval) {
  rec.episode = episode;
  rec.seq = seq;
  rec.eval = eval;
  rec.in_episode = true;
  rec.episode_stage = -1;
  rec.trace.clear();  // nothing of an earlier episode carries over
  rec.answered.clear();
}

void note_answer(AgentRecord& rec, int state, int action) {
  rec.prev_state = rec.last_state;
  rec.prev_action = rec.last_action;
  rec.last_state = state;
  rec.last_action = action;
  ++rec.actions;
}

int AgentRecords::erase(const std::string& id) {
  const auto it = records_.find(id);
  if (it == records_.end()) return 0;
  const int in_flight = it->second.in_episode ? 1 : 0;
  records_.erase(it);
  return in_flight;
}

}  // namespace vbrl
