// keeper_eye.h: the goalkeeper's state (issue 29, keeper_layout.h) from what its camera shows
// and from its own slide commands: the ball's and the shooter's blobs cut into image bins, the
// side the ball was last seen on, and where it believes it stands along the goal mouth, dead
// reckoned. The same eye serves the simulated keeper (robot_agent/sim/keeper_body.h, blobs
// from the geometric camera) and any agent whose layout is a goalie layout (discretiser.h:
// real_agent --role keeper, blobs from the colour segmentation of its frames).
//
// Bins: positions are the centroid's fifths (thirds) of the image width, left to right.
// Ball size by the depth its diameter gives: D = 2 sqrt(area / pi) px; a ball of radius r at
// depth z spans D = 2 f r / z, so z = 2 f r / D. Near when z < near_depth, far when z >
// far_depth, medium between. Lost: the side of the image it was last seen on (lost-L before
// it was seen this episode).
// Place: x dead-reckoned from the slide commands since the episode began, starting at start_x
// (the goal's centre, where every episode places the keeper), in K equal bins of the mouth.
// A slide: action a's motor signs (l, r) give (l + r) / 2 of the top speed, + towards the
// keeper's left (+x: it faces -y); one that would take the believed x beyond a post is cut to
// stop there (the keeper stays in its mouth).
//
// Units: pixels (image), field units and seconds (place and slide).
#pragma once

#include "common/action_space.h"
#include "common/camera.h"
#include "common/image_features.h"
#include "common/keeper_layout.h"

namespace vbrl {

struct KeeperEyeConfig {
  double near_depth = 30.0;  // field units: the ball nearer than this is N
  double far_depth = 80.0;   // field units: farther than this is F
  double top_speed = 30.0;   // field units/s: the slide at FF (PhysicsConfig::wheel_speed)
  double start_x = 100.0;    // field units: the believed x at each episode's start (the goal's centre)
};

// The slide a wheel command asks of a keeper, as a fraction of its top speed in [-1, 1] (+ = +x).
double keeper_slide_fraction(WheelCommand command);

class KeeperEye {
 public:
  KeeperEye(const KeeperEyeConfig& config, const KeeperLayout& layout, const CameraConfig& camera);

  void reset();  // a new episode: at start_x, the ball's side forgotten
  // The bins of a view with the remembered side and place (no memory updated).
  KeeperBins bins(const BlobFeatures& ball, const BlobFeatures& shooter) const;
  // The state index of a view; remembers the side the ball is seen on.
  int look(const BlobFeatures& ball, const BlobFeatures& shooter);
  // Dead-reckons dt_s seconds of `command`; returns the slide speed it means, field units/s
  // (+ = +x), already cut at the posts.
  double slide(WheelCommand command, double dt_s);

  double believed_x() const { return believed_x_; }  // field units
  const KeeperLayout& layout() const { return layout_; }

 private:
  int position_bin(double centroid_x_px) const;
  int size_bin(double area_px2) const;
  int place_bin() const;

  KeeperEyeConfig config_;
  KeeperLayout layout_;
  double image_width_px_;
  double focal_px_;
  double believed_x_ = 0;  // field units, dead reckoned
  int ball_lost_ = 0;      // 0 lost-L, 1 lost-R
};

}  // namespace vbrl
