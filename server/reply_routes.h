// reply_routes.h: where the answers to state reports go. An agent process names a reply
// partition in its reports (StateReport.reply_partition, docs/PROTOCOL.md) so it hears only
// its own robots' actions; each partition gets an action writer of its own, opened on first
// use, and the empty name the default partition's. A partition name must be valid, each
// participant may name only its share (agent_owners.h), and the server holds at most
// max_partitions writers: a report refused a route is counted here and never reaches the
// Learner, since an answer that cannot be delivered must not change the table. Writers no
// reader has matched for a while are retired (their process is gone) and handed to the caller
// to delete outside the learner's mutex: dds_delete waits for listeners in progress, and a
// listener may be waiting for that mutex.
//
// Answers are written batched; flush() sends every writer written to since the last flush
// once, so the answers to one agent process leave in as few packets as fit. Used by the
// answer path under the learner's mutex; not thread-safe.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "server/admission.h"
#include "server/agent_owners.h"
#include "vbrl.h"

namespace vbrl {

class ReplyRoutes {
 public:
  using Clock = std::chrono::steady_clock;
  using ActionWriter = dds::Writer<vbrl_msg_ActionCommand>;

  ReplyRoutes(const dds::Participant& participant, AgentOwners& owners, int max_partitions);

  // The writer of `partition` ("" = the default one), opened on first use; nullptr (and *why
  // set) when the name is invalid or a limit is reached, counted.
  const ActionWriter* route(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                            AdmissionRefusal* why);
  void write_batched(const ActionWriter* writer, const vbrl_msg_ActionCommand& command);
  bool flush();  // flushes every writer written since the last flush; false when none was

  // Retires the writers no reader has matched for idle_s (seconds).
  void prune(double idle_s, Clock::time_point now);
  // The retired writers, for the caller to delete once the learner's mutex is released.
  std::vector<std::unique_ptr<ActionWriter>> take_retired();

  std::size_t open() const { return routes_.size(); }  // reply partitions with a writer (the default not counted)
  const AdmissionCounts& refused() const { return refused_; }

 private:
  const ActionWriter* refuse(AdmissionRefusal refusal, AdmissionRefusal* why);
  const ActionWriter* open_route(std::string_view partition, Clock::time_point now);

  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  struct Route {
    std::unique_ptr<ActionWriter> writer;
    Clock::time_point last_used;
  };
  const dds::Participant& participant_;
  AgentOwners& owners_;
  std::size_t max_partitions_;
  ActionWriter default_writer_;
  std::unordered_map<std::string, Route, StringHash, std::equal_to<>> routes_;  // reply partition -> writer
  std::vector<std::unique_ptr<ActionWriter>> retired_;
  std::vector<const ActionWriter*> unflushed_;  // written since the last flush
  AdmissionCounts refused_;
};

}  // namespace vbrl
