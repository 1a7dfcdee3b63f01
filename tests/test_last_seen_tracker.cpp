// test_last_seen_tracker.cpp: the dead-reckoned memory of lost objects against the simulator:
// an object seen once, then carried by the robot's own wheel commands, must stay where the
// simulated world says it is (robot frame); and the bearing layouts' sectors follow it. With
// push, a ball the robot drives into moves in the memory as in the world.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "common/discretiser.h"
#include "common/field.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/sim_world.h"

namespace vbrl {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Where a field point lies in the robot's frame (a forward, b left), field units.
Eigen::Vector2d robot_frame(const RobotPose& r, double x, double y) {
  const double t = r.heading_deg / kDegPerRad, dx = x - r.x, dy = y - r.y;
  return {std::cos(t) * dx + std::sin(t) * dy, -std::sin(t) * dx + std::cos(t) * dy};
}

// Where a tracker that saw `ball` and has not moved keeps it.
Eigen::Vector2d tracker_start(const CameraConfig& camera, const BlobFeatures& ball) {
  LastSeenTracker t(camera, {});
  t.see_ball(ball);
  return t.ball();
}

// The bins a fresh Discretiser in layout `spec` gives after seeing `frames` in turn (no motion).
// The gate tests' scene: the robot at (100, 100) facing the goal, the ball 32 ahead of the
// camera and 5 to the left (truth), a misread frame showing it 52 ahead and 12 to the right, and
// a frame with the ball behind the robot, out of view.
struct MisreadBallScene {
  ImageFeatures truth, misread, out_of_view;
};
MisreadBallScene misread_ball_scene(const CameraConfig& camera) {
  const RobotPose robot{100.0, 100.0, 90.0};
  return {geometric_features(camera, robot, 95.0, 140.0), geometric_features(camera, robot, 112.0, 160.0),
          geometric_features(camera, robot, 100.0, 60.0)};
}

BinnedState binned_after(const CameraConfig& camera, const char* spec, std::initializer_list<const ImageFeatures*> frames) {
  DiscretiserConfig config;
  config.layout = StateLayout::parse(spec);
  Discretiser d(config, camera);
  BinnedState s;
  for (const ImageFeatures* f : frames) s = d.bin(*f, config.layout);
  return s;
}

WheelCommand command(const char* label) { return wheel_command(*parse_action_label(label)); }

// Robot at (100, 100) facing the goal (+y), 100 away; the ball 40 ahead and 5 to the left,
// or straight ahead (in front of the goal's centre, which it then hides symmetrically), or
// behind the robot (out of view).
StartConfig start(double ball_x = 95.0, double ball_y = 140.0) { return {{100.0, 100.0, 90.0}, ball_x, ball_y}; }

TEST(LastSeenTracker, SeenObjectsLandWhereTheWorldHasThem) {
  const CameraConfig camera;
  SimWorld world(PhysicsConfig{});
  world.reset(start());
  LastSeenTracker tracker(camera, {});
  const ImageFeatures f = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y());
  ASSERT_TRUE(f.ball.visible);
  tracker.see_ball(f.ball);
  world.reset(start(100.0, 60.0));  // the goal alone, unoccluded
  const ImageFeatures g = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y());
  ASSERT_TRUE(g.goal.visible && !g.ball.visible);
  tracker.see_goal(g.goal);
  world.reset(start());
  const Eigen::Vector2d ball = robot_frame(world.robot(), world.ball_x(), world.ball_y());
  EXPECT_NEAR(tracker.ball().x(), ball.x(), 1.0);  // the size cue gives the depth to about 2%
  EXPECT_NEAR(tracker.ball().y(), ball.y(), 0.2);
  EXPECT_NEAR(tracker.ball_bearing_deg(), std::atan2(ball.y(), ball.x()) * kDegPerRad, 0.5);
  const Eigen::Vector2d goal = robot_frame(world.robot(), 100.0, 200.0);
  EXPECT_NEAR(tracker.goal().x(), goal.x(), 5.0);
  EXPECT_NEAR(tracker.goal().y(), goal.y(), 0.5);
}

