// discretiser.h: image features (pixels) -> a discrete state of a layout (state_layout.h), with
// the memory of the side where a lost object was last seen. Used by sim_agent and real_agent
// after either vision mode, and by the agreement test.
//
// Thresholds are fractions of the image size, so they hold at any resolution; the field-unit
// meaning below is for the default camera (camera.h: W = 320, H = 240, f = 492.4 px).
//
// Position (ball and goal): the centroid's third of the width, L / C / R.
//
// Ball size: equivalent diameter D = 2 sqrt(area / pi). A ball of radius r = 3 at depth z
// spans D = 2 f r / z = 2954 / z px, so
//   Near when D > 0.35 W = 112 px:   z < 26.4 (within about 20 of the front bumper),
//   Far  when D < 0.12 W = 38.4 px:  z > 77,
//   Medium between.
// Goal size: mean height h = area / (max_x - min_x). The goal (10 high) at depth z spans
// h = 10 f / z = 4924 / z px, so
//   Near when h > 0.5 H = 120 px:    z < 41,
//   Far  when h < 0.2 H = 48 px:     z > 103,
//   Medium between.
// Goal orientation: compare the mean heights of the leftmost and rightmost fifths of the goal
// blob. The nearer post looks taller, so
//   Lo when left_height > right_height (1 + tau): the left post (x = 75) is nearer, the robot
//      stands on the left of the goal's centre line (x < 100 seen from the field);
//   Ro when right_height > left_height (1 + tau): the robot stands on the right (x > 100);
//   Fo otherwise.
// The fifths sit about 20 from the goal's centre, so at distance D from it and theta off its
// normal they differ in depth by about 40 sin(theta) and their height ratio is about
// 1 + 40 sin(theta) / D: tau = 0.12 turns to Lo / Ro at theta = 10 deg from 60 away,
// 17 deg from 100 away.
//
// Richer layouts (state_layout.h, issue 3's "richer states" track) cut the same features
// finer, with the same thresholds where the paper's bins exist:
//   positions P = 5: fifths of the width (the centre bin closed, as with thirds);
//   touching: ball diameter D > 0.6 W = 192 px, z < 15.4, within about 7 of the bumper;
//   orientations O = 5: Lo+ / Ro+ when the end fifths' heights differ by more than
//      tau_strong = 0.35 (about 30 deg off the goal's normal from 60 away);
//   relative: the ball's centroid left of, inside or right of the goal's mouth, the goal
//      blob's extent less its end fifths (the posts' side of it).
//   keeper: with the ball and the goal in view and a yellow blob (the other robots) whose
//      extent meets the goal's, the blob left of the ball's centroid, on it, or right of it.
//      A pushed ball rolls along the robot's line of sight to it, so "on" is a shot into the
//      keeper and "left"/"right" a shot past it; the blob's extent is widened on each side by
//      the ball's radius over the keeper's width (3/16) before the test.
//
// Goalie layouts (state_layout.h goalie=K, the keeper's own states, keeper_layout.h): the
// keeper's eye (keeper_eye.h) reads the ball and the other robots' yellow blob (the shooter)
// and dead-reckons its place from the commands move() is given; index() is its state.
//
// Lost sides: when an object is not visible its sub-state is lost-L if it was last seen with
// centroid_x < W/2, else lost-R. An object never seen since reset() is lost-L (an arbitrary
// but fixed choice, so the first state of an episode is reproducible). Layouts with bearing
// instead take the side and sector of the bearing that the LastSeenTracker remembers, carried
// along by the robot's own motion (move(), called once per primitive with the command sent).
// The tracker runs only when config.layout has bearing (the layout index() cuts into). With
// gate it takes only sightings that agree with its prediction or with each other over frames
// (last_seen_tracker.h, "Gate"); bin() is the frame's. With push it moves a remembered ball the
// robot's body drives into (last_seen_tracker.h, "Push"). With gate=3 a known object's memory
// moves only once four sightings running agree (last_seen_tracker.h, "Hold"). With gate=2 or 3,
// index() also holds the state it last reported until two frames running give the same other
// state: a misread frame is not acted on, nor does it end the action that runs (the repeater's
// state change); every true change comes one primitive (1/30 s) late.
//
// Walls (layouts with walls): from the field pose the tracker infers from the goal's posts,
// the distance along the robot's axis to the field's edge, ahead and behind (the centre leaving
// the field ends the episode). wall(ahead) when the edge ahead is nearer than wall_near_units
// (30: one second of driving at full speed) and nearer than the one behind, wall(behind)
// likewise, else none; none too until the posts have been seen. Over seeds 1-6 of the rich
// preset, 30 and 20 gave the same mean at d = 1 searched (67.7%); 30's learned tables scored
// more (48.0% against 45.6%) and its searched ones spread less (64.0-74.0% against 52.7-79.3%).
#pragma once

#include "common/camera.h"
#include "common/image_features.h"
#include "common/keeper_eye.h"
#include "common/last_seen_tracker.h"
#include "common/state_layout.h"

#include <optional>

