// sim_world.h: the simulated field of section 5.1: a Power Wheeled Steering robot, a ball
// that bounces off it and rolls with viscous friction, and the episode end rules of
// docs/EVALUATION.md section 2. One SimWorld is one learning robot's world; sim_agent runs K of them.
//
// Other robots (issue 29) may share the field: each a box of the learner's size (field.h),
// with its own agent id and drive (PWS wheels, or a sideways slide for the scripted keeper,
// keeper_script.h), seen by every camera (scene_projection.h). The ball bounces off each as
// off the learner. Robots push each other: after a substep's moves, two overlapping boxes
// are moved apart along the axis of least overlap (separating-axis test on the four edge
// normals), each by half the overlap, field units, without turning: equal masses, no
// bounce, no velocity kept (the robots are driven, not thrown). A robot driving into a
// standing one therefore pushes it at half its speed; two driving into each other stall.
// With no other robot the world steps exactly as before.
//
// Frames and units: field frame (common/field.h), lengths in field units, time in seconds,
// speeds in field units per second, headings in degrees (0 = +x, counter-clockwise).
#pragma once

#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "common/action_space.h"
#include "common/heading_trig.h"
#include "common/outcome.h"
#include "common/pose.h"
#include "common/start_sampler.h"

namespace vbrl {

// Physical constants the paper leaves open. The defaults are the values every run uses.
struct PhysicsConfig {
  // Speed of one wheel at "forward" (field units / s). 30 gives 1 field unit per primitive
  // straight ahead (a field crossing takes about 7 s) and, spinning in place on the 16-wide
  // track, 2 * 30 / 16 = 3.75 rad/s = 0.125 rad = 7.16 degrees per primitive, so a spin crosses one third
  // of the 36-degree image (12 degrees) in about two primitives.
  double wheel_speed = 30.0;
  // Each wheel's true speed over the nominal one: 1 everywhere but robot_emulator's wheel
  // error fault (emulated_field.h), where the odometry still assumes wheel_speed.
  double left_wheel_gain = 1.0;
  double right_wheel_gain = 1.0;
  // Ball-robot restitution e: the normal speed of the ball relative to the robot after a
  // contact is -e times the speed before (the robot is infinitely heavier). 0.4 lets a
  // robot dribble: a push at 30 sends the ball off at 42, and friction brings it back.
  double restitution = 0.4;
  // Viscous friction k on the field: dv/dt = -k v, so v(t) = v0 exp(-k t) and a ball shot
  // at v0 rolls v0 / k before stopping (42 / 1.2 = 35 field units).
  double friction_per_s = 1.2;
  // Integration substeps per action primitive (1/30 s); 4 keeps every step under 0.5
  // field units for the fastest point of the robot, well below the ball radius of 3.
  int substeps = 4;
};

// Another robot on the field. Index 0 of SimWorld's robots is the learner (robot()); the
// others are 1, 2, ... in the order they were added.
struct FieldRobot {
  int agent_id = 0;
  RobotPose pose;
  WheelCommand wheels{MotorCommand::kStop, MotorCommand::kStop};  // PWS drive, unless slides
  // The keeper's drive: speed along the robot's left axis (heading + 90 deg), field units/s.
  // A PWS robot facing the field cannot move along the goal line; a scripted keeper slides.
  bool slides = false;
  double slide_speed = 0.0;
  // A teammate of the learner (trainer/team_play.h): its leaving the field ends the episode
  // as the learner's would (robot out). A keeper does not: it is pushed, it never drives off.
  bool out_ends_episode = false;
};

// One substep's turn at the rate omega (rad/s): delta = omega dt and its pair, and
// 1 - cos delta taken as 2 sin^2(delta / 2), which keeps its digits where 1 - cos delta of
// a small delta would cancel.
struct SubstepTurn {
  static SubstepTurn at(double omega_rad_s, double dt_s);
  double omega_rad_s = std::numeric_limits<double>::quiet_NaN();  // none yet: equal to no rate
  double delta_rad = 0.0;
  double delta_deg = 0.0;
  HeadingTrig delta;
  double one_minus_cos = 0.0;
};

class SimWorld {
 public:
  explicit SimWorld(const PhysicsConfig& config = {});

  void reset(const StartConfig& start);
  // One action primitive of 1/30 s: per substep move the robots, push overlapping ones
  // apart, roll the ball, bounce it off each robot, apply the end rules.
  Outcome step(WheelCommand command);

  // Other robots: added once, placed and driven by the caller (reset() leaves them where they are).
  int add_robot(const FieldRobot& robot);  // returns its index, from 1
  void remove_robot(int index);            // the robots after it move down one index
  FieldRobot& other(int index) { return others_.at(index - 1); }
  const std::vector<FieldRobot>& others() const { return others_; }
  // The poses of every robot but robot `index` (0 = the learner): what its camera sees.
  std::vector<RobotPose> poses_seen_by(int index) const;
  const RobotPose& pose_of(int index) const { return index == 0 ? robot_ : others_.at(index - 1).pose; }

  const RobotPose& robot() const { return robot_; }
  // cos and sin of robot().heading_deg as the physics carries them (turned substep by
  // substep, see move_robot): within 1e-12 of HeadingTrig::of_degrees(robot().heading_deg)
  // over any episode. The camera of the learner places itself with this pair.
  const HeadingTrig& robot_trig() const { return robot_trig_; }
  double ball_x() const { return ball_x_; }
  double ball_y() const { return ball_y_; }
  int primitives() const { return primitives_; }
  Outcome outcome() const { return outcome_; }
  // Substeps since the last reset() in which robots i and j (i < j) overlapped and were
  // pushed apart: contacts, for measuring how robots keep out of each other's way.
  long long contact_substeps(int i, int j) const;

 private:
  // The learner's turn for this primitive's rate: an action repeats one wheel command, so the
  // last rate's turn is kept and its sines are taken again only when the rate changes.
  const SubstepTurn& learner_turn(double omega_rad_s);
  void move_robot(double v_left, double v_right, const SubstepTurn& turn, double dt);
  void move_ball(double decay, double dt);  // decay = exp(-friction dt), the same every substep
  void collide(double v_forward, double omega_rad_s);
  void move_others(double dt);
  void collide_others();      // the ball off each other robot
  void push_robots_apart();   // every overlapping pair, half the overlap each
  Outcome judge(double prev_ball_x, double prev_ball_y) const;

  PhysicsConfig config_;
  double substep_s_;      // dt of one integration substep, s
  double substep_decay_;  // exp(-friction dt): the ball speed's factor per substep
  RobotPose robot_;
  HeadingTrig robot_trig_;  // cos and sin of robot_.heading_deg, carried (robot_trig())
  SubstepTurn learner_turn_;
  std::vector<FieldRobot> others_;
  double ball_x_ = 0, ball_y_ = 0;    // field units
  double ball_vx_ = 0, ball_vy_ = 0;  // field units / s
  int primitives_ = 0;
  Outcome outcome_ = Outcome::kRunning;
  std::map<std::pair<int, int>, long long> contacts_;  // (i, j), i < j -> substeps in contact
};

}  // namespace vbrl
