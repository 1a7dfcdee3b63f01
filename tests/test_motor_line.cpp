// test_motor_line.cpp: the motor protocol line, formatted and parsed strictly (robot_agent/real/motor_line.h).
#include <gtest/gtest.h>

#include "robot_agent/real/motor_line.h"

namespace vbrl {

TEST(MotorLine, FormatsLeftWheelFirst) {
  EXPECT_EQ(motor_line({MotorCommand::kForward, MotorCommand::kBack}), "M F B\n");
  EXPECT_EQ(motor_line({MotorCommand::kStop, MotorCommand::kStop}), "M S S\n");
}

TEST(MotorLine, EveryActionRoundTrips) {
  for (int a = 0; a < kNumActions; ++a) {
    const std::string line = motor_line(wheel_command(a));
    ASSERT_EQ(line.size(), kMotorLineBytes);
    const std::optional<WheelCommand> parsed = parse_motor_line(line);
    ASSERT_TRUE(parsed) << line;
    EXPECT_EQ(action_index(*parsed), a);
  }
}

TEST(MotorLine, RefusesAnythingOutsideTheGrammar) {
  for (const std::string_view bad : {"", "M F B", "M F B\r\n", "M F B\n\n", "M F B\nM S S\n", "m F B\n", "M f B\n",
                                     "M F X\n", "M  F B\n", "MF B\n", "M F  B\n", "M F\tB\n", " M F B\n", "M FB \n",
                                     "N F B\n", "M F B \n"}) {
    EXPECT_FALSE(parse_motor_line(bad)) << "accepted '" << bad << "'";
  }
}

TEST(MotorLine, RefusesEmbeddedNul) {
  EXPECT_FALSE(parse_motor_line(std::string_view("M \0 B\n", kMotorLineBytes)));
  EXPECT_FALSE(parse_motor_line(std::string_view("M F B\0", kMotorLineBytes)));
}

}  // namespace vbrl
