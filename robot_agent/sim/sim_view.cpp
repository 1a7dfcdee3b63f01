// sim_view.cpp: view requests in; poses, paths and camera frames of the watched robots out.
#include "robot_agent/sim/sim_view.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"

namespace vbrl {
namespace {

vbrl_msg_BlobOutline outline(const BlobFeatures& b) {
  return {b.visible,
          float(b.area_px2),
          float(b.centroid_x_px),
          float(b.centroid_y_px),
          float(b.min_x_px),
          float(b.max_x_px),
          float(b.left_height_px),
          float(b.right_height_px)};
}

bool far_enough(const vbrl_msg_FieldPose& a, const vbrl_msg_FieldPose& b) {
  const double turn = std::abs(std::remainder(a.robot_heading_deg - b.robot_heading_deg, 360.0));
  return std::hypot(a.robot_x - b.robot_x, a.robot_y - b.robot_y) >= SimView::kPathStep ||
         std::hypot(a.ball_x - b.ball_x, a.ball_y - b.ball_y) >= SimView::kPathStep || turn >= SimView::kPathTurnDeg;
}

// The frames a dashboard sees are the robot's own: with the field's lines for a layout that reads them.
bool draws_lines(std::uint32_t layout_code) {
  const std::optional<StateLayout> layout = StateLayout::from_code(layout_code);
  return layout && layout->lines;
}

}  // namespace

SimView::SimView(const dds::Participant& participant, const CameraConfig& camera, std::uint32_t layout_code)
    : pose_writer_(participant, topics::kSimPose, topics::sim_pose_qos()),
      frame_writer_(participant, topics::kSimFrame, topics::sim_frame_qos()),
      participant_(participant),
      renderer_(camera, draws_lines(layout_code)),
      camera_(camera),
      layout_code_(layout_code) {
  open_reader();
}

void SimView::open_reader() {
  request_reader_.emplace(participant_, topics::kViewRequest, topics::view_request_reader_qos());
  senders_.emplace(request_reader_->get());
}

std::vector<SimView::Taken> SimView::read_requests(Clock::time_point now) {
  if (!request_reader_) {
    if (now < reopen_at_) return {};
    open_reader();
  }
  std::vector<Taken> taken;
  std::map<dds::ParticipantKey, int> sent;  // this poll's requests, by participant
  request_reader_->take_each_with_info([&](const vbrl_msg_ViewRequest* r, const vbrl_msg_ViewRequest&, const dds_sample_info_t& info) {
    const std::optional<dds::ParticipantKey> sender = r ? senders_->participant(info.publication_handle) : std::nullopt;
    if (!sender) return;
    ++sent[*sender];
    taken.push_back({*r, *sender});
  });
  senders_->trim(4 * std::size_t(topics::kMaxViewClients));
  for (const auto& [sender, n] : sent) {
    if (n <= kRequestsPerParticipantPerPoll) continue;
    pause_for_flood(sender, now);
    std::erase_if(taken, [&](const Taken& t) { return t.sender == sender; });
  }
  return taken;
}

// The flooder's requests go; the others' are held through the pause. The reader is deleted on
// this thread, which is the only one that reads it (it has no listener).
void SimView::pause_for_flood(const dds::ParticipantKey& flooder, Clock::time_point now) {
  ++flood_pauses_;
  if ((flood_pauses_ & (flood_pauses_ - 1)) == 0) {
    spdlog::warn("view requests: participant {} sent more than {} in {} ms; not reading view requests for {} s ({} pause(s) so far)",
                 dds::to_string(flooder), kRequestsPerParticipantPerPoll, kRequestPoll.count(), kFloodPause.count(), flood_pauses_);
  }
  senders_.reset();
  request_reader_.reset();
  reopen_at_ = now + kFloodPause;
  std::erase_if(requests_, [&](const auto& entry) { return entry.second.sender == flooder; });
  for (auto& [client, request] : requests_) request.expires = std::max(request.expires, reopen_at_ + kRequestLifetime);
}

// A request for one of our robots is kept (replacing the client's last); one for another
// process's robot, or for none, ends the client's request here.
bool SimView::take(const vbrl_msg_ViewRequest& r, const dds::ParticipantKey& sender, Clock::time_point now, bool ours) {
  const std::string client = from_wire(r.client_id);
  const std::string agent = from_wire(r.agent_id);
  const auto it = requests_.find(client);
  if (!ours || agent.empty()) {
    if (it == requests_.end()) return false;
    requests_.erase(it);
    return true;
  }
  if (it != requests_.end() && it->second.sender != sender) return false;  // another participant's client id
  if (it == requests_.end() && over_limit(sender)) {
    if ((refused_clients_++ & 1023) == 0) {
      spdlog::warn("view request of '{}' refused: {} clients already watch (at most {}, {} per participant)", client,
                   requests_.size(), topics::kMaxViewClients, topics::kMaxViewClientsPerParticipant);
    }
    return false;
  }
  Request& kept = requests_[client];
  const bool changed = kept.agent_id != agent || kept.frames != r.frames;
  kept = {agent, bool(r.frames), now + kRequestLifetime, sender};
  return changed || it == requests_.end();
}

bool SimView::over_limit(const dds::ParticipantKey& sender) const {
  if (requests_.size() >= std::size_t(topics::kMaxViewClients)) return true;
  const auto own = std::count_if(requests_.begin(), requests_.end(), [&](const auto& entry) { return entry.second.sender == sender; });
  return own >= topics::kMaxViewClientsPerParticipant;
}

bool SimView::frame_budget(Clock::time_point now) {
  if (now >= period_end_) {
    period_end_ = now + kFramePeriod;
    frames_in_period_ = 0;
  }
  if (frames_in_period_ >= kFramesPerPeriod) {
    ++frames_skipped_;
    return false;
  }
  ++frames_in_period_;
  return true;
}

std::vector<std::string> SimView::watched() const {
  std::vector<std::string> ids;
  for (const auto& [id, watch] : watches_) ids.push_back(id);
  return ids;
}

bool SimView::frames_wanted(const std::string& agent_id) const {
  for (const auto& [client, request] : requests_) {
    if (request.agent_id == agent_id && request.frames) return true;
  }
  return false;
}

void SimView::record(const std::string& agent_id, std::uint32_t episode, const RobotPose& robot, double ball_x, double ball_y) {
  const auto it = watches_.find(agent_id);
  if (it == watches_.end()) return;
  Watch& w = it->second;
  if (w.episode != episode) {
    w.episode = episode;
    w.path.clear();
  }
  const vbrl_msg_FieldPose pose{robot.x, robot.y, robot.heading_deg, ball_x, ball_y};
  if (!w.path.empty() && !far_enough(w.path.back(), pose)) return;
  if (w.path.size() == kMaxPath) w.path.pop_back();  // the first 63 and the newest
  w.path.push_back(pose);
}

void SimView::publish_due(const std::string& agent_id, const RobotView& view, Clock::time_point now) {
  const auto it = watches_.find(agent_id);
  if (it == watches_.end()) return;
  Watch& w = it->second;
  if (now >= w.next_pose) {
    w.next_pose = now + kPosePeriod;
    publish_pose(agent_id, w, view);
  }
  if (now >= w.next_frame && frames_wanted(agent_id) && frame_budget(now)) {
    w.next_frame = now + kFramePeriod;
    publish_frame(agent_id, w, view);
  }
}

// The path since the last sample, ending in the pose now.
void SimView::publish_pose(const std::string& agent_id, Watch& w, const RobotView& view) {
  if (w.episode != view.episode) {
    w.episode = view.episode;
    w.path.clear();
  }
  const vbrl_msg_FieldPose now{view.robot.x, view.robot.y, view.robot.heading_deg, view.ball_x, view.ball_y};
  if (w.path.size() == kMaxPath) w.path.pop_back();
  w.path.push_back(now);
  vbrl_msg_SimPose m{};
  to_wire(m.agent_id, agent_id);
  m.episode = view.episode;
  m.primitives = std::uint32_t(view.primitives);
  m.path._buffer = w.path.data();
  m.path._length = m.path._maximum = std::uint32_t(w.path.size());
  m.path._release = false;
  w.others.clear();
  for (const RobotPose& r : view.others) {
    if (w.others.size() == std::size_t(vbrl_msg_MAX_FIELD_ROBOTS)) break;
    w.others.push_back({r.x, r.y, r.heading_deg});
  }
  m.others._buffer = w.others.data();
  m.others._length = m.others._maximum = std::uint32_t(w.others.size());
  m.others._release = false;
  pose_writer_.write(m);
  w.path.clear();
  w.path.push_back(now);  // the next segment starts where this one ended
}

// Rendered and segmented as sim_agent --vision render would see it (without noise), JPEG.
void SimView::publish_frame(const std::string& agent_id, Watch& w, const RobotView& view) {
  const cv::Mat& image = renderer_.render(view.robot, view.ball_x, view.ball_y, view.others);
  const ImageFeatures seen = detector_.detect(image);
  if (!cv::imencode(".jpg", image, jpeg_, {cv::IMWRITE_JPEG_QUALITY, 80}) || jpeg_.size() > vbrl_msg_SIM_FRAME_MAX_JPEG) {
    spdlog::warn("frame of '{}' not sent: JPEG encoding failed or exceeds {} bytes", agent_id, vbrl_msg_SIM_FRAME_MAX_JPEG);
    return;
  }
  vbrl_msg_SimFrame m{};
  to_wire(m.agent_id, agent_id);
  m.episode = view.episode;
  m.frame_seq = ++w.frame_seq;
  m.state = view.state;
  m.state_layout = layout_code_;
  m.width_px = std::uint16_t(camera_.image_width_px);
  m.height_px = std::uint16_t(camera_.image_height_px);
  m.ball = outline(seen.ball);
  m.goal = outline(seen.goal);
  m.jpeg._buffer = jpeg_.data();
  m.jpeg._length = m.jpeg._maximum = std::uint32_t(jpeg_.size());
  m.jpeg._release = false;
  frame_writer_.write(m);
  ++frames_sent_;
}

}  // namespace vbrl
