// start_sampler.h: episode start configurations at difficulty d (docs/EVALUATION.md section 3),
// used by the server's curriculum (learning missions) and by sim_agent --eval (seeded
// evaluation starts). The evaluation protocol depends on this file being exactly that document's rule.
#pragma once

#include <random>

#include "common/pose.h"

namespace vbrl {

struct StartConfig {
  RobotPose robot;     // robot centre, field units; heading in degrees (0 = +x, CCW)
  double ball_x = 0;   // ball centre, field units
  double ball_y = 0;
};

// docs/EVALUATION.md section 3, with u(a, b) uniform and every draw repeated until the robot and ball
// centres are at least 15 from the field lines:
//  d < 1: ball at distance u(20, 20 + 150 d) from the goal centre, u(-1,1)(5 + 75 d) degrees
//         off the goal's normal; robot centre u(20, 25 + 50 d) from the ball on the side away
//         from the goal, rotated u(-1,1)(10 + 170 d) degrees around the ball from the
//         goal-ball line; heading towards the ball plus u(-1,1)(10 + 170 d) degrees.
//  d = 1: robot and ball uniform in the field, centres at least 20 apart, heading in [0, 360).
StartConfig sample_start(double difficulty, std::mt19937_64& rng);

}  // namespace vbrl
