// keeper_body.h: the learning goalkeeper's body (issue 29): what its own camera shows in the
// keeper's states (common/keeper_layout.h), how the server's 9 actions drive its slide, and
// its reward. It drives one FieldRobot of a SimWorld (sim_world.h), placed where the scripted
// keeper stands (keeper_script.h: centre (100, 190), heading 270, its back on the goal line);
// the shooter is the world's robot 0. Used by the keeper trainer (trainer/keeper_learning.h).
//
// Camera: the robots' camera (camera.h) on the keeper's front, with a wide lens: hfov 90 deg
// (f = 160 / tan(45 deg) = 160 px), so from the goal line it sees the whole mouth's width of
// the field in front of it (at depth z, the 2 z wide strip), where the shooter's 36 degrees
// see 0.65 z. The ball is geometric_camera.h's ball blob, occluded by every other robot; the
// shooter is its box's silhouette (scene_projection.h project_robot) as a yellow blob, its
// centroid and area, not cut by the ball (a ball of 6 in front of a box of 16 x 12 moves the
// blob's centroid by under a fifth of the box's width). Seen: at least kMinBlobAreaPx2.
//
// Bins and place: common/keeper_eye.h (the ball's depth from its size, N nearer than
// near_depth, F farther than far_depth; the place dead-reckoned from its own slide commands,
// so a push from the shooter moves it without its knowing).
//
// Actions: action a is (left, right) motor signs (l, r) in {+1, 0, -1} (action_space.h);
// the keeper slides at (l + r) / 2 times the top speed (PhysicsConfig::wheel_speed, 30 field
// units/s), + towards its left (+x: it faces -y), never turning: FF +1, FS and SF +1/2, SS,
// FB and BF 0, SB and BS -1/2, BB -1. So the shooter's forward is the keeper's slide left
// and every action the table holds has one meaning. A command that would take its
// dead-reckoned x beyond a post (x = 75 or 125) is cut to stop there.
//
// Reward: keeper_reward (common/outcome.h).
#pragma once

#include "common/camera.h"
#include "common/image_features.h"
#include "common/keeper_eye.h"
#include "common/keeper_layout.h"
#include "common/outcome.h"
#include "common/pose.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {

struct KeeperBodyConfig {
  CameraConfig camera = [] {
    CameraConfig wide;
    wide.hfov_deg = 90.0;
    return wide;
  }();
  double near_depth = 30.0;  // field units: the ball nearer than this is N
  double far_depth = 80.0;   // field units: farther than this is F
  double top_speed = 30.0;   // field units/s: the slide at FF (PhysicsConfig::wheel_speed)
  KeeperLayout layout;
};

// The slide an action asks for, as a fraction of the top speed in [-1, 1] (+ = +x).
double keeper_slide_fraction(int action);

// What the keeper's camera shows: the ball (occluded by the other robots) and the shooter's blob.
struct KeeperView {
  BlobFeatures ball;
  BlobFeatures shooter;
};
KeeperView keeper_view(const CameraConfig& camera, const SimWorld& world, int keeper_index);

class KeeperBody {
 public:
  explicit KeeperBody(const KeeperBodyConfig& config);

  // A new episode: the dead-reckoned x at the start pose's, the ball's side forgotten.
  void reset() { eye_.reset(); }
  // The keeper's state now (its layout's index); remembers the side the ball is seen on.
  int look(const SimWorld& world, int keeper_index);
  // Sets the keeper's slide for the next primitive from `action` and dead-reckons it.
  void command(SimWorld& world, int keeper_index, int action);
  KeeperBins bins(const KeeperView& view) const { return eye_.bins(view.ball, view.shooter); }  // with the remembered side and place
  double believed_x() const { return eye_.believed_x(); }  // field units
  const KeeperBodyConfig& config() const { return config_; }

 private:
  KeeperBodyConfig config_;
  KeeperEye eye_;
};

}  // namespace vbrl