// Part of an object in view: a ball cut by the image edge, or a goal half hidden by a ball in
// front of it, reads far too distant by its size. A known object keeps its remembered
// distance and takes the blob's line of sight; an unknown one is placed at most kMaxDepth away.
TEST(LastSeenTracker, PartlySeenObjectsKeepTheirRememberedDistance) {
  const CameraConfig camera;
  SimWorld world(PhysicsConfig{});
  const auto features = [&](double ball_x, double ball_y) {
    world.reset(start(ball_x, ball_y));
    return geometric_features(camera, world.robot(), ball_x, ball_y);
  };
  // The ball 40 ahead, then 32 from the camera (8 ahead of the centre) and 18.5 degrees to
  // its left: its centre just beyond the 36-degree view's edge, the rest cut at the image's
  // left edge.
  LastSeenTracker tracker(camera, {});
  tracker.see_ball(features(100.0, 140.0).ball);
  const double range = (tracker.ball() - Eigen::Vector2d(camera.forward_offset, 0.0)).norm();
  const double x = 100.0 - 32.0 * std::sin(18.5 / kDegPerRad), y = 108.0 + 32.0 * std::cos(18.5 / kDegPerRad);
  const BlobFeatures cut = features(x, y).ball;
  ASSERT_TRUE(cut.visible);
  ASSERT_LE(cut.min_x_px, 0.5);
  LastSeenTracker fresh(camera, {});
  fresh.see_ball(cut);
  EXPECT_LE(fresh.ball().x(), LastSeenTracker::kMaxDepth + camera.forward_offset);  // the size cue alone, capped
  tracker.see_ball(cut);
  EXPECT_NEAR((tracker.ball() - Eigen::Vector2d(camera.forward_offset, 0.0)).norm(), range, 1e-9);
  EXPECT_GT(tracker.ball_bearing_deg(), 12.0);  // towards the left edge (18 degrees)
  // The goal seen whole, then with a ball 17 ahead of the camera hiding its middle.
  LastSeenTracker goal_tracker(camera, {});
  goal_tracker.see_goal(features(100.0, 60.0).goal);
  const Eigen::Vector2d goal = goal_tracker.goal();
  const ImageFeatures hidden = features(100.0, 125.0);
  ASSERT_TRUE(hidden.goal.visible && hidden.ball.visible);
  LastSeenTracker by_size(camera, {});
  by_size.see_goal(hidden.goal);  // no ball given: the size cue of what is left of the goal
  EXPECT_GT(by_size.goal().x(), 1.5 * goal.x());  // 177 for 100 when written
  goal_tracker.see_goal(hidden.goal, hidden.ball);
  EXPECT_NEAR((goal_tracker.goal() - goal).norm(), 0.0, 1.0);
}

// Spin, pivot, back up: after every primitive the remembered ball is where the world has it.
TEST(LastSeenTracker, OwnMotionCarriesTheMemoryAlong) {
  const CameraConfig camera;
  SimWorld world(PhysicsConfig{});
  world.reset(start());
  LastSeenTracker tracker(camera, {});
  tracker.see_ball(geometric_features(camera, world.robot(), world.ball_x(), world.ball_y()).ball);
  const Eigen::Vector2d error0 = tracker.ball() - robot_frame(world.robot(), world.ball_x(), world.ball_y());
  for (const char* a : {"FB", "FB", "FS", "BB", "SB", "BF", "FF"}) {
    for (int i = 0; i < 10; ++i) {
      world.step(command(a));
      tracker.move(command(a));
    }
    const Eigen::Vector2d truth = robot_frame(world.robot(), world.ball_x(), world.ball_y());
    // The error left is the first sighting's (depth from size), turned with the robot.
    EXPECT_NEAR((tracker.ball() - truth).norm(), error0.norm(), 1e-6) << "after " << a;
  }
}

// Odometry's measured motion (pose.h's motion_between of the world's true poses) carries the
// memory as exactly as the commands do on a true robot, and stays right on a robot whose
// wheels are not what the commands assume (the left one 10% slow, the right 10% fast), where
// the commands' memory drifts.
TEST(LastSeenTracker, MeasuredMotionCarriesTheMemoryWhereTheCommandsDrift) {
  const CameraConfig camera;
  PhysicsConfig uneven;
  uneven.left_wheel_gain = 0.9;
  uneven.right_wheel_gain = 1.1;
  SimWorld world(uneven);
  world.reset(start());
  LastSeenTracker measured(camera, {}), commanded(camera, {});
  const BlobFeatures ball = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y()).ball;
  measured.see_ball(ball);
  commanded.see_ball(ball);
  const Eigen::Vector2d error0 = measured.ball() - robot_frame(world.robot(), world.ball_x(), world.ball_y());
  for (const char* a : {"BB", "BB", "BB", "FB", "SB", "BS"}) {  // backing away curves: the ball is never touched
    for (int i = 0; i < 10; ++i) {
      const RobotPose before = world.robot();
      world.step(command(a));
      measured.move(motion_between(before, world.robot()));
      commanded.move(command(a));
    }
    const Eigen::Vector2d truth = robot_frame(world.robot(), world.ball_x(), world.ball_y());
    EXPECT_NEAR((measured.ball() - truth).norm(), error0.norm(), 1e-6) << "after " << a;
  }
  const Eigen::Vector2d truth = robot_frame(world.robot(), world.ball_x(), world.ball_y());
  EXPECT_GT((commanded.ball() - truth).norm(), error0.norm() + 5.0) << "the commands' memory did not drift: the test shows nothing";
}

