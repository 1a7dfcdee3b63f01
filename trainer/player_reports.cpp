// player_reports.cpp: numbering, the report rule and the answers of an in-process player.
#include "trainer/player_reports.h"

#include <stdexcept>

namespace vbrl {

PlayerReports::PlayerReports(Learner& learner, std::string agent_id, int repeat_cap)
    : learner_(learner), agent_id_(std::move(agent_id)), repeat_cap_(repeat_cap) {}

void PlayerReports::begin(std::uint32_t episode, Mode mode) {
  episode_ = episode;
  mode_ = mode;
  seq_ = 0;
  open_ = false;
  action_ = -1;
  if (mode_ == Mode::kLearn && !learner_.on_mission_request(agent_id_, episode, nullptr)) {
    throw std::runtime_error("the learner refused " + agent_id_ + "'s mission for episode " + std::to_string(episode));
  }
}

void PlayerReports::open(int state) {
  held_ = 0;
  send(message(state));
  open_ = true;
}

void PlayerReports::look(int state) {
  if (state == state_ && held_ < repeat_cap_) return;
  ++seq_;
  StateMsg m = message(state);
  m.capped = state == state_;
  send(m);
}

void PlayerReports::finish(int state, double reward, bool terminated, bool truncated) {
  if (!open_) throw std::logic_error("PlayerReports::finish: " + agent_id_ + " has no episode open");
  ++seq_;
  StateMsg m = message(state);
  m.reward = reward;
  m.terminated = terminated;
  m.truncated = truncated;
  send(m);
  open_ = false;
}

StateMsg PlayerReports::message(int state) const {
  StateMsg m;
  m.agent_id = agent_id_;
  m.episode = episode_;
  m.seq = seq_;
  m.state = state;
  m.primitives = std::uint32_t(held_);
  m.mode = mode_;
  m.layout = learner_.config().states.code();
  return m;
}

void PlayerReports::send(const StateMsg& m) {
  const Answer a = learner_.on_state(m);
  if (m.terminated || m.truncated) return;
  if (!a.action) {
    throw std::runtime_error("the learner left " + agent_id_ + "'s report " + std::to_string(m.seq) + " of episode " +
                             std::to_string(m.episode) + " unanswered");
  }
  action_ = *a.action;
  state_ = int(m.state);
  held_ = 0;
}

}  // namespace vbrl
