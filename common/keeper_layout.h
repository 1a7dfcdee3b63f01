// keeper_layout.h: the goalkeeper's states (issue 29), what its own camera on the goal line
// shows and where it believes it stands. A StateLayout with goalie = K > 0 (state_layout.h)
// is this layout; the Learner, the store and the wire take it as any other (its own code),
// and this file says what its indices mean. The keeper's body computes the bins
// (robot_agent/sim/keeper_body.h).
//
// Sub-states, with P image position bins (the layout's `positions`, 3 or 5) and K place bins:
//   ball:    seen at one of P image positions x 3 sizes (N near, M, F far), or lost-L/R (the
//            side of the image it was last seen on; lost-L before it was ever seen):
//            B = 3 P + 2
//   shooter: the other robot's yellow blob seen at one of P image positions, or none: S = P + 1
//   place:   the keeper's own x along the goal mouth [kGoalLeftPostX, kGoalRightPostX] in K
//            equal bins, 0 at the left post (x = 75), from its own slide commands (dead
//            reckoned, never seen): K
// Index = (ball * S + shooter) * K + place; every index below B S K names a state. For the
// default layout "goalie" (P = 5, K = 5) that is 17 x 6 x 5 = 510 rows.
// Labels: "ball(C,N) shooter(LL) place(3/5)", "ball(lost-R) shooter(none) place(1/5)"
// (positions as state_layout.h's, place counted from 1 at the left post).
#pragma once

#include <string>

namespace vbrl {

inline constexpr int kKeeperBallSizes = 3;  // N, M, F
inline constexpr int kKeeperDefaultPlaces = 5;
inline constexpr int kKeeperMaxPlaces = 7;

// The keeper's view in bin numbers.
struct KeeperBins {
  bool ball_visible = false;
  int ball_pos = 0;   // 0..P-1, left to right in the keeper's image
  int ball_size = 0;  // 0 N, 1 M, 2 F
  int ball_lost = 0;  // 0 lost-L, 1 lost-R (when not visible)
  bool shooter_visible = false;
  int shooter_pos = 0;  // 0..P-1
  int place = 0;        // 0..K-1, 0 at the left post (x = 75)
  bool operator==(const KeeperBins&) const = default;
};

// The layout's arithmetic for P positions and K places (the StateLayout's positions and keeper).
struct KeeperLayout {
  int positions = 5;
  int places = kKeeperDefaultPlaces;

  int ball_states() const { return kKeeperBallSizes * positions + 2; }
  int shooter_states() const { return positions + 1; }
  int count() const { return ball_states() * shooter_states() * places; }
  int index(const KeeperBins& b) const;
  KeeperBins bins(int index) const;  // index in [0, count())
  std::string label(int index) const;
};

}  // namespace vbrl
