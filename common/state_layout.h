// state_layout.h: how finely the camera's view is cut into discrete states: the bins of the
// ball and goal sub-states, the state count, the index <-> label map and the wire code that
// server, agents and stores compare. The paper's 319 states (section 4.1a) are the layout
// "paper" (StateLayout::paper()); "rich" is the beyond-the-paper track of issue 3, still from the image alone.
//
// Sub-states, with P image positions, O goal orientations:
//   ball: seen at one of P positions x sizes (N, M, F and, with `touching`, T), or lost-L/R
//         B = P * (3 + touching) + 2
//   goal: seen at one of P positions x 3 sizes x O orientations, or lost-L/R
//         G = P * 3 * O + 2
//   rel:  with `relative`, when both are seen, where the ball's centroid is against the
//         goal's mouth in the image: left of it, in it, right of it (R = 3, else R = 1)
//   memory: what a lost object looked like when last seen (docs/EVALUATION.md section 5's "memory of
//         where the ball and goal were last seen"; the discretiser keeps it). memory = 0:
//         the side only (the paper's lost-L/R); 1: unseen since the episode began, or side x
//         last size (the ball's lost states become 2 * sizes + 1, the goal's 2 * 3 + 1);
//         2: the goal also keeps its last orientation (2 * 3 * O + 1).
//   bearing: K > 0 (instead of memory): a lost object's remembered bearing in the robot's
//         frame, dead-reckoned from the robot's own wheel commands since it was last seen
//         (last_seen_tracker.h), cut into K sectors of 180/K degrees on each side, nearest the
//         view first; or unseen since the episode began: 2 K + 1 lost states for each object.
//   walls: with bearing, where the field's edge is along the robot's own axis, from the
//         field pose it infers from the goal's posts (last_seen_tracker.h): none within
//         reach (or the posts not yet seen), near ahead, near behind (W = 3, else W = 1).
//   gate: with bearing, the same states; the dead-reckoned memory takes a sighting only when it
//         agrees with where the memory predicts the object (the innovation within a gate, as a
//         tracking filter's), or when two frames running agree with each other; the posts
//         likewise (last_seen_tracker.h, "Gate"). A misread frame then moves no remembered
//         ball, goal or post, and so no wall bin. It replaces confirm. gate=2 also gates the
//         state itself: the discretiser reports a new state only once two frames running cut
//         to it, so one misread frame neither ends the action nor is acted on. gate=3 is gate=2
//         whose memory also holds what it knows: a sighting that disagrees with a known
//         object's (or the posts') remembered place is taken only once four sightings running
//         agree (last_seen_tracker.h, "Hold"). wary: with gate=3, an object not yet known is
//         taken only once three sightings running agree (last_seen_tracker.h, "Wary"); the same
//         states.
//   push: with bearing, the same states; the dead-reckoned memory moves a remembered ball the
//         robot's own body drives into, as the simulator's ball is pushed and rolls
//         (last_seen_tracker.h, "Push"), instead of leaving it where it was last seen. Off in
//         every preset.
//   keeper: where the other robots' yellow blob (image_features.h; the keeper, issue 29) stands
//         against the ball's line of sight, which a pushed ball follows: none (the ball, the
//         goal or a yellow blob meeting the goal's extent not seen), left of it, on it (the
//         ball's centroid within the blob's extent widened by the ball's radius at the
//         keeper's depth, 3/16 of its width), right of it (K = 4, else K = 1). Only with both
//         the ball and the goal seen (like rel).
//   lines: the field's white lines (field_lines.h) drawn in the simulator's camera: whether one
//         is in view near ahead, in the image's bottom quarter (the floor 20 to 41 ahead of the
//         camera): none, near (L = 2, else L = 1). The field's edge is a line, so a robot sees
//         the edge coming without the goal in view; so are the half-way line, the centre
//         circle and the goal area's, which the other keys tell apart.
// Index = ((((ball_index * G + goal_index) * R + rel) * W + wall) * L + line) * K + keeper, rel = 0
// unless both are seen.
// For the paper layout (P = 3, O = 3, no touching, no relative) that is ball * 29 + goal,
// 11 x 29 = 319, as in the paper. With relative (keeper), indices whose
// rel (keeper) is not 0 while an object is lost name no state (valid() is false, never reported).
//
// Labels: positions L, C, R (P = 3) or LL, L, C, R, RR (P = 5); sizes N, M, F, T;
// orientations Fo, Lo, Ro (O = 3) and strongly turned Lo+, Ro+ (O = 5); rel(L), rel(in),
// rel(R); with memory, lost objects read "unseen", "lost-L,N" (ball, or goal with memory 1)
// or "lost-R,F,Ro" (goal, memory 2); with bearing, "unseen" or "lost-L1" .. "lost-LK" (sector
// 1 within 180/K degrees of straight ahead, K behind); with walls, " wall(ahead)" or " wall(behind)"
// after the rest (nothing for none); with lines, " line(near)" (nothing for none); with keeper, " keeper(L)", " keeper(on)" or " keeper(R)" last
// (nothing for none). For example "ball(C,T) goal(C,F,Fo) rel(in)".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/keeper_layout.h"

