// last_seen_tracker.h: where the ball and the goal are now, in the robot's own frame, after
// they went out of view: the place each was last seen (from its image position and size),
// carried along by dead reckoning of the robot's own wheel commands since then. It is
// docs/EVALUATION.md section 5's "memory of where the ball and goal were last seen", kept by the robot itself
// (camera + the commands it sent; no field map, no pose). Layouts with `bearing` (state_layout.h)
// cut the remembered bearing of a lost object into sectors; the discretiser owns one tracker.
//
// Robot frame: origin at the robot centre, a forward along the heading, b to the left, field
// units. Bearing phi = atan2(b, a), degrees, positive to the left.
//
// Seen: a blob at centroid u (pixels) of an object of true width w_true (ball: diameter 6) or
// height h_true (goal: crossbar 10) measured as w_px / h_px lies at camera depth
//   z = f w_true / w_px,   lateral x = (u - W/2) z / f (right of the axis),
// i.e. at a = forward_offset + z, b = -x in the robot frame (camera.h's pinhole model).
// Moved: one primitive of wheel speeds v_l, v_r (PWS, as sim_world.h) turns the robot by
// dtheta = (v_r - v_l) / track * dt about a point, moving its centre along an arc to
//   (R sin dtheta, R (1 - cos dtheta)) in the old frame, R = v / omega, v = (v_l + v_r) / 2
// (straight: (v dt, 0)); a fixed point p of the field then reads p' = Rot(-dtheta)(p - d).
// Measured: odometry's step (pose.h's OwnMotion: centre moved by d = (a, b), turned by dtheta)
// carries the points the same way, p' = Rot(-dtheta)(p - d), in place of the commands' arc.
// A ball that rolls on its own after a push is not followed: the memory is of where it was;
// unless the layout has push (state_layout.h), below.
// Cut: a blob that reaches the left or right image edge, or a goal blob whose extent the
// ball's overlaps (the ball in front hides part of it), shows only part of its object, so its
// size cue reads too far (a sliver of ball at the edge, or a goal mostly hidden by a near
// ball, looks hundreds of units away) and its centroid sits off the object's place. Such a
// blob moves a known object onto its centroid's line of sight at the remembered distance
// from the camera, and places an object not yet known by its size cue, at most kMaxDepth away.
//
// Posts: a goal blob seen whole (not cut) also places its two posts. The goal's face is
// planar, so its image height is affine in the column u, and an end fifth's mean height is
// the height at that fifth's middle, u = min_x + w / 10 (left) or max_x - w / 10 (right), w the
// extent. Extrapolated to the ends, h(min_x) = h_l - (h_r - h_l) / 8 and h(max_x) = h_r +
// (h_r - h_l) / 8; each end then lies at depth z = f 10 / h on its column, as the goal above.
// The posts are fixed points of the field (x = 75 and 125 on the goal line), carried along
// like the ball and goal, so the robot's field pose follows from them at any time:
//   heading theta = -atan2(v_b, v_a), v = right post - left post in the robot frame (the
//   field's +x), and centre = m_field - Rot(theta) m_robot, m the posts' midpoint.
//
// Gate (layouts with gate, state_layout.h): a misread frame (a spurious blob, a shifted or
// rescaled one) would move a remembered object, and dead reckoning would carry the error on.
// So, as a tracking filter gates its innovation, a sighting is taken only when it agrees with
// where the memory predicts the object, or, failing that (the object not yet known, or really
// moved), when kGateFrames sightings running agree with each other: the one not taken waits,
// carried by dead reckoning like the memory, for the next to agree with it. Two points agree
// seen from the camera when their ranges differ by at most 6 + 37.5% of the farther and they
// lie at most 4.5 + 12% of the range apart across the line of sight (about 7 degrees far
// away): the size cue's depth errs by a few percent and dead reckoning drifts, while a
// rescaled blob (x0.5 .. x2), a spurious one or a shifted centroid (up to a third of the
// width, 12 degrees) mostly lands farther off. The posts are gated alike, both at once, so
// they are placed only from a goal seen consistently. The tolerances are 1.5 times a first
// choice (4 + 25%, 3 + 8%) that cost clean success from d = 1 (docs/DESIGN.md, "What limits
// success from d = 1"); 2 times let too many misreads through.
// Hold (gate=3): a remembered object is trusted over the camera for longer. A sighting that
// disagrees with what the memory holds is taken only once kHoldFrames sightings running agree
// with each other; one not yet known still takes kGateFrames. Far away the gate is wide (at 150
// units a sighting agrees within 62 in range and 22 across), so under 0.4 misread frames two
// spurious blobs running can agree, and the traces of noisy d = 1 episodes show a remembered
// goal carried so to the wrong side (docs/DESIGN.md); four running rarely do, while a real
// change (the ball pushed away, the memory's drift) is taken four frames, 0.13 s, after it is seen.
// Wary (with gate=3, layouts with wary): an object not yet known, too, is taken only once
// kWaryFrames sightings running agree. Under 0.4 misread frames a spurious red blob agreeing
// with the next frame's made up a ball the noise-free memory never saw ("unseen") in 11 of 49
// noisy d = 1 robot-outs traced (docs/DESIGN.md); the hold then kept the phantom against the
// real ball for four frames more.
//
// Push (layouts with push): the robot's own body pushes the remembered ball as the simulator's
// pushes the true one (sim_world.h). The memory then keeps the ball's velocity too (robot
// axes, field units / s; 0 when it is seen, so a ball seen moving is remembered at rest where
// it was seen) and, per primitive, in PushConfig::substeps substeps as the simulator's: the
// points are carried by the substep's arc, the ball rolls with viscous friction
// (v <- v exp(-k dt), p <- p + v dt) and bounces off the robot's box at the origin, moving at
// (v, 0) and turning at omega (ball_contact.h, restitution e). A robot driving into where the
// ball was left therefore moves it along the push, and one passing beside it leaves it. The
// robot knows its own speed from its command; measured by odometry, from its step over the
// interval measured, and then the whole step is carried at once before the ball rolls and bounces.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "common/action_space.h"
#include "common/ball_contact.h"
#include "common/camera.h"
#include "common/field.h"
#include "common/image_features.h"
#include "common/pose.h"

