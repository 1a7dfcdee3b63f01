// sim_view.h: what sim_agent shows a dashboard of its robots (docs/PROTOCOL.md "Watching a
// simulated robot"). It reads view requests (vbrl/view_request); for each robot of this process
// that a live request names it records the path of robot and ball, publishes it (vbrl/sim_pose)
// at most every kPosePeriod, and, when a request asks for frames, renders the robot's camera
// image, runs the blob detector on it and publishes it as JPEG (vbrl/sim_frame) at most every
// kFramePeriod. Whatever peers send, the work stays bounded: requests are read at most every
// kRequestPoll, at most topics::kMaxViewClients clients are kept, at most
// topics::kMaxViewClientsPerParticipant of one DDS participant (further ones are counted and
// ignored), a request lapses kRequestLifetime after it came, so at most kMaxViewClients robots
// are watched; each costs at most 5 renders a second, and all of them together at most
// kFramesPerPeriod renders per kFramePeriod (the fleet's thread renders them, between the
// robots' steps). Used by the fleet (sim_fleet.cpp); nothing here touches a robot's learning.
//
// A flood of requests costs Cyclone's receive thread, which also brings the robots' actions,
// before any of this code sees a sample (profiled: 61% of sim_agent's CPU under 22,000 requests
// a second, none of it here), and no budget applied after a sample is read can take that back.
// What does is not matching the flooder: a participant that sends more than
// kRequestsPerParticipantPerPoll requests in one poll (a dashboard repeats each client's request
// about once a second) is flooding, and the request reader is closed for kFloodPause (counted,
// flood_pauses()). With no reader matched, the flooder's writer sends nothing to this process:
// the flood then costs its sender only. The requests of other participants kept at that moment
// are held through the pause, so a dashboard already watching goes on getting its frames; a
// new request waits for the reader to reopen.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/vision/blob_detector.h"
#include "common/camera.h"
#include "common/dds.h"
#include "common/dds_identity.h"
#include "common/topics.h"
#include "common/pose.h"
#include "common/wire_string.h"
#include "robot_agent/sim/camera_renderer.h"

namespace vbrl {

class SimView {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr auto kPosePeriod = std::chrono::milliseconds(100);   // 10 pose samples/s per robot
  static constexpr auto kFramePeriod = std::chrono::milliseconds(200);  // 5 frames/s per robot
  static constexpr int kFramesPerPeriod = 4;  // all robots together: 20 renders/s, about 4 ms of the fleet's thread
  static constexpr auto kRequestLifetime = std::chrono::seconds(3);
  static constexpr auto kRequestPoll = std::chrono::milliseconds(100);
  static constexpr int kRequestsPerParticipantPerPoll = 16;  // 160/s: 40 times a dashboard's 4 clients
  static constexpr auto kFloodPause = std::chrono::seconds(5);
  // A pose is added to the path when the robot or ball moved this far (field units) or the
  // robot turned this much (degrees) since the last one: 64 points then span a field crossing.
  static constexpr double kPathStep = 2.0;
  static constexpr double kPathTurnDeg = 10.0;

  // What a watched robot looks like at the moment of publishing.
  struct RobotView {
    std::uint32_t episode;
    int primitives;        // since the episode began
    RobotPose robot;
    double ball_x, ball_y; // field units
    int state;             // the state the robot last reported
    std::vector<RobotPose> others;  // the field's other robots (a keeper), field frame
  };

  SimView(const dds::Participant& participant, const CameraConfig& camera, std::uint32_t layout_code);

  // Reads the requests that came (at most every kRequestPoll) and drops lapsed ones; true when
  // the set of watched robots may have changed. is_ours(agent_id) says whether a robot is this
  // process's: requests for others' robots are not kept.
  template <typename IsOurs>
  bool poll(Clock::time_point now, IsOurs&& is_ours);
  // The robots watched now, by agent id.
  std::vector<std::string> watched() const;