namespace vbrl {

// The discretised view in bin numbers (see the label table above for their meaning).
struct BinnedState {
  bool ball_visible = false;
  int ball_pos = 0;     // 0..P-1, left to right
  int ball_size = 0;    // 0 N, 1 M, 2 F, 3 T (touching)
  int ball_lost = 0;    // 0 lost-L, 1 lost-R (when not visible)
  int ball_last_size = -1;  // with `memory`: size when last seen, -1 never seen
  bool goal_visible = false;
  int goal_pos = 0;     // 0..P-1
  int goal_size = 0;    // 0 N, 1 M, 2 F
  int goal_orient = 0;  // 0 Fo, 1 Lo, 2 Ro, 3 Lo+, 4 Ro+
  int goal_lost = 0;
  int goal_last_size = -1;    // with `memory`: size when last seen, -1 never seen
  int goal_last_orient = 0;   // with memory = 2: orientation when last seen
  int ball_sector = -1;       // with bearing: sector of the remembered bearing, -1 never seen
  int goal_sector = -1;
  int rel = 0;          // 0 ball left of the goal's mouth, 1 in it, 2 right of it
  int wall = 0;         // with walls: 0 no edge near (or pose unknown), 1 near ahead, 2 near behind
  int line = 0;         // with lines: 0 no white line near, 1 a line near ahead (field_lines.h)
  int keeper = 0;       // with keeper: 0 none seen, 1 left of the ball's line, 2 on it, 3 right of it
  bool operator==(const BinnedState&) const = default;
};

struct StateLayout {
  int positions = 3;     // image position bins, 3 or 5
  int orientations = 3;  // goal orientation bins, 3 or 5
  bool touching = false; // a fourth ball size T: the ball at the bumper
  bool relative = false; // the ball's image position against the goal's mouth
  int memory = 0;        // lost objects: 0 side only; 1 side x last size, or unseen; 2 also the goal's last orientation
  int bearing = 0;       // lost objects: K > 0 sectors of the dead-reckoned bearing per side (memory must be 0)
  bool walls = false;    // the field's edge near ahead / behind, from the posts' dead-reckoned pose (needs bearing)
  // The dead-reckoned memory (needs bearing) takes a sighting only of an object in view in this
  // frame and the last: a blob a misread frame made up does not move where the object is
  // remembered (nor the posts, and so the pose walls reads). The visible bins are unchanged.
  bool confirm = false;
  bool keeper = false;   // where the keeper stands against the ball's line of sight (K = 4)
  // The field's white lines in view near ahead (L = 2; field_lines.h): a line within the image's
  // bottom quarter, the floor 20 to 41 ahead of the camera. Not with keeper (the other robots
  // would hide lines the geometric camera does not hide).
  bool lines = false;
  // With gate=3: an object not yet known is also taken only once three sightings running agree
  // (last_seen_tracker.h, "Wary"). The bins are unchanged.
  bool wary = false;
  // goalie=K > 0: the goalkeeper's own layout instead (keeper_layout.h: the ball and the shooter
  // in its image at `positions` bins, its place along the goal line in K bins); no other key
  // applies. Its indices are keeper_layout.h's: index() and state() are the shooter's layouts' only.
  int goalie = 0;
  // 1: the dead-reckoned memory (needs bearing; not with confirm, which it replaces) takes a
  // sighting only within the gate around the object's predicted place, or once two frames
  // running agree (last_seen_tracker.h, "Gate"); the posts likewise. The bins are unchanged.
  // 2: also the state: a new one is reported only once two frames running give it (discretiser.h).
  // 3: as 2, and a known object's memory moves only once four sightings running agree.
  int gate = 0;
  // The dead-reckoned memory (needs bearing) moves the remembered ball when the robot's body
  // drives into it (last_seen_tracker.h, "Push"). The bins are unchanged.
  bool push = false;