TEST(OwnMotion, IsTheStepInTheRobotsFrameAtTheFirstPose) {
  const OwnMotion ahead = motion_between({100, 100, 90}, {100, 110, 90});  // facing +y, 10 along it
  EXPECT_NEAR(ahead.forward, 10.0, 1e-12);
  EXPECT_NEAR(ahead.left, 0.0, 1e-12);
  EXPECT_NEAR(ahead.turn_rad, 0.0, 1e-12);
  const OwnMotion leftwards = motion_between({0, 0, 0}, {0, 5, 0});  // facing +x: +y is its left
  EXPECT_NEAR(leftwards.left, 5.0, 1e-12);
  const OwnMotion wrapped = motion_between({0, 0, 170}, {0, 0, -170});  // 20 degrees left, across +-180
  EXPECT_NEAR(wrapped.turn_rad, 20.0 / kDegPerRad, 1e-12);
}

// A command held for a measured interval (a real camera's frame time) moves the memory as far
// as that many primitives of 1/30 s: one move of 5/30 s equals five primitives.
TEST(LastSeenTracker, AMeasuredIntervalIsThatManyPrimitives) {
  const CameraConfig camera;
  SimWorld world(PhysicsConfig{});
  world.reset(start());
  const BlobFeatures ball = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y()).ball;
  for (const char* a : {"FS", "BF", "FF"}) {
    LastSeenTracker stepped(camera, {}), held(camera, {});
    stepped.see_ball(ball);
    held.see_ball(ball);
    for (int i = 0; i < 5; ++i) stepped.move(command(a));
    held.move(command(a), 5.0 / 30.0);
    EXPECT_NEAR((held.ball() - stepped.ball()).norm(), 0.0, 1e-9) << a;
    EXPECT_GT((held.ball() - tracker_start(camera, ball)).norm(), 1.0) << a << " moved nothing";
  }
}

// The discretiser's bearing sectors follow the robot's spin: the ball and the goal seen
// straight ahead go out of view to the right as the robot spins left, move
// through the right-hand sectors, and come round behind it on the left.
TEST(Discretiser, BearingLayoutsFollowTheRobotsOwnMotion) {
  DiscretiserConfig config;
  config.layout = StateLayout::parse("bearing=3");
  const CameraConfig camera;
  Discretiser d(config, camera);
  SimWorld world(PhysicsConfig{});
  world.reset(start(100.0, 140.0));
  const auto seen = [&] { return config.layout.label(d.index(geometric_features(camera, world.robot(), world.ball_x(), world.ball_y()))); };
  EXPECT_EQ(config.layout.label(d.index(ImageFeatures{})), "ball(unseen) goal(unseen)");
  EXPECT_EQ(seen(), "ball(C,M) goal(C,F,Fo)");  // the ball hides part of the goal: Far by mean height
  // BF (left wheel back, right forward) spins left in place at 7.16 degrees per primitive.
  const auto spin = [&](const char* a, int primitives) {
    for (int i = 0; i < primitives; ++i) {
      world.step(command(a));
      d.move(command(a));
    }
    return seen();
  };
  EXPECT_EQ(spin("BF", 5), "ball(lost-R1) goal(lost-R1)");   // 36 degrees to the right
  EXPECT_EQ(spin("BF", 5), "ball(lost-R2) goal(lost-R2)");   // 72
  EXPECT_EQ(spin("BF", 12), "ball(lost-R3) goal(lost-R3)");  // 158
  EXPECT_EQ(spin("BF", 6), "ball(lost-L3) goal(lost-L3)");   // 201 to the right: behind, on the left
  d.reset();
  EXPECT_EQ(config.layout.label(d.index(ImageFeatures{})), "ball(unseen) goal(unseen)");
}

