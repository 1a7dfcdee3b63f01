// state_space.cpp: the 319 states as the paper layout of state_layout.h (same index, label).
#include "common/state_space.h"

#include <cassert>

#include "common/state_layout.h"

namespace vbrl {
namespace {

constexpr StateLayout kPaper = StateLayout::paper();

BinnedState binned(const State& s) {
  BinnedState b;
  b.ball_visible = s.ball.visible;
  b.ball_pos = int(s.ball.pos);
  b.ball_size = int(s.ball.size);
  b.ball_lost = int(s.ball.lost);
  b.goal_visible = s.goal.visible;
  b.goal_pos = int(s.goal.pos);
  b.goal_size = int(s.goal.size);
  b.goal_orient = int(s.goal.orient);
  b.goal_lost = int(s.goal.lost);
  return b;
}

}  // namespace

int ball_index(const BallSub& b) { return state_index({b, GoalSub{}}) / kGoalSubStates; }

int goal_index(const GoalSub& g) { return state_index({BallSub{}, g}) % kGoalSubStates; }

int state_index(const State& s) { return kPaper.index(binned(s)); }

bool valid_state_index(long long index) { return index >= 0 && index < kNumStates; }

State state_from_index(int index) {
  assert(valid_state_index(index));
  const BinnedState b = kPaper.state(index);
  State s;
  if (b.ball_visible) {
    s.ball = {true, ImagePos(b.ball_pos), ImageSize(b.ball_size), LostSide::kLeft};
  } else {
    s.ball.lost = LostSide(b.ball_lost);
  }
  if (b.goal_visible) {
    s.goal = {true, ImagePos(b.goal_pos), ImageSize(b.goal_size), GoalOrient(b.goal_orient), LostSide::kLeft};
  } else {
    s.goal.lost = LostSide(b.goal_lost);
  }
  return s;
}

std::string state_label(int index) { return kPaper.label(index); }

std::optional<int> parse_state_label(std::string_view label) { return kPaper.parse_label(label); }

}  // namespace vbrl
