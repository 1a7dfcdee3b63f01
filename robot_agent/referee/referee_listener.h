// referee_listener.h: real_agent's ear for the referee (topic vbrl/referee, referee_call.h).
// It takes the calls for one robot and hands them on in order, from one referee at a time:
// the first whose call it hears (or the one --referee-id names), bound by its DDS writer, so
// a second program calling under another name, or under the same name from another writer,
// is counted and ignored. When the bound referee's writer is gone (the program quit or its
// lease ran out) the next referee heard takes its place. Calls that fail the checks of
// referee_call.h, repeats (a seq not above the last) and calls for other robots are counted
// and dropped; at most kMaxPending calls wait, older ones are dropped first.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "common/dds.h"
#include "common/topics.h"
#include "robot_agent/referee/referee_call.h"

namespace vbrl {

struct RefereeListenerConfig {
  std::string robot;       // the robot name the referee calls (RefereeCall.robot)
  std::string referee_id;  // only this referee; empty: the first heard
};

class RefereeListener {
 public:
  static constexpr std::size_t kMaxPending = 16;

  RefereeListener(const dds::Participant& p, RefereeListenerConfig config);

  // The oldest call not yet handed on (taking what arrived first), nullopt when none waits.
  std::optional<RefereeSignal> next();
  void clear();  // drops every call waiting (a new run starts from now)

  struct Counts {
    std::uint64_t taken = 0;        // calls handed on
    std::uint64_t bad = 0;          // failed referee_call_problem
    std::uint64_t foreign = 0;      // from a referee other than the bound one
    std::uint64_t repeated = 0;     // seq not above the bound referee's last
    std::uint64_t other_robot = 0;  // for another robot's field
    std::uint64_t overflowed = 0;   // dropped because kMaxPending were waiting
  };
  const Counts& counts() const { return counts_; }
  const std::string& referee() const { return bound_id_; }  // the bound referee, empty: none yet

 private:
  void take();
  void on_call(const vbrl_msg_RefereeCall& c, const dds_sample_info_t& info);
  bool from_bound(const vbrl_msg_RefereeCall& c, dds_instance_handle_t writer);

  RefereeListenerConfig config_;
  dds::Reader<vbrl_msg_RefereeCall> reader_;
  std::optional<dds_instance_handle_t> bound_writer_;
  std::string bound_id_;
  std::uint32_t last_seq_ = 0;
  std::deque<RefereeSignal> pending_;
  Counts counts_;
};

}  // namespace vbrl
