// agent_records.h: the server's per-agent records (agent_record.h), by agent id: created by an
// agent's first message, looked up on every report, reset when an episode opens and dropped
// when it ends, so the server's memory stays flat however many agents come and go. Owned by
// the Learner.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "server/agent_record.h"

namespace vbrl {

class AgentRecords {
 public:
  // The agent's record, created empty when it has none (created: true).
  struct Lookup {
    AgentRecord& record;
    bool created;
  };
  Lookup find_or_create(const std::string& id);
  const AgentRecord* find(const std::string& id) const;  // nullptr: none
  void replace(const std::string& id, const AgentRecord& record) { records_[id] = record; }
  // The record has served episode `ended`: dropped, unless it holds a mission already granted
  // for a later episode (mission requests and reports are read independently, so the next
  // mission can arrive first); then only that mission is kept.
  void release(const std::string& id, std::uint32_t ended);
  std::size_t size() const { return records_.size(); }
  std::size_t count(BodyKind body) const;  // records of agents driving that kind of robot
  // Drops the record; returns 1 when it had an episode in flight, else 0.
  int erase(const std::string& id);

 private:
  std::unordered_map<std::string, AgentRecord> records_;
};

// Opens `episode` in `rec` (seq 0, in `eval` or learning mode): no step in flight, no trace
// and no answer counts carry over from an earlier episode; the mission's stage and difficulty
// are credited to the episode when the mission was granted for it (learning only).
void open_episode(AgentRecord& rec, std::uint32_t episode, bool eval);
// Takes up an episode the server has no record of at report `seq` (the server restarted, or
// the report is from an episode already finished): no step in flight to update, no stage.
void adopt_episode(AgentRecord& rec, std::uint32_t episode, std::uint32_t seq, bool eval);
// Notes that `action` was answered in `state`: it becomes the step in flight.
void note_answer(AgentRecord& rec, int state, int action);

}  // namespace vbrl