// Only the configured layout's bearing memory is kept: binning into another bearing layout
// would read every lost object as unseen, so it is refused; the paper's view still works.
TEST(Discretiser, RefusesABearingLayoutItDoesNotTrack) {
  const CameraConfig camera;
  Discretiser paper(DiscretiserConfig{}, camera);
  EXPECT_THROW(paper.bin(ImageFeatures{}, StateLayout::parse("bearing=3")), std::invalid_argument);
  DiscretiserConfig config;
  config.layout = StateLayout::parse("bearing=3");
  Discretiser bearing(config, camera);
  EXPECT_THROW(bearing.bin(ImageFeatures{}, StateLayout::parse("bearing=2")), std::invalid_argument);
  EXPECT_NO_THROW(bearing.bin(ImageFeatures{}, config.layout));
  EXPECT_EQ(StateLayout::paper().label(StateLayout::paper().index(bearing.discretise(ImageFeatures{}))), "ball(lost-L) goal(lost-L)");
}

// The posts of a goal seen whole give the robot's field pose; carried by its own commands
// (a turn away from the goal, then a drive), the pose still follows the world's, though the goal
// is then out of view. Off the goal's centre line, near and far.
TEST(LastSeenTracker, PostsGiveTheFieldPoseAndFollowTheRobot) {
  const CameraConfig camera;
  for (const RobotPose start : {RobotPose{100.0, 100.0, 90.0}, RobotPose{40.0, 60.0, 70.0}, RobotPose{150.0, 120.0, 120.0}}) {
    SimWorld world(PhysicsConfig{});
    world.reset({start, 5.0, 5.0});  // the ball in a corner, out of view
    LastSeenTracker tracker(camera, {});
    EXPECT_FALSE(tracker.posts_known());
    const ImageFeatures f = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y());
    ASSERT_TRUE(f.goal.visible);
    tracker.see_goal(f.goal);
    ASSERT_TRUE(tracker.posts_known());
    const auto expect_pose = [&](const char* when) {
      const RobotPose got = tracker.field_pose(), want = world.robot();
      EXPECT_NEAR(got.x, want.x, 2.0) << when << " from (" << start.x << ", " << start.y << ")";
      EXPECT_NEAR(got.y, want.y, 2.0) << when;
      EXPECT_NEAR(std::remainder(got.heading_deg - want.heading_deg, 360.0), 0.0, 1.0) << when;
    };
    expect_pose("seen");
    for (const char* label : {"FB", "FF"}) {  // turn right, then drive
      for (int i = 0; i < 20; ++i) {
        world.step(command(label));
        tracker.move(command(label));
      }
    }
    expect_pose("moved");
  }
}

// wall(ahead) / wall(behind) in a walls layout: a robot that saw the goal from the centre and
// drove 85 towards it (the goal then too near to be seen whole) has the edge near ahead;
// turned round, near behind; at the centre, none; before the goal has been seen, none.
TEST(LastSeenTracker, WallsLayoutsSayWhereTheFieldsEdgeIsNear) {
  const CameraConfig camera;
  DiscretiserConfig config;
  config.layout = StateLayout::parse("bearing=6,walls=1");
  Discretiser d(config, camera);
  SimWorld world(PhysicsConfig{});
  world.reset({{100.0, 100.0, 90.0}, 5.0, 5.0});  // the ball in a corner, out of view
  const auto wall_after = [&](const char* label, int primitives) {
    for (int i = 0; i < primitives; ++i) {
      world.step(command(label));
      d.move(command(label));
    }
    return d.bin(geometric_features(camera, world.robot(), world.ball_x(), world.ball_y()), config.layout).wall;
  };
  EXPECT_EQ(wall_after("FF", 0), 0);
  EXPECT_EQ(wall_after("FF", 85), 1);  // 1 unit per primitive: 15 short of the goal line
  // Turning in place: 180 degrees at omega = 2 * 30 / 16 rad/s is about 25 primitives.
  EXPECT_EQ(wall_after("FB", 25), 2);
  EXPECT_NEAR(world.robot().y, 185.0, 1.0);
  Discretiser unseen(config, camera);
  EXPECT_EQ(unseen.bin(geometric_features(camera, {100.0, 15.0, 270.0}, 5.0, 5.0), config.layout).wall, 0);
}

