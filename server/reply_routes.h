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
// A partition has up to two writers, each opened on its first use: the ActionCommand writer
// (vbrl/action) for single reports and the ActionBatch writer (vbrl/action_batch) for batches
// of them; a partition is retired once neither has a reader.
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
  using BatchWriter = dds::Writer<vbrl_msg_ActionBatch>;
  // A retired partition's writers (either may be null), deleted by the caller.
  struct Retired {
    std::unique_ptr<ActionWriter> writer;
    std::unique_ptr<BatchWriter> batch;
  };

  ReplyRoutes(const dds::Participant& participant, AgentOwners& owners, int max_partitions);

  // The writer of `partition` ("" = the default one), opened on first use; nullptr (and *why
  // set) when the name is invalid or a limit is reached, counted.
  const ActionWriter* route(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                            AdmissionRefusal* why);
  // The same for an answer to a StateBatch: the partition's ActionBatch writer.
  const BatchWriter* route_batch(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                                 AdmissionRefusal* why);
  void write_batched(const ActionWriter* writer, const vbrl_msg_ActionCommand& command);
  void write_batched(const BatchWriter* writer, const vbrl_msg_ActionBatch& answers);
  bool flush();  // flushes every writer written since the last flush; false when none was

  // Retires the writers no reader has matched for idle_s (seconds).
  void prune(double idle_s, Clock::time_point now);
  // The retired writers, for the caller to delete once the learner's mutex is released.
  std::vector<Retired> take_retired();

  std::size_t open() const { return routes_.size(); }  // reply partitions with a writer (the default not counted)
  const AdmissionCounts& refused() const { return refused_; }

 private:
  struct Route;
  Route* find_route(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now, AdmissionRefusal* why);
  Route* refuse(AdmissionRefusal refusal, AdmissionRefusal* why);
  Route* open_route(std::string_view partition, Clock::time_point now);
  static bool unread(const Route& route);

  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  struct Route {
    std::string partition;
    std::unique_ptr<ActionWriter> writer;  // null until a single report names the partition
    std::unique_ptr<BatchWriter> batch;    // null until a batch names it
    Clock::time_point last_used;
  };
  const dds::Participant& participant_;
  AgentOwners& owners_;
  std::size_t max_partitions_;
  Route default_route_;  // the default partition's, never retired
  std::unordered_map<std::string, Route, StringHash, std::equal_to<>> routes_;  // reply partition -> writers
  std::vector<Retired> retired_;
  std::vector<dds_entity_t> unflushed_;  // writers written since the last flush
  AdmissionCounts refused_;
};

}  // namespace vbrl
