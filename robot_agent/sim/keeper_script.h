// keeper_script.h: the scripted goalkeeper of issue 29, levels anyone can reproduce. It is
// a controller for one FieldRobot of a SimWorld (sim_world.h) and, being a script, it reads
// the ground truth: the ball's true x, never a camera.
//
// Its place: centre at (kGoalCentreX, kGoalLineY - kRobotLength / 2) = (100, 190), heading 270
// (facing the field), its back on the goal line. A PWS robot facing the field cannot move
// along the goal line, so the keeper's drive is a sideways slide (FieldRobot::slides) at up
// to v times the PWS top speed (PhysicsConfig::wheel_speed, 30 field units/s):
//   still:         it never moves;
//   follow v:      each primitive it slides towards the ball's x, clamped to the mouth
//                  [kGoalLeftPostX, kGoalRightPostX], at min(v top, |gap| / primitive) so it
//                  stops on the target instead of oscillating about it; v in {0.25, 0.5, 1}.
// Nothing in it is random: given the world's start (a seeded start sampler) its trajectory
// is a function of the seed alone.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/pose.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {

struct KeeperLevel {
  double speed_fraction = 0.0;  // v: 0 stands still, else its top slide speed over the PWS top speed
  std::string name() const;     // "still", "0.25", "0.5", "1"
};

// "still", or a fraction in (0, 1] such as "0.25"; nullopt otherwise.
std::optional<KeeperLevel> parse_keeper_level(std::string_view text);

RobotPose keeper_start_pose();
inline constexpr int kKeeperAgentId = -1;  // the scripted keeper's agent id (learning agents count from 0)  // on the goal line's centre, facing the field

class KeeperScript {
 public:
  KeeperScript(KeeperLevel level, const PhysicsConfig& physics);

  // Adds the keeper to the world at its start pose; returns its robot index.
  int join(SimWorld& world, int agent_id) const;
  // Places it back at its start pose (the world's reset() leaves other robots alone).
  void reset(SimWorld& world, int index) const;
  // Sets this primitive's slide from the ball's true x.
  void command(SimWorld& world, int index) const;
  // The slide speed for a keeper at keeper_x and a ball at ball_x, field units/s (+ = the
  // keeper's left, which is +x when it faces the field).
  double slide_speed(double keeper_x, double ball_x) const;

 private:
  KeeperLevel level_;
  double top_speed_;  // v * wheel_speed, field units/s
};

}  // namespace vbrl
