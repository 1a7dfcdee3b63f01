// orbit_policy.h: a hand-written policy over camera states with dead-reckoned bearings
// (state_layout.h `bearing=K`), written as a table. It is a yardstick for issue 3's "what
// limits d = 1": can a table of such states hold a shooter that scores from anywhere at all?
// expert_copy's copies of the true-geometry expert say little about that, since the expert
// decides by what no camera state shows; this policy decides by the state alone, so its
// table is exactly the policy (build/bin/orbit_table plays it, and searches it).
//
// Every state gives a bearing for each object, in degrees, positive to the left:
//   in view:  its image position bin's centre, atan((W/2 - u) / f) with u the bin's middle;
//   lost:     its remembered sector's centre, (k + 1/2) 180 / K on its side;
//   unseen:   none: spin left (BF) until both have been seen.
// With phi_b the ball's and phi_g the goal's, Delta = phi_g - phi_b (wrapped to (-180, 180];
// beyond +-150, +179, so that a goal right behind the robot does not flip the choice) is how
// far round the ball the goal lies; behind the ball means Delta near 0.
//   ball and goal in view: steer at the ball, unless the layout has `relative` and a near
//     ball (N or T) lies beside the goal's mouth: then arc towards its side (rel(L): SF,
//     rel(R): FS);
//   ball in view, goal lost: a ball not near (size M or F): steer at it. A near one (N or T)
//     with |Delta| < tol: steer at it (push); else turn it out of view on the side the orbit
//     keeps it (Delta > 0: FB, the ball to the left; else BF);
//   ball lost: |Delta| < tol: turn to face it. Else orbit: keep the ball at orbit_deg on the
//     side of Delta, driving on (FF) while its bearing is within band_deg of that, spinning
//     back towards it (BF / FB) when not. Driving on with the ball at about 90 degrees circles
//     it, and the goal's remembered bearing comes round towards the ball's.
// Steering at a bearing phi: spin beyond spin_deg, arc beyond arc_deg, else straight on.
#pragma once

#include "server/learner.h"
#include "common/state_layout.h"

namespace vbrl {

struct OrbitConfig {
  double tol_deg = 20.0;    // |Delta| below this: the robot is behind the ball, go at it
  double orbit_deg = 75.0;  // degrees: the ball's bearing the orbit keeps (sector centre)
  double band_deg = 10.0;   // degrees either side of orbit_deg that drive on
  double spin_deg = 25.0;   // steering: spin in place beyond this bearing
  double arc_deg = 4.0;     // steering: arc (one wheel stopped) beyond this bearing
};

// The policy's action (action_space.h index) in state s of `layout`. Throws
// std::invalid_argument for a layout without `bearing`.
int orbit_action(const StateLayout& layout, const BinnedState& s, const OrbitConfig& config);

// The policy as a table: 1 for each state's action, 0 elsewhere (invalid rows all 0).
QValues orbit_table(const StateLayout& layout, const OrbitConfig& config);

}  // namespace vbrl
