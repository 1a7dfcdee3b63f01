// test_state_space.cpp: the 319 states and their labels.
#include <gtest/gtest.h>

#include <set>

#include "common/action_space.h"
#include "common/state_space.h"

namespace vbrl {

TEST(StateSpace, EveryLabelRoundTrips) {
  std::set<std::string> labels;
  for (int i = 0; i < kNumStates; ++i) {
    const std::string label = state_label(i);
    labels.insert(label);
    ASSERT_EQ(parse_state_label(label), i) << label;
    ASSERT_EQ(state_index(state_from_index(i)), i);
  }
  EXPECT_EQ(labels.size(), 319u);
}

TEST(StateSpace, LabelsReadAsInTheSpec) {
  State s;
  s.ball = {true, ImagePos::kCentre, ImageSize::kFar, LostSide::kLeft};
  s.goal = {true, ImagePos::kCentre, ImageSize::kFar, GoalOrient::kFront, LostSide::kLeft};
  EXPECT_EQ(state_label(state_index(s)), "ball(C,F) goal(C,F,Fo)");
  s.ball = {false, ImagePos::kCentre, ImageSize::kFar, LostSide::kLeft};
  s.goal = {true, ImagePos::kRight, ImageSize::kMedium, GoalOrient::kRight, LostSide::kLeft};
  EXPECT_EQ(state_label(state_index(s)), "ball(lost-L) goal(R,M,Ro)");
  s.ball.lost = LostSide::kRight;
  s.goal = {false, ImagePos::kCentre, ImageSize::kFar, GoalOrient::kFront, LostSide::kRight};
  EXPECT_EQ(state_label(state_index(s)), "ball(lost-R) goal(lost-R)");
}

TEST(StateSpace, RejectsUnknownLabelsAndIndices) {
  EXPECT_FALSE(parse_state_label("ball(X,F) goal(C,F,Fo)"));
  EXPECT_FALSE(parse_state_label(""));
  EXPECT_FALSE(valid_state_index(-1));
  EXPECT_FALSE(valid_state_index(319));
  EXPECT_TRUE(valid_state_index(318));
}

TEST(ActionSpace, NineLabelledWheelCommands) {
  EXPECT_EQ(action_label(0), "FF");
  EXPECT_EQ(action_label(2), "FB");
  EXPECT_EQ(action_label(4), "SS");
  EXPECT_EQ(action_label(8), "BB");
  for (int a = 0; a < kNumActions; ++a) {
    EXPECT_EQ(parse_action_label(action_label(a)), a);
    EXPECT_EQ(action_index(wheel_command(a)), a);
  }
  const WheelCommand fb = wheel_command(*parse_action_label("FB"));
  EXPECT_EQ(motor_sign(fb.left), 1.0);
  EXPECT_EQ(motor_sign(fb.right), -1.0);
  EXPECT_FALSE(parse_action_label("XF"));
}

}  // namespace vbrl
