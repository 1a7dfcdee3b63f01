// control_replies.h: the control reply writers, one per reply partition a request names
// (ControlRequest.reply_partition, docs/PROTOCOL.md), so a reply reaches only the client that
// asked (and the readers of that partition), not every control client on the domain. The
// empty name is the default partition, for clients that name none. A writer is opened on first
// use and kept (a writer created per reply would lose it: the client learns of a new writer
// only by discovery); at most max_writers are open, the least recently used is closed first.
// A closed writer is handed over (take_retired) to be deleted on another thread: deleting a
// reliable writer may linger until its readers acknowledge, and the listener that closes it
// must not wait. writer() is for the control listener's thread only; take_retired() for any.
#pragma once

#include <chrono>
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/dds.h"
#include "vbrl.h"

namespace vbrl {

class ControlReplies {
 public:
  using ReplyWriter = dds::Writer<vbrl_msg_ControlReply>;
  static constexpr std::size_t kMaxWriters = 64;
  ControlReplies(const dds::Participant& participant, std::size_t max_writers = kMaxWriters);

  // The writer of `partition`; throws std::invalid_argument for a name with wildcards.
  const ReplyWriter& writer(const std::string& partition);
  std::size_t open() const { return by_partition_.size(); }  // not counting the default one
  std::vector<std::unique_ptr<ReplyWriter>> take_retired();

 private:
  const dds::Participant& participant_;
  std::size_t max_writers_;
  ReplyWriter default_writer_;
  std::list<std::string> recent_;  // partitions, most recently used first
  struct Open {
    std::unique_ptr<ReplyWriter> writer;
    std::list<std::string>::iterator position;
  };
  std::unordered_map<std::string, Open> by_partition_;
  std::mutex retired_mutex_;
  std::vector<std::unique_ptr<ReplyWriter>> retired_;  // guarded by retired_mutex_
};

}  // namespace vbrl
