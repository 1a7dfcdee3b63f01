// referee_listener.h: real_agent's ear for the referee (topic vbrl/referee, referee_call.h).
// It takes the calls for one robot and hands them on in order, from one referee writer: the
// first whose call it hears (or the first under the id --referee-id names), bound by its DDS
// writer and that writer's participant, so a second program calling under another name, or
// under the same name from another writer, is counted and ignored. When the bound writer is
// gone (the program quit or its lease ran out) the listener is rebound only when the operator
// named the referee: the next writer calling under that id takes its place (the referee
// restarted). An unnamed referee that leaves is not replaced: no call is followed after it,
// and the log says to name one. Every sample is taken on arrival, by the reader's listener,
// and only the bound writer's calls enter a queue of their own (at most kMaxPending, older
// ones dropped first), so a flood under other ids cannot push them out. Calls that fail the
// checks of referee_call.h, repeats (a seq not above the last) and calls for other robots
// are counted and dropped. Thread-safe: the listener runs on a DDS thread.
#pragma once

#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "common/dds.h"
#include "common/dds_identity.h"
#include "common/topics.h"
#include "robot_agent/referee/referee_call.h"

namespace vbrl {

struct RefereeListenerConfig {
  std::string robot;       // the robot name the referee calls (RefereeCall.robot)
  std::string referee_id;  // only this referee, and it may come back; empty: the first heard, once
};

class RefereeListener {
 public:
  static constexpr std::size_t kMaxPending = 16;

  RefereeListener(const dds::Participant& p, RefereeListenerConfig config);

  // The oldest call not yet handed on, nullopt when none waits.
  std::optional<RefereeSignal> next();
  void clear();  // drops every call waiting (a new run starts from now)

  struct Counts {
    std::uint64_t taken = 0;        // calls handed on
    std::uint64_t bad = 0;          // failed referee_call_problem
    std::uint64_t foreign = 0;      // from a referee other than the bound one
    std::uint64_t repeated = 0;     // seq not above the bound referee's last
    std::uint64_t other_robot = 0;  // for another robot's field
    std::uint64_t overflowed = 0;   // dropped because kMaxPending were waiting
    std::uint64_t rebound = 0;      // times the named referee came back under a new writer
  };
  Counts counts() const;
  std::string referee() const;  // the bound referee, empty: none yet

 private:
  void take();  // under mutex_
  void on_call(const vbrl_msg_RefereeCall& c, const dds_sample_info_t& info);
  bool from_bound(const vbrl_msg_RefereeCall& c, dds_instance_handle_t writer);
  void count_foreign(const vbrl_msg_RefereeCall& c);

  RefereeListenerConfig config_;
  mutable std::mutex mutex_;  // the reader's listener and the agent's calls
  std::optional<dds::WriterIdentities> senders_;  // set once the reader exists
  std::optional<dds_instance_handle_t> bound_writer_;
  std::optional<dds::ParticipantKey> bound_participant_;
  bool bound_left_ = false;  // the bound writer is gone (an unnamed referee is not replaced)
  std::string bound_id_;
  std::uint32_t last_seq_ = 0;
  std::deque<RefereeSignal> pending_;
  Counts counts_;
  dds::Reader<vbrl_msg_RefereeCall> reader_;  // last: its listener uses the members above
};

}  // namespace vbrl
