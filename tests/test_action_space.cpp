// test_action_space.cpp: the nine wheel commands and their labels (common/action_space.h).
#include <gtest/gtest.h>

#include "common/action_space.h"

namespace vbrl {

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
