// player_reports.h: the protocol's side of a robot played in process primitive by primitive
// against a Learner (the learning keeper of keeper_learning.h, the teammate of team_play.h):
// its episode and report numbering, the action in hand and how long it has been held, and the
// rule of section 4.1b for when to report: the state changed, or repeat_cap primitives passed
// (a capped action is the transition s -> s). Its reports are the StateMsg qserver would decode
// from such an agent's StateReport, sent straight to the Learner.
#pragma once

#include <cstdint>
#include <string>

#include "server/learner.h"

namespace vbrl {

class PlayerReports {
 public:
  PlayerReports(Learner& learner, std::string agent_id, int repeat_cap);

  // The next report opens episode `episode` (from 1) in `mode`; in learning the Learner is
  // asked for the episode's mission first (it counts the episode for exploration).
  void begin(std::uint32_t episode, Mode mode);
  bool is_open() const { return open_; }
  // The episode's first report (seq 0), in `state`.
  void open(int state);
  // Before a primitive, the state seen now: reported when the action in hand is done.
  void look(int state);
  // The action in hand is held one more primitive.
  void hold() { ++held_; }
  // The episode's last report: what the game's end gave this player.
  void finish(int state, double reward, bool terminated, bool truncated);

  int action() const { return action_; }  // the action in hand, -1 before the episode opens
  int state() const { return state_; }    // the state it was answered in
  Mode mode() const { return mode_; }

 private:
  StateMsg message(int state) const;
  void send(const StateMsg& m);

  Learner& learner_;
  std::string agent_id_;
  int repeat_cap_;  // primitives
  Mode mode_ = Mode::kLearn;
  std::uint32_t episode_ = 0, seq_ = 0;
  bool open_ = false;
  int state_ = 0;    // the state the action in hand was answered in
  int action_ = -1;
  int held_ = 0;     // primitives the action in hand has been held
};

}  // namespace vbrl