// confirm=1: a ball in view for one frame only (a blob a misread frame made up) leaves the
// memory as it was; in view two frames running, the memory takes it. Without confirm, one
// frame is enough. The visible bins are the frame's either way.
TEST(LastSeenTracker, ConfirmLayoutsRememberOnlyAnObjectSeenInTwoFramesRunning) {
  const CameraConfig camera;
  BlobFeatures ball;
  ball.visible = true;
  ball.area_px2 = 400.0;
  ball.centroid_x_px = 60.0;  // left of the image centre
  ball.centroid_y_px = 150.0;
  ball.min_x_px = 49.0;
  ball.max_x_px = 71.0;
  const ImageFeatures seen{ball, {}, {}}, nothing{};
  auto after = [&](const char* spec, std::initializer_list<const ImageFeatures*> frames) { return binned_after(camera, spec, frames); };
  const BinnedState once = after("bearing=6,confirm=1", {&nothing, &seen, &nothing});
  EXPECT_FALSE(once.ball_visible);
  EXPECT_EQ(once.ball_sector, -1);  // never taken into memory: unseen
  const BinnedState twice = after("bearing=6,confirm=1", {&seen, &seen, &nothing});
  EXPECT_GE(twice.ball_sector, 0);
  EXPECT_EQ(after("bearing=6", {&nothing, &seen, &nothing}).ball_sector, twice.ball_sector);
  EXPECT_TRUE(after("bearing=6,confirm=1", {&nothing, &seen}).ball_visible);
}

// gate=1: the real geometric camera's features of the robot at (100, 100) facing the goal with
// the ball 32 ahead of the camera, 5 to the left; a misread frame shows it 52 ahead, 12 to the
// right (13 degrees the other side, 12 units across the line of sight: outside the gate). One
// such frame does not move the gated memory, which still holds the ball on the left once it is
// out of view; the ungated memory takes it and holds it on the right. Two such frames running
// agree with each other, and the gated memory takes them (a ball that really moved).
TEST(LastSeenTracker, GateRefusesOneMisreadFrameAndTakesAConsistentOne) {
  const CameraConfig camera;
  const auto [truth, misread, out_of_view] = misread_ball_scene(camera);
  ASSERT_TRUE(truth.ball.visible && misread.ball.visible && !out_of_view.ball.visible);
  ASSERT_LT(truth.ball.centroid_x_px, camera.image_width_px / 2.0);
  ASSERT_GT(misread.ball.centroid_x_px, camera.image_width_px / 2.0);
  auto after = [&](const char* spec, std::initializer_list<const ImageFeatures*> frames) { return binned_after(camera, spec, frames); };
  const BinnedState once = after("bearing=6,gate=1", {&truth, &truth, &misread, &out_of_view});
  EXPECT_FALSE(once.ball_visible);
  EXPECT_EQ(once.ball_sector, 0);
  EXPECT_EQ(once.ball_lost, int(LostSide::kLeft));
  const BinnedState ungated = after("bearing=6", {&truth, &truth, &misread, &out_of_view});
  EXPECT_EQ(ungated.ball_lost, int(LostSide::kRight));
  const BinnedState twice = after("bearing=6,gate=1", {&truth, &truth, &misread, &misread, &out_of_view});
  EXPECT_EQ(twice.ball_lost, int(LostSide::kRight));
  EXPECT_EQ(twice.ball_sector, ungated.ball_sector);
  // Never seen before: one frame is not taken, two running are.
  EXPECT_EQ(after("bearing=6,gate=1", {&truth, &out_of_view}).ball_sector, -1);
  EXPECT_EQ(after("bearing=6,gate=1", {&truth, &truth, &out_of_view}).ball_lost, int(LostSide::kLeft));
  // The visible bins are the frame's, gate or not.
  EXPECT_EQ(after("bearing=6,gate=1", {&truth, &truth, &misread}), after("bearing=6", {&truth, &truth, &misread}));
}

// gate=1 and the posts: the robot 20 from the back line facing the goal (180 away, whole in
// view: the edge near behind); a misread goal, twice the size (as a rescaled blob, or the goal
// seen from 80 nearer), places no posts, so the wall bin the posts give stays the true goal's;
// two such frames running do place them (and the edge is then 100 behind: none near).
TEST(LastSeenTracker, GatePlacesPostsOnlyFromAGoalSeenConsistently) {
  const CameraConfig camera;
  DiscretiserConfig config;
  config.layout = StateLayout::parse("bearing=6,walls=1,gate=1");
  const ImageFeatures truth = geometric_features(camera, {100.0, 20.0, 90.0}, 5.0, 5.0);
  ASSERT_TRUE(truth.goal.visible && !truth.ball.visible);
  ASSERT_GT(truth.goal.min_x_px, 0.5);
  ASSERT_LT(truth.goal.max_x_px, camera.image_width_px - 0.5);
  const ImageFeatures misread = geometric_features(camera, {100.0, 100.0, 90.0}, 5.0, 5.0);
  ASSERT_TRUE(misread.goal.visible);
  Discretiser once(config, camera);
  DiscretiserConfig plain = config;
  plain.layout = StateLayout::parse("bearing=6,walls=1");
  Discretiser ungated(plain, camera);
  for (const ImageFeatures* f : {&truth, &truth, &misread}) {
    once.bin(*f, config.layout);
    ungated.bin(*f, plain.layout);
  }
  EXPECT_EQ(once.bin(ImageFeatures{}, config.layout).wall, 2);
  EXPECT_EQ(ungated.bin(ImageFeatures{}, plain.layout).wall, 0);
  Discretiser twice(config, camera);
  for (const ImageFeatures* f : {&truth, &truth, &misread, &misread}) twice.bin(*f, config.layout);
  EXPECT_EQ(twice.bin(ImageFeatures{}, config.layout).wall, 0);
}

