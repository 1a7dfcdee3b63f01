// action_feeds.h: the dashboard's readers of vbrl/action and vbrl/action_batch, one pair per
// reply partition that state reports or batches named lately (StateReport.reply_partition,
// StateBatch.reply_partition), so each agent's last action can be shown.
// Not one reader in partition "*": that would match every reply-partition writer of the server
// for as long as the dashboard runs, and the server retires a partition's writer only once no
// reader matches it (docs/PROTOCOL.md "Reply partitions"). A partition's reader is closed when
// no report named it for kLapse, or when kMaxPartitions newer ones were named, so a dashboard
// holds no server writer of a process that is gone. The readers have no listener: refresh takes
// their samples, once a tick, and only the attached server's (server_attachment.h); others are
// refused and counted (refusals.h). Used by DdsFeeds (dds_feeds.h).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>

#include "common/dds.h"
#include "dashboard/live_model.h"
#include "dashboard/refusals.h"
#include "dashboard/sender_lookup.h"
#include "dashboard/server_attachment.h"

namespace vbrl::dashboard {

class ActionFeeds {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxPartitions = 64;   // readers open at once, the most recently named
  static constexpr std::chrono::seconds kLapse{3};     // a partition no report named for this long is closed
  static constexpr std::size_t kMaxNoted = 4 * kMaxPartitions;  // names kept between two refreshes

  ActionFeeds(const dds::Participant& participant, LiveModel& model, const ServerAttachment& attachment, Refusals& refusals);

  // A report named `partition` ("" = the default one) at `now`. Called from a listener thread;
  // only remembers the name (a reader is opened by refresh). Names past kMaxNoted are dropped
  // until refresh forgets lapsed ones, so a flood of made-up names costs bounded memory.
  void note(std::string_view partition, Clock::time_point now);

  // Opens a reader for each partition named within kLapse (at most the kMaxPartitions most
  // recently named), closes the rest, and takes the actions the open ones have. Called
  // periodically from one thread that is not a DDS listener.
  void refresh(Clock::time_point now);

 private:
  struct PartitionReader {
    PartitionReader(const dds::Participant& participant, const std::string& partition);
    dds::Reader<vbrl_msg_ActionCommand> reader;
    dds::Reader<vbrl_msg_ActionBatch> batch_reader;
    SenderLookup senders, batch_senders;
  };
  void take_actions();
  bool from_server(SenderLookup& senders, dds_entity_t reader, const dds_sample_info_t& info);
  void close_unwanted(const std::unordered_map<std::string, Clock::time_point>& wanted);
  void open_wanted(const std::unordered_map<std::string, Clock::time_point>& wanted);

  const dds::Participant& participant_;
  LiveModel& model_;
  const ServerAttachment& attachment_;
  Refusals& refusals_;
  mutable std::mutex mutex_;  // guards noted_ and dropped_
  std::unordered_map<std::string, Clock::time_point> noted_;  // partition -> last report naming it
  std::uint64_t dropped_ = 0;  // names not noted because kMaxNoted were already
  std::uint64_t dropped_warned_ = 0;  // dropped_ when refresh last warned of it
  std::unordered_map<std::string, std::unique_ptr<PartitionReader>> readers_;  // refresh's thread only
};

}  // namespace vbrl::dashboard
