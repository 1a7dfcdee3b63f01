// state_space.cpp: index <-> sub-state <-> label for the 319 states.
#include "state_space.h"

#include <cassert>

namespace vbrl {
namespace {

constexpr const char* kPosLetter[] = {"L", "C", "R"};
constexpr const char* kSizeLetter[] = {"N", "M", "F"};
constexpr const char* kOrientLabel[] = {"Fo", "Lo", "Ro"};
constexpr int kLostLeftBall = 9;
constexpr int kLostLeftGoal = 27;

std::string ball_label(const BallSub& b) {
  if (!b.visible) return b.lost == LostSide::kLeft ? "ball(lost-L)" : "ball(lost-R)";
  return std::string("ball(") + kPosLetter[int(b.pos)] + "," + kSizeLetter[int(b.size)] + ")";
}

std::string goal_label(const GoalSub& g) {
  if (!g.visible) return g.lost == LostSide::kLeft ? "goal(lost-L)" : "goal(lost-R)";
  return std::string("goal(") + kPosLetter[int(g.pos)] + "," + kSizeLetter[int(g.size)] + "," +
         kOrientLabel[int(g.orient)] + ")";
}

}  // namespace

int ball_index(const BallSub& b) {
  if (!b.visible) return kLostLeftBall + int(b.lost);
  return int(b.pos) * 3 + int(b.size);
}

int goal_index(const GoalSub& g) {
  if (!g.visible) return kLostLeftGoal + int(g.lost);
  return int(g.pos) * 9 + int(g.size) * 3 + int(g.orient);
}

int state_index(const State& s) { return ball_index(s.ball) * kGoalSubStates + goal_index(s.goal); }

bool valid_state_index(long long index) { return index >= 0 && index < kNumStates; }

State state_from_index(int index) {
  assert(valid_state_index(index));
  State s;
  const int bi = index / kGoalSubStates;
  const int gi = index % kGoalSubStates;
  if (bi >= kLostLeftBall) {
    s.ball.lost = LostSide(bi - kLostLeftBall);
  } else {
    s.ball = {true, ImagePos(bi / 3), ImageSize(bi % 3), LostSide::kLeft};
  }
  if (gi >= kLostLeftGoal) {
    s.goal.lost = LostSide(gi - kLostLeftGoal);
  } else {
    s.goal = {true, ImagePos(gi / 9), ImageSize((gi / 3) % 3), GoalOrient(gi % 3), LostSide::kLeft};
  }
  return s;
}

std::string state_label(int index) {
  const State s = state_from_index(index);
  return ball_label(s.ball) + " " + goal_label(s.goal);
}

std::optional<int> parse_state_label(std::string_view label) {
  // 319 labels: a linear scan is simple and far from any hot path (qctl, logs).
  for (int i = 0; i < kNumStates; ++i) {
    if (state_label(i) == label) return i;
  }
  return std::nullopt;
}

}  // namespace vbrl