// gate=3 (hold): a known object's memory moves only once four sightings running agree with
// each other; what is not yet known is taken after two, as with gate=1. The scenes of the two
// gate tests above: a ball remembered on the left, then seen on the right; posts placed from the
// true goal, then a goal twice the size.
TEST(LastSeenTracker, HoldMovesAKnownMemoryOnlyAfterFourSightingsRunningAgree) {
  const CameraConfig camera;
  const auto [truth, misread, out_of_view] = misread_ball_scene(camera);
  auto after = [&](const char* spec, std::initializer_list<const ImageFeatures*> frames) { return binned_after(camera, spec, frames); };
  EXPECT_EQ(after("bearing=6,gate=2", {&truth, &truth, &misread, &misread, &out_of_view}).ball_lost, int(LostSide::kRight));
  EXPECT_EQ(after("bearing=6,gate=3", {&truth, &truth, &misread, &misread, &out_of_view}).ball_lost, int(LostSide::kLeft));
  EXPECT_EQ(after("bearing=6,gate=3", {&truth, &truth, &misread, &misread, &misread, &out_of_view}).ball_lost, int(LostSide::kLeft));
  EXPECT_EQ(after("bearing=6,gate=3", {&truth, &truth, &misread, &misread, &misread, &misread, &out_of_view}).ball_lost,
            int(LostSide::kRight));
  // a run broken by the true sighting starts again
  EXPECT_EQ(after("bearing=6,gate=3", {&truth, &truth, &misread, &misread, &truth, &misread, &misread, &out_of_view}).ball_lost,
            int(LostSide::kLeft));
  // never seen before: two running are taken
  EXPECT_EQ(after("bearing=6,gate=3", {&truth, &truth, &out_of_view}).ball_lost, int(LostSide::kLeft));
  EXPECT_EQ(after("bearing=6,gate=3", {&truth, &out_of_view}).ball_sector, -1);

  const ImageFeatures goal = geometric_features(camera, {100.0, 20.0, 90.0}, 5.0, 5.0);
  const ImageFeatures bigger = geometric_features(camera, {100.0, 100.0, 90.0}, 5.0, 5.0);
  const auto wall_after = [&](int misreads) {
    DiscretiserConfig config;
    config.layout = StateLayout::parse("bearing=6,walls=1,gate=3");
    Discretiser d(config, camera);
    d.bin(goal, config.layout);
    d.bin(goal, config.layout);
    for (int k = 0; k < misreads; ++k) d.bin(bigger, config.layout);
    return d.bin(ImageFeatures{}, config.layout).wall;
  };
  EXPECT_EQ(wall_after(0), 2);  // the back line near behind
  EXPECT_EQ(wall_after(3), 2);
  EXPECT_EQ(wall_after(4), 0);  // the posts moved: 100 behind
}

// wary: an object never seen before is taken only once three sightings running agree (the
// phantom ball two spurious red blobs made up under noise); what is known holds as gate=3's.
TEST(LastSeenTracker, WaryTakesAnObjectNotYetKnownOnlyAfterThreeSightingsRunningAgree) {
  const CameraConfig camera;
  const auto [truth, misread, out_of_view] = misread_ball_scene(camera);
  auto after = [&](const char* spec, std::initializer_list<const ImageFeatures*> frames) { return binned_after(camera, spec, frames); };
  EXPECT_EQ(after("bearing=6,gate=3", {&misread, &misread, &out_of_view}).ball_lost, int(LostSide::kRight));  // two: taken
  EXPECT_EQ(after("bearing=6,gate=3,wary=1", {&misread, &misread, &out_of_view}).ball_sector, -1);             // still unseen
  EXPECT_EQ(after("bearing=6,gate=3,wary=1", {&misread, &misread, &misread, &out_of_view}).ball_lost, int(LostSide::kRight));
  EXPECT_EQ(after("bearing=6,gate=3,wary=1", {&misread, &truth, &misread, &out_of_view}).ball_sector, -1);  // no three agree
  // Known, it holds as gate=3 does: four against it.
  EXPECT_EQ(after("bearing=6,gate=3,wary=1", {&truth, &truth, &truth, &misread, &misread, &misread, &out_of_view}).ball_lost,
            int(LostSide::kLeft));
  EXPECT_EQ(after("bearing=6,gate=3,wary=1", {&truth, &truth, &truth, &misread, &misread, &misread, &misread, &out_of_view}).ball_lost,
            int(LostSide::kRight));
}