namespace vbrl {

// The robot's nominal wheel kinematics, as the robot knows them from its own commands.
struct OdometryConfig {
  double wheel_speed = 30.0;    // field units / s at "forward" (sim_world.h's wheel_speed)
  double track = 16.0;          // distance between the wheels, field units (field::kRobotWidth)
  double primitive_s = 1.0 / 30.0;  // one action primitive, seconds
};

// The ball's dynamics as the robot assumes them, for layouts with push: the simulator's
// (sim_world.h, PhysicsConfig), whose defaults these are.
struct PushConfig {
  bool enabled = false;         // the layout has push
  double restitution = 0.4;     // ball off the robot's box
  double friction_per_s = 1.2;  // viscous friction k, 1 / s
  int substeps = 4;             // per primitive, as the simulator integrates
};

class LastSeenTracker {
 public:
  static constexpr double kMaxDepth = 283.0;  // field units: the field's diagonal
  static constexpr int kGateFrames = 2;        // sightings running that agree, to move a gated memory
  static constexpr int kHoldFrames = 4;        // the same, against what the memory holds (gate=3)
  static constexpr int kWaryFrames = 3;        // the same, to take an object not yet known (wary)
  // gate: the layout's (state_layout.h): 0 none, 1 or 2 the gate above, 3 the gate with the
  // hold above; push: the push above (layouts with push); wary: the wariness above (gate=3 only).
  LastSeenTracker(const CameraConfig& camera, const OdometryConfig& odometry, int gate = 0, const PushConfig& push = {},
                  bool wary = false);

  void reset();  // nothing seen yet
  void see_ball(const BlobFeatures& ball);  // visible this frame
  void see_goal(const BlobFeatures& goal, const BlobFeatures& ball_in_same_frame = {});
  // The robot's own motion: `command` held for dt_s seconds (one primitive by default).
  void move(WheelCommand command) { move(command, odometry_.primitive_s); }
  void move(WheelCommand command, double dt_s);
  // The robot's own motion as measured (odometry, in field units), in place of a command's,
  // over dt_s seconds (one primitive by default; push needs the interval for the speed).
  void move(const OwnMotion& measured) { move(measured, odometry_.primitive_s); }
  void move(const OwnMotion& measured, double dt_s);