namespace vbrl {

// The ball's radius over the keeper's width seen face on (field.h: 3 / 16), the margin of "on
// the ball's line" in the keeper bin.
inline constexpr double kBallOverKeeperWidth = 3.0 / 16.0;

// The bin numbers of BinnedState's sizes, orientations and lost sides, by name.
enum class ImageSize { kNear = 0, kMedium = 1, kFar = 2 };    // N (large blob) .. F (small)
enum class GoalOrient { kFront = 0, kLeft = 1, kRight = 2 };   // Fo, Lo, Ro
enum class LostSide { kLeft = 0, kRight = 1 };                 // side where it was last seen

// The discretiser's thresholds; the defaults are the values run (derivations above).
struct DiscretiserConfig {
  double ball_near_diameter_frac = 0.35;  // of W: Near above
  double ball_far_diameter_frac = 0.12;   // of W: Far below
  double goal_near_height_frac = 0.5;     // of H: Near above
  double goal_far_height_frac = 0.2;      // of H: Far below
  double orientation_tau = 0.12;          // relative height difference of the end fifths
  double ball_touch_diameter_frac = 0.6;  // of W: T above (layouts with `touching`)
  double orientation_tau_strong = 0.35;   // Lo+ / Ro+ above (layouts with 5 orientations)
  double wall_near_units = 30.0;          // field units: an edge nearer than this along the axis is near
  StateLayout layout = StateLayout::paper();  // the bins index() cuts the view into
  OdometryConfig odometry;  // the robot's wheel kinematics, for layouts with bearing
  KeeperEyeConfig keeper_eye;  // depths and slide, for goalie layouts
};

class Discretiser {
 public:
  Discretiser(const DiscretiserConfig& config, const CameraConfig& camera);

  // The state index in config.layout; updates the lost-side memory. With gate=2, the state
  // last reported until two frames running give the same new one.
  int index(const ImageFeatures& features) {
    if (keeper_eye_) return keeper_eye_->look(features.ball, features.robots);
    const int seen = config_.layout.index(bin(features, config_.layout));
    return config_.layout.gate >= 2 ? settled(seen) : seen;
  }
  // The paper's 319-state view of the same features, as the bins of its state index (the bins
  // that index ignores left at their defaults); updates the lost-side memory.
  BinnedState discretise(const ImageFeatures& features);
  // The features cut into `layout`'s bins; a layout with bearing must be config.layout's (only
  // that one's dead-reckoned memory is kept), and a goalie layout has no such bins, else
  // std::invalid_argument.
  BinnedState bin(const ImageFeatures& features, const StateLayout& layout);
  void reset();  // forget where objects were last seen
  // Own motion, one primitive or dt_s seconds of `command`; only layouts with bearing keep the
  // dead-reckoned memory.
  void move(WheelCommand command) { move(command, config_.odometry.primitive_s); }
  void move(WheelCommand command, double dt_s) {
    if (config_.layout.bearing) tracker_.move(command, dt_s);
    if (keeper_eye_) keeper_eye_->slide(command, dt_s);
  }
  // Own motion as measured (odometry, field units), in place of a command's; a goalie layout's
  // place still follows `command`, held dt_s seconds (absent: one primitive), as its eye
  // reckons the slide the command asked for.
  void move(const OwnMotion& measured, WheelCommand command, std::optional<double> dt_s) {
    if (config_.layout.bearing) tracker_.move(measured, dt_s.value_or(config_.odometry.primitive_s));
    if (keeper_eye_) keeper_eye_->slide(command, dt_s.value_or(config_.odometry.primitive_s));
  }
  bool goalie() const { return keeper_eye_.has_value(); }  // config.layout is a goalie layout

 private:
  int position(const BlobFeatures& blob, int bins) const;
  int ball_size(const BlobFeatures& ball, bool touching) const;
  int goal_size(const BlobFeatures& goal) const;
  int goal_orientation(const BlobFeatures& goal, int bins) const;
  int relative(const BlobFeatures& ball, const BlobFeatures& goal) const;
  int keeper(const BlobFeatures& ball, const BlobFeatures& goal, const BlobFeatures& robots) const;
  LostSide side_of(const BlobFeatures& blob) const;
  static void bearing_sector(double bearing_deg, int sectors, int& side, int& sector);
  int wall() const;
  int settled(int seen);  // gate >= 2: the reported state after a frame that cut to `seen`

  DiscretiserConfig config_;
  double width_px_;
  double height_px_;
  LostSide ball_last_side_ = LostSide::kLeft;
  LostSide goal_last_side_ = LostSide::kLeft;
  int ball_last_size_ = -1;   // -1: not seen since reset()
  int goal_last_size_ = -1;
  int goal_last_orient_ = 0;
  // Whether each object was in view in the last frame bin() read (layouts with confirm).
  bool ball_in_view_last_ = false, goal_in_view_last_ = false;
  LastSeenTracker tracker_;
  // gate=2: the state last reported (-1: none since reset()) and the new one the last frame
  // gave (-1: none waiting).
  int reported_ = -1, waiting_ = -1;
  std::optional<KeeperEye> keeper_eye_;  // goalie layouts only
};

}  // namespace vbrl