// gate=2: the state itself waits for a second frame. The misread frame of the gate test above
// leaves the reported state the true view's; two such frames running make it the misread
// view's (the ball really there). gate=1 reports every frame's state as it comes.
TEST(LastSeenTracker, GateTwoReportsANewStateOnlyWhenTwoFramesRunningGiveIt) {
  const CameraConfig camera;
  const auto [truth, misread, out_of_view] = misread_ball_scene(camera);
  auto states = [&](const char* spec, std::initializer_list<const ImageFeatures*> frames) {
    DiscretiserConfig config;
    config.layout = StateLayout::parse(spec);
    Discretiser d(config, camera);
    std::vector<int> out;
    for (const ImageFeatures* f : frames) out.push_back(d.index(*f));
    return out;
  };
  const std::vector<int> each = states("bearing=6,gate=1", {&truth, &misread, &truth, &misread, &misread});
  ASSERT_NE(each[0], each[1]);  // the misread frame is another state
  EXPECT_EQ(states("bearing=6,gate=2", {&truth, &misread, &truth, &misread, &misread}),
            (std::vector<int>{each[0], each[0], each[0], each[0], each[1]}));
  EXPECT_EQ(states("bearing=6,gate=2", {&misread})[0], each[1]);  // an episode's first frame at once
}

// Push scenes: the robot at (100, 30) facing the goal (+y) drives straight on (FF) for
// `primitives`; the ball `ahead` in front of its centre and `lateral` to its left (-x), in view
// at first, out of view once its bearing from the camera passes the image's 18 degrees. Each
// primitive the memory sees what the camera sees (geometric), then moves with the command, as
// an agent's loop does.
struct PushScene {
  Eigen::Vector2d remembered;  // the memory's ball at the end, robot frame, field units
  Eigen::Vector2d truth;       // the world's ball at the end, robot frame
  Eigen::Vector2d start_ball;  // where the ball stood at the start, in the end's robot frame
  int last_seen = -1;          // the last primitive the ball was in view
  BinnedState pushing_bins, plain_bins;  // the end's bins in bearing=6,walls=1,gate=2 with and without push=1
};

PushScene drive_at_ball(double lateral, double ahead, int primitives) {
  const CameraConfig camera;
  SimWorld world(PhysicsConfig{});
  const StartConfig start_config{{100.0, 30.0, 90.0}, 100.0 - lateral, 30.0 + ahead};
  world.reset(start_config);
  LastSeenTracker tracker(camera, {}, false, PushConfig{.enabled = true});
  DiscretiserConfig pushing, plain;
  pushing.layout = StateLayout::parse("bearing=6,walls=1,gate=2,push=1");
  plain.layout = StateLayout::parse("bearing=6,walls=1,gate=2");
  Discretiser pushing_discretiser(pushing, camera), plain_discretiser(plain, camera);
  PushScene scene;
  const WheelCommand forward = command("FF");
  for (int i = 0; i <= primitives; ++i) {
    const ImageFeatures f = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y());
    if (f.ball.visible) {
      tracker.see_ball(f.ball);
      scene.last_seen = i;
    }
    scene.pushing_bins = pushing_discretiser.bin(f, pushing.layout);
    scene.plain_bins = plain_discretiser.bin(f, plain.layout);
    if (i == primitives) break;
    EXPECT_EQ(world.step(forward), Outcome::kRunning);
    tracker.move(forward);
    pushing_discretiser.move(forward);
    plain_discretiser.move(forward);
  }
  scene.remembered = tracker.ball();
  scene.truth = robot_frame(world.robot(), world.ball_x(), world.ball_y());
  scene.start_ball = robot_frame(world.robot(), start_config.ball_x, start_config.ball_y);
  return scene;
}