  bool ball_known() const { return ball_known_; }
  bool goal_known() const { return goal_known_; }
  bool posts_known() const { return posts_known_; }
  // The robot's field pose from the remembered posts; only when posts_known().
  RobotPose field_pose() const;
  double ball_bearing_deg() const { return bearing_deg(ball_); }  // only when known
  double goal_bearing_deg() const { return bearing_deg(goal_); }
  const Eigen::Vector2d& ball() const { return ball_; }  // robot frame (a, b), field units
  const Eigen::Vector2d& goal() const { return goal_; }

 private:
  // A sighting the gate has not taken yet, carried by dead reckoning; count sightings running
  // agree with each other (0: none waiting).
  struct Pending {
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    Eigen::Vector2d other = Eigen::Vector2d::Zero();  // the right post, for the posts' pending pair
    int count = 0;
  };
  bool agree(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const;
  // Whether a gated memory takes a sighting at p (and, for the posts, q beside it) of an object
  // known (or not) at known_at (known_other); updates the pending sighting.
  bool gate_takes(Pending& pending, bool known, const Eigen::Vector2d& p, const Eigen::Vector2d& known_at,
                  const Eigen::Vector2d* q = nullptr, const Eigen::Vector2d* known_other = nullptr);

  Eigen::Vector2d from_image(double centroid_x_px, double depth) const;
  // Depth z = f 10 / h, field units, of a goal column h pixels high (the crossbar is 10 units up).
  double goal_depth(double height_px) const { return focal_px_ * field::kGoalHeight / height_px; }
  bool at_edge(const BlobFeatures& blob) const;
  // Where a blob whose size cue says `depth` puts an object known (or not) at `known_at`.
  Eigen::Vector2d place(const BlobFeatures& blob, bool cut, double depth, bool known, const Eigen::Vector2d& known_at) const;
  static double bearing_deg(const Eigen::Vector2d& p);
  void see_posts(const BlobFeatures& goal);
  // Every remembered point p becomes Rot(-dtheta)(p - d), with c = cos dtheta, s = sin dtheta;
  // with push, the ball's velocity Rot(-dtheta) v.
  void carry(const Eigen::Vector2d& d, double c, double s);
  void carry_arc(double v, double omega, double dt_s);
  // dt_s of a command's v_forward and omega, with push: push_.substeps per primitive of carry,
  // roll and bounce.
  void move_pushing(double v_forward, double omega, double dt_s);
  // With push, after a carry of dt_s: the ball rolls and bounces off the robot moving at
  // v_forward (field units / s) and turning at omega (rad / s).
  void roll_and_bounce(double v_forward, double omega, double dt_s);

  // sin and cos of a turn dtheta (rad). A robot turns by one of five angles per primitive,
  // so the last turn's pair is kept and reused when the same turn comes again.
  struct TurnTrig {
    double dtheta = std::numeric_limits<double>::quiet_NaN();  // none yet: equal to no turn
    double sin = 0.0, cos = 1.0;
  };
  const TurnTrig& turn_trig(double dtheta);

  CameraConfig camera_;
  bool gated_;
  int known_frames_;  // sightings running that move a memory of an object already known
  int new_frames_;    // sightings running that take an object not yet known
  PushConfig push_;
  Pending ball_pending_, goal_pending_, posts_pending_;
  TurnTrig turn_trig_;
  OdometryConfig odometry_;
  double focal_px_;
  bool ball_known_ = false, goal_known_ = false, posts_known_ = false;
  Eigen::Vector2d ball_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d ball_velocity_ = Eigen::Vector2d::Zero();  // with push: robot axes, field units / s
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d left_post_ = Eigen::Vector2d::Zero();  // x = 75 (the image's left end, facing the goal)
  Eigen::Vector2d right_post_ = Eigen::Vector2d::Zero();
};

}  // namespace vbrl
