// ball_contact.h: the ball against a robot's box (field.h: 20 long, 16 wide): pushed out to
// touch it and bounced off with restitution. The simulator (sim_world.h) moves the true ball
// with it; the dead-reckoned memory of layouts with push (last_seen_tracker.h) moves its
// remembered ball the same way, in the robot's own frame.
//
// Units: lengths in field units, speeds in field units / s, turn rates in rad/s
// (counter-clockwise), in whatever frame the box and the ball are both given in.
#pragma once

namespace vbrl {

// A box's motion at one instant: centre, heading (cos, sin), velocity in its own frame
// (forward, left; field units/s) and turn rate (rad/s, counter-clockwise).
struct BoxMotion {
  double x, y, cos, sin, v_forward, v_left, omega;
};
// The ball's centre and velocity, moved in place by the contact.
struct MovingBall {
  double &x, &y, &vx, &vy;
};

// Ball (circle) against robot (rectangle, 20 long, 16 wide). In the robot frame (x forward,
// y left) the closest point p of the rectangle to the ball centre c gives the contact
// normal n = (c - p) / |c - p|. The ball is pushed out to touch, and if it is approaching
// the robot surface, whose velocity at p is v_p = v + omega x (p - centre), its normal
// relative speed is reversed and scaled by e: (v_b - v_p).n <- -e (v_b - v_p).n.
// Nothing happens when they do not touch.
void bounce_ball_off_box(const BoxMotion& box, MovingBall ball, double restitution);

}  // namespace vbrl