// A robot driving into a ball it no longer sees (40 ahead, 7.5 left of its axis: on its front
// face, 8 wide each side, beyond the camera's 18 degrees from 23 ahead on) dribbles it ahead: the
// world's ball bounces off the bumper at 42 units/s and friction brings it back within about
// 1.6 of it (42 / 1.2 (1 - exp(-1.2 t)) - 30 t at its most, t = 0.28 s). The memory does the
// same to its estimate, so after 60 units of pushing it is where the world's ball is within 3
// along the axis (the sighting's depth error, about a unit, shifts the dribble's phase by up to
// the 1.6 the ball leads by) and 3 across: the push is along the axis, so the error across is the
// last sightings', of a ball cut by the image's edge, whose visible part's centroid lies within
// the ball's radius (3) of its centre. Without push the memory keeps the ball where it was last
// seen, now 50 behind the robot's centre.
TEST(LastSeenTracker, PushMovesARememberedBallTheRobotDrivesInto) {
  const PushScene scene = drive_at_ball(7.5, 40.0, 90);
  ASSERT_GT(scene.last_seen, 0);
  ASSERT_LT(scene.last_seen, 30) << "the ball must go out of view before the robot reaches it";
  ASSERT_GT(scene.truth.x(), 60.0 + scene.start_ball.x()) << "the world's ball must have been pushed";
  EXPECT_NEAR(scene.remembered.x(), scene.truth.x(), 3.0);
  EXPECT_NEAR(scene.remembered.y(), scene.truth.y(), 3.0);
  // In the layouts: lost within 30 degrees on the left with push, behind on the left without.
  EXPECT_FALSE(scene.pushing_bins.ball_visible);
  EXPECT_EQ(scene.pushing_bins.ball_lost, int(LostSide::kLeft));
  EXPECT_EQ(scene.pushing_bins.ball_sector, 0);
  EXPECT_EQ(scene.plain_bins.ball_lost, int(LostSide::kLeft));
  EXPECT_EQ(scene.plain_bins.ball_sector, 5);
}

// Without push, the same memory keeps the ball where the robot last saw it, though the world's
// ball was pushed on: within the last (cut) sightings' error, the ball's radius 3 across and the
// size cue's unit along, sqrt(3^2 + 1^2) < 3.2.
TEST(LastSeenTracker, WithoutPushARememberedBallStaysWhereLastSeen) {
  const CameraConfig camera;
  SimWorld world(PhysicsConfig{});
  world.reset({{100.0, 60.0, 90.0}, 92.5, 100.0});
  LastSeenTracker tracker(camera, {});
  for (int i = 0; i < 90; ++i) {
    const ImageFeatures f = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y());
    if (f.ball.visible) tracker.see_ball(f.ball);
    world.step(command("FF"));
    tracker.move(command("FF"));
  }
  EXPECT_GT(world.ball_y(), 160.0);  // pushed on
  EXPECT_NEAR((tracker.ball() - robot_frame(world.robot(), 92.5, 100.0)).norm(), 0.0, 3.2);
}

// Driving past a ball 80 ahead (seen at first) and 16 to the side (the body's half width 8 and the ball's radius 3 leave a
// gap of 5, more than the 3 by which the last, cut, sightings put it nearer the axis) touches
// neither the world's ball nor the remembered one: both stay where it stood (within 3.2, as above).
TEST(LastSeenTracker, PushLeavesABallTheRobotDrivesPast) {
  const PushScene scene = drive_at_ball(16.0, 80.0, 120);
  ASSERT_GE(scene.last_seen, 0);
  EXPECT_NEAR((scene.truth - scene.start_ball).norm(), 0.0, 1e-9);
  EXPECT_NEAR((scene.remembered - scene.start_ball).norm(), 0.0, 3.2);
  EXPECT_EQ(scene.pushing_bins, scene.plain_bins);
}

// With push, an interval held is cut into the same substeps as that many primitives (4 each),
// so it pushes the remembered ball exactly as they do: the ball 25 ahead, the robot driving 15.
// The pushed ball ends at the bumper (10 ahead of the centre) plus its radius, or ahead of it.
TEST(LastSeenTracker, PushOverAHeldIntervalIsThatManyPrimitives) {
  const CameraConfig camera;
  const BlobFeatures ball = geometric_features(camera, {100.0, 100.0, 90.0}, 100.0, 125.0).ball;
  ASSERT_TRUE(ball.visible);
  LastSeenTracker stepped(camera, {}, false, PushConfig{.enabled = true}), held = stepped;
  stepped.see_ball(ball);
  held.see_ball(ball);
  for (int i = 0; i < 15; ++i) stepped.move(command("FF"));
  held.move(command("FF"), 15.0 / 30.0);
  EXPECT_NEAR((held.ball() - stepped.ball()).norm(), 0.0, 1e-9);
  EXPECT_GE(stepped.ball().x(), field::kRobotLength / 2.0 + field::kBallRadius - 1e-9);
}

}  // namespace
}  // namespace vbrl
