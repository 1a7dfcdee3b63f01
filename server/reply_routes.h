// reply_routes.h: where the answers to agents go. An agent process names a reply partition in
// its reports, batches and mission requests (StateReport.reply_partition, StateBatch's entries,
// MissionRequest.reply_partition, docs/PROTOCOL.md) so it hears only its own robots' actions
// and missions. A partition has three writers, opened with it: the ActionCommand writer
// (vbrl/action) for single reports, the ActionBatch writer (vbrl/action_batch) for batches of
// them, and the Mission writer (vbrl/mission); the empty name is the default partition's. A partition name must be valid, each participant may name
// only its share (agent_owners.h), the server holds at most max_partitions partitions, and a
// partition's writer must not reach only other participants' readers (matched_readers.h: on a
// secured domain, the partition must be the sender identity's): a message refused a route is
// counted here and never reaches the Learner, since an answer that cannot be delivered, or would
// go to another's readers, must not change the table. Partitions none of whose writers a reader
// has matched for a while are retired (their process is gone) and their writers handed to the
// caller to delete outside the learner's mutex: dds_delete waits for listeners in progress, and
// a listener may be waiting for that mutex.
//
// Answers are written batched; flush() sends every writer written to since the last flush
// once, so the answers to one agent process leave in as few packets as fit. Used by the
// answer path and the mission service under the learner's mutex; not thread-safe.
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
#include "common/string_map.h"
#include "server/admission.h"
#include "server/agent_owners.h"
#include "server/matched_readers.h"
#include "vbrl.h"

namespace vbrl {

class ReplyRoutes {
 public:
  using Clock = std::chrono::steady_clock;
  using ActionWriter = dds::Writer<vbrl_msg_ActionCommand>;
  using BatchWriter = dds::Writer<vbrl_msg_ActionBatch>;
  using MissionWriter = dds::Writer<vbrl_msg_Mission>;
  // A retired partition's writers (any may be null), deleted by the caller.
  struct Retired {
    std::unique_ptr<ActionWriter> actions;
    std::unique_ptr<BatchWriter> batches;
    std::unique_ptr<MissionWriter> missions;
  };

  ReplyRoutes(const dds::Participant& participant, AgentOwners& owners, int max_partitions);

  // The action writer of `partition` ("" = the default one), opened on first use; nullptr (and
  // *why set) when the name is invalid, a limit is reached or the partition is not the
  // sender's, counted.
  const ActionWriter* route(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                            AdmissionRefusal* why);
  // The same for an answer to a StateBatch: the partition's ActionBatch writer.
  const BatchWriter* route_batch(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                                 AdmissionRefusal* why);
  // The same for the mission writer of `partition`.
  const MissionWriter* mission_route(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now,
                                     AdmissionRefusal* why);
  void write_batched(const ActionWriter* writer, const vbrl_msg_ActionCommand& command);
  void write_batched(const BatchWriter* writer, const vbrl_msg_ActionBatch& answers);
  bool flush();  // flushes every writer written since the last flush; false when none was

  // Retires the partitions whose writers no reader has matched for idle_s (seconds).
  void prune(double idle_s, Clock::time_point now);
  // The retired writers, for the caller to delete once the learner's mutex is released.
  std::vector<Retired> take_retired();

  std::size_t open() const { return routes_.size(); }  // reply partitions with a writer (the default not counted)
  const AdmissionCounts& refused() const { return refused_; }

 private:
  // One writer of a partition and whose readers it reaches (the default partition's batch
  // writer: null until first used).
  template <typename Writer>
  struct Outlet {
    std::unique_ptr<Writer> writer;
    std::unique_ptr<MatchedReaders> readers;
    bool matched() const { return writer && writer->matched() > 0; }
  };
  struct Route {  // the writers of one reply partition
    std::string partition;
    Outlet<ActionWriter> actions;
    Outlet<BatchWriter> batches;
    Outlet<MissionWriter> missions;
    Clock::time_point last_used;
    bool matched() const { return actions.matched() || batches.matched() || missions.matched(); }
  };
  // The route of a partition ("" the default's), opened on first use; nullptr (counted, *why
  // set) when refused.
  Route* find_or_open(std::string_view partition, const dds::ParticipantKey& sender, Clock::time_point now, AdmissionRefusal* why);
  Route* open_route(std::string_view partition, Clock::time_point now);
  template <typename Writer>
  void open_outlet(const Route& route, Outlet<Writer>& outlet, const char* topic, const dds::Qos& qos);
  // The outlet's writer on `topic`, opened on first use, if it may carry the sender's answers
  // (the default partition's always may: no identity may read there on a secured domain).
  template <typename Writer>
  const Writer* reach(Route& route, Outlet<Writer>& outlet, const char* topic, const dds::Qos& qos, const dds::ParticipantKey& sender,
                      AdmissionRefusal* why);
  // Whether `readers` (of a writer of `partition`) admit the sender; counts and logs a refusal.
  bool reaches_sender(MatchedReaders& readers, std::string_view partition, const dds::ParticipantKey& sender, AdmissionRefusal* why);
  std::nullptr_t refuse(AdmissionRefusal refusal, AdmissionRefusal* why);

  const dds::Participant& participant_;
  AgentOwners& owners_;
  std::size_t max_partitions_;
  Route default_route_;  // the default partition's, never retired
  StringMap<Route> routes_;  // reply partition -> writers
  std::vector<Retired> retired_;
  std::vector<dds_entity_t> unflushed_;  // writers written since the last flush
  AdmissionCounts refused_;
};

}  // namespace vbrl
