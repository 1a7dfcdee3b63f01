// field.h: the fixed geometry of the paper's experiment (section 5.1 of Asada et al.),
// shared by the simulator, the camera model, the start sampler and the renderer.
//
// Field frame (docs/EVALUATION.md section 1): origin at one corner, x across the field, y towards the
// goal, z up; all lengths in field units (the paper's arbitrary unit), angles in degrees
// unless a name says radians. The goal line is y = 200, the posts stand at x = 75 and x = 125.
#pragma once

namespace vbrl::field {

inline constexpr double kSide = 200.0;            // field is [0, 200] x [0, 200], field units
inline constexpr double kGoalLineY = kSide;       // the goal stands on the far side line
inline constexpr double kGoalWidth = 50.0;        // mouth width, field units
inline constexpr double kGoalHeight = 10.0;       // crossbar height, field units
inline constexpr double kGoalLeftPostX = 75.0;    // post with the smaller x, field units
inline constexpr double kGoalRightPostX = 125.0;  // post with the larger x, field units
inline constexpr double kGoalCentreX = 100.0;
inline constexpr double kBallRadius = 3.0;        // diameter 6, field units
inline constexpr double kRobotWidth = 16.0;       // across the wheels, field units
inline constexpr double kRobotLength = 20.0;      // along the heading, field units
// Height of a robot's body as another robot's camera sees it: a box 20 x 16 x 12, field
// units. Taller than the camera (5) and the crossbar (10), so a robot standing between a
// camera and the ball or the goal hides every row of them in the columns it covers.
inline constexpr double kRobotHeight = 12.0;
inline constexpr double kPrimitiveSeconds = 1.0 / 30.0;  // one action primitive (video rate)
inline constexpr int kEpisodePrimitiveLimit = 1800;      // 60 s of simulated time

}  // namespace vbrl::field
