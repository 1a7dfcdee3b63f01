// dds_feeds.h: the dashboard's DDS readers and its one writer of its own topics. It reads what
// the server and the agents publish anyway (vbrl/status, vbrl/state and the entries of
// vbrl/state_batch, vbrl/action and vbrl/action_batch in the reply partitions the reports
// name: action_feeds.h) and what sim_agent publishes for a watched robot
// (vbrl/sim_pose, vbrl/sim_frame), into the live model (live_model.h), on Cyclone's listener
// threads; and it names the robot it watches (vbrl/view_request). Status and actions are taken
// only from the attached server (server_attachment.h), a robot's reports, pose and frames only
// from the participant that owns its id (live_model.h); the rest is refused and counted
// (refusals.h). It writes nothing a server or agent learns from.
#pragma once

#include <string>

#include "common/dds.h"
#include "dashboard/action_feeds.h"
#include "dashboard/live_model.h"
#include "dashboard/refusals.h"
#include "dashboard/sender_lookup.h"
#include "dashboard/server_attachment.h"

namespace vbrl::dashboard {

class DdsFeeds {
 public:
  DdsFeeds(const dds::Participant& participant, LiveModel& model, std::string client_id, ServerAttachment& attachment,
           Refusals& refusals);

  // Asks the simulated robots' processes for agent_id's pose and frames; repeated every second
  // by the caller while it watches (a request lapses after 3 s). Empty: watch nothing.
  void request_view(const std::string& agent_id);
  // Follows the reply partitions the reports named lately (ActionFeeds::refresh); called by
  // the caller's periodic thread, never by a listener.
  void refresh_actions(ActionFeeds::Clock::time_point now) { actions_.refresh(now); }

 private:
  void take_status();
  void take_reports();
  void take_batches();  // each entry as a report; a batch's end leaves its robots to be forgotten
  void take_report(const vbrl_msg_StateReport& r, const dds::ParticipantKey& writer, ActionFeeds::Clock::time_point now);
  void take_poses();
  void take_frames();
  static void count_foreign(LiveModel::Taken taken, std::atomic<std::uint64_t>& counter);

  LiveModel& model_;
  std::string client_id_;
  ServerAttachment& attachment_;
  Refusals& refusals_;
  SenderLookup status_senders_, state_senders_, batch_senders_, pose_senders_, frame_senders_;
  dds::Writer<vbrl_msg_ViewRequest> view_writer_;
  ActionFeeds actions_;  // before state_reader_, whose listener notes partitions in it
  dds::Reader<vbrl_msg_ServerStatus> status_reader_;
  dds::Reader<vbrl_msg_StateReport> state_reader_;
  dds::Reader<vbrl_msg_StateBatch> batch_reader_;
  dds::Reader<vbrl_msg_SimPose> pose_reader_;
  dds::Reader<vbrl_msg_SimFrame> frame_reader_;
};

}  // namespace vbrl::dashboard