  // A pose of a watched robot, every primitive: kept when it moved far enough.
  void record(const std::string& agent_id, std::uint32_t episode, const RobotPose& robot, double ball_x, double ball_y);
  // Publishes what is due for a watched robot: its path (kPosePeriod) and its frame (kFramePeriod).
  void publish_due(const std::string& agent_id, const RobotView& view, Clock::time_point now);

  std::uint64_t refused_clients() const { return refused_clients_; }
  std::uint64_t flood_pauses() const { return flood_pauses_; }  // times the reader was closed on a flood
  std::uint64_t frames_sent() const { return frames_sent_; }
  std::uint64_t frames_skipped() const { return frames_skipped_; }  // due, but over kFramesPerPeriod

 private:
  struct Request {
    std::string agent_id;
    bool frames = false;
    Clock::time_point expires;
    dds::ParticipantKey sender{};
  };
  struct Watch {
    std::uint32_t episode = 0;
    std::vector<vbrl_msg_FieldPose> path;  // since the last sample, at most kMaxPath
    std::vector<vbrl_msg_RobotPlace> others;  // the other robots in the last sample, at most MAX_FIELD_ROBOTS
    Clock::time_point next_pose{}, next_frame{};
    std::uint32_t frame_seq = 0;
  };
  static constexpr std::size_t kMaxPath = 64;  // the IDL's bound of SimPose.path

  struct Taken {
    vbrl_msg_ViewRequest request;
    dds::ParticipantKey sender;
  };
  // The requests that came since the last poll, none of a flooding participant's; closes the
  // reader when one floods, and reopens it once the pause is over.
  std::vector<Taken> read_requests(Clock::time_point now);
  void open_reader();
  void pause_for_flood(const dds::ParticipantKey& flooder, Clock::time_point now);
  bool take(const vbrl_msg_ViewRequest& r, const dds::ParticipantKey& sender, Clock::time_point now, bool ours);
  bool over_limit(const dds::ParticipantKey& sender) const;  // a new client of sender's may not be kept
  bool frame_budget(Clock::time_point now);  // takes one of this period's renders; false when none is left
  bool frames_wanted(const std::string& agent_id) const;
  void publish_pose(const std::string& agent_id, Watch& w, const RobotView& view);
  void publish_frame(const std::string& agent_id, Watch& w, const RobotView& view);

  dds::Writer<vbrl_msg_SimPose> pose_writer_;
  dds::Writer<vbrl_msg_SimFrame> frame_writer_;
  const dds::Participant& participant_;
  std::optional<dds::Reader<vbrl_msg_ViewRequest>> request_reader_;  // empty during a flood pause
  std::optional<dds::WriterIdentities> senders_;                     // of request_reader_
  Clock::time_point reopen_at_{};                                    // when the pause ends
  CameraRenderer renderer_;
  BlobDetector detector_;
  CameraConfig camera_;
  std::uint32_t layout_code_;
  std::map<std::string, Request> requests_;  // by client id, at most kMaxViewClients
  std::map<std::string, Watch> watches_;     // by agent id, the robots requests name
  Clock::time_point next_poll_{};
  Clock::time_point period_end_{};
  int frames_in_period_ = 0;
  std::uint64_t refused_clients_ = 0, frames_sent_ = 0, frames_skipped_ = 0, flood_pauses_ = 0;
  std::vector<unsigned char> jpeg_;
};

template <typename IsOurs>
bool SimView::poll(Clock::time_point now, IsOurs&& is_ours) {
  if (now < next_poll_) return false;
  next_poll_ = now + kRequestPoll;
  bool changed = false;
  for (const Taken& t : read_requests(now)) changed |= take(t.request, t.sender, now, is_ours(from_wire(t.request.agent_id)));
  for (auto it = requests_.begin(); it != requests_.end();) {
    if (it->second.expires > now) {
      ++it;
      continue;
    }
    it = requests_.erase(it);
    changed = true;
  }
  if (!changed) return false;
  std::map<std::string, Watch> kept;
  for (const auto& [client, request] : requests_) {
    auto found = watches_.find(request.agent_id);
    kept[request.agent_id] = found == watches_.end() ? Watch{} : std::move(found->second);
  }
  watches_ = std::move(kept);
  return true;
}

}  // namespace vbrl