  static constexpr StateLayout paper() { return {}; }
  static constexpr StateLayout rich() { return {5, 5, true, true}; }
  // "paper", "rich" or "positions=5,orientations=3,touching=1,relative=0,memory=2" (keys optional,
  // starting from paper; also bearing=K, K in 0..7, walls=1, confirm=1, gate=1|2|3 and push=1 with bearing, wary=1 with gate=3, keeper=1, lines=1); throws
  // std::invalid_argument naming the bad part.
  static StateLayout parse(std::string_view spec);
  // positions | orientations << 4 | touching << 8 | relative << 9 | memory << 10 | bearing << 12
  // | walls << 15 | confirm << 16 | keeper << 17 | gate << 18 | push << 20 | lines << 21 | wary << 22; a goalie layout: positions | goalie << 24
  // ("goalie" is positions=5, goalie=5; "goalie=K,positions=P" otherwise).
  // 0 is never a layout.
  std::uint32_t code() const;
  static std::optional<StateLayout> from_code(std::uint32_t code);
  std::string name() const;  // "paper", "rich" or the key=value spec

  int ball_sizes() const { return 3 + int(touching); }
  int ball_lost_states() const { return bearing ? 2 * bearing + 1 : memory ? 2 * ball_sizes() + 1 : 2; }
  int goal_lost_states() const {
    if (bearing) return 2 * bearing + 1;
    return memory == 0 ? 2 : memory == 1 ? 2 * 3 + 1 : 2 * 3 * orientations + 1;
  }
  int ball_states() const { return positions * ball_sizes() + ball_lost_states(); }
  int goal_states() const { return positions * 3 * orientations + goal_lost_states(); }
  int rel_states() const { return relative ? 3 : 1; }
  int wall_states() const { return walls ? 3 : 1; }
  int line_states() const { return lines ? 2 : 1; }
  int keeper_states() const { return keeper ? 4 : 1; }
  int count() const {  // table rows
    return goalie ? keeper_layout().count() : ball_states() * goal_states() * rel_states() * wall_states() * line_states() * keeper_states();
  }
  KeeperLayout keeper_layout() const { return {positions, goalie}; }  // goalie > 0

  int index(const BinnedState& s) const;
  bool valid(long long index) const;         // names a state of this layout
  BinnedState state(int index) const;        // index must be valid
  std::string label(int index) const;        // index must be valid
  std::optional<int> parse_label(std::string_view text) const;

  bool operator==(const StateLayout&) const = default;

 private:
  int ball_lost_index(const BinnedState& s) const;
  int goal_lost_index(const BinnedState& s) const;
  void set_ball_lost(BinnedState& s, int lost) const;
  void set_goal_lost(BinnedState& s, int lost) const;
  std::string lost_text(int side, int last_size, int last_orient, int sector) const;
};

}  // namespace vbrl
