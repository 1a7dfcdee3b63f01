// state_space.h: the paper's 319 discrete states (section 4.1a) and their labels.
//
// A state is a ball sub-state (11: 3 positions x 3 sizes, or lost into left / right) times a
// goal sub-state (29: 3 positions x 3 sizes x 3 orientations, or lost into left / right):
// 11 x 29 = 319. Index = ball_index * 29 + goal_index. Labels follow SPEC.md, for example
// "ball(C,F) goal(C,F,Fo)" or "ball(lost-L) goal(R,M,Ro)". Used by the discretiser, the
// server, qctl and every log.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vbrl {

enum class ImagePos { kLeft = 0, kCentre = 1, kRight = 2 };    // third of the image width
enum class ImageSize { kNear = 0, kMedium = 1, kFar = 2 };     // N (large blob) .. F (small)
enum class GoalOrient { kFront = 0, kLeft = 1, kRight = 2 };   // Fo, Lo, Ro
enum class LostSide { kLeft = 0, kRight = 1 };                 // side where it was last seen

// What the camera says about the ball: either seen (position, size) or lost to one side.
struct BallSub {
  bool visible = false;
  ImagePos pos = ImagePos::kCentre;
  ImageSize size = ImageSize::kFar;
  LostSide lost = LostSide::kLeft;  // meaningful only when !visible
  bool operator==(const BallSub&) const = default;
};

// What the camera says about the goal: seen (position, size, orientation) or lost to a side.
struct GoalSub {
  bool visible = false;
  ImagePos pos = ImagePos::kCentre;
  ImageSize size = ImageSize::kFar;
  GoalOrient orient = GoalOrient::kFront;
  LostSide lost = LostSide::kLeft;  // meaningful only when !visible
  bool operator==(const GoalSub&) const = default;
};

struct State {
  BallSub ball;
  GoalSub goal;
  bool operator==(const State&) const = default;
};

inline constexpr int kBallSubStates = 11;
inline constexpr int kGoalSubStates = 29;
inline constexpr int kNumStates = kBallSubStates * kGoalSubStates;  // 319, as in the paper
static_assert(kNumStates == 319);

int ball_index(const BallSub& b);   // 0..10: visible pos*3+size, then lost-L = 9, lost-R = 10
int goal_index(const GoalSub& g);   // 0..28: visible pos*9+size*3+orient, lost-L 27, lost-R 28
int state_index(const State& s);    // 0..318
State state_from_index(int index);  // index must be in [0, 319)
bool valid_state_index(long long index);

std::string state_label(int index);  // "ball(C,F) goal(C,F,Fo)"
std::optional<int> parse_state_label(std::string_view label);  // inverse of state_label

}  // namespace vbrl
