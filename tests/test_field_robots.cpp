// test_field_robots.cpp: several robots on one field (issue 29): other robots hide the ball
// and the goal in both vision modes, and the modes still agree; robots push each other and
// never overlap; the scripted keeper blocks a shot, follows the ball within its speed
// bound, and is deterministic under a seed.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/camera.h"
#include "common/discretiser.h"
#include "common/field.h"
#include "common/random_draws.h"
#include "common/start_sampler.h"
#include "common/vision/blob_detector.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/keeper_script.h"
#include "robot_agent/sim/sim_body.h"
#include "robot_agent/sim/sim_world.h"
#include "common/scene_projection.h"

namespace vbrl {
namespace {

const CameraConfig kCamera;

struct BothModes {
  ImageFeatures geometric, rendered;
};

BothModes see(const RobotPose& camera_robot, double ball_x, double ball_y, const std::vector<RobotPose>& others) {
  CameraRenderer renderer(kCamera);
  BlobDetector detector;
  return {geometric_features(kCamera, camera_robot, ball_x, ball_y, others),
          detector.detect(renderer.render(camera_robot, ball_x, ball_y, others))};
}

// The robot at (100, 60) looks along +y at the ball at (100, 120) and the goal beyond.
const RobotPose kLooker{100.0, 60.0, 90.0};

TEST(FieldRobots, ARobotBetweenCameraAndBallHidesItInBothModes) {
  const BothModes open = see(kLooker, 100.0, 120.0, {});
  ASSERT_TRUE(open.geometric.ball.visible);
  ASSERT_TRUE(open.rendered.ball.visible);
  // Sideways (20 across x) at y = 90, covering x in [90, 110]: the whole ball and goal centre.
  const BothModes hidden = see(kLooker, 100.0, 120.0, {{100.0, 90.0, 0.0}});
  EXPECT_FALSE(hidden.geometric.ball.visible);
  EXPECT_FALSE(hidden.rendered.ball.visible);
  EXPECT_LT(hidden.geometric.goal.area_px2, open.geometric.goal.area_px2);
  EXPECT_NEAR(hidden.rendered.goal.area_px2, hidden.geometric.goal.area_px2, 0.01 * open.geometric.goal.area_px2);
}

TEST(FieldRobots, ARobotCoveringHalfTheBallCutsItAtTheImageCentre) {
  const BothModes open = see(kLooker, 100.0, 120.0, {});
  // Right edge at x = 100, straight ahead of the camera: image column W/2.
  const BothModes half = see(kLooker, 100.0, 120.0, {{90.0, 90.0, 0.0}});
  for (const ImageFeatures* f : {&half.geometric, &half.rendered}) {
    ASSERT_TRUE(f->ball.visible);
    EXPECT_NEAR(f->ball.area_px2, 0.5 * open.geometric.ball.area_px2, 0.05 * open.geometric.ball.area_px2);
    EXPECT_NEAR(f->ball.min_x_px, 0.5 * kCamera.image_width_px, 1.0);
    EXPECT_GT(f->ball.centroid_x_px, 0.5 * kCamera.image_width_px);
  }
  EXPECT_NEAR(half.rendered.ball.area_px2, half.geometric.ball.area_px2, 20.0);
  EXPECT_NEAR(half.rendered.ball.centroid_x_px, half.geometric.ball.centroid_x_px, 1.0);
  EXPECT_NEAR(half.rendered.goal.min_x_px, half.geometric.goal.min_x_px, 1.0);
  EXPECT_NEAR(half.rendered.goal.max_x_px, half.geometric.goal.max_x_px, 1.0);
}

TEST(FieldRobots, ARobotBehindTheBallDoesNotHideIt) {
  const BothModes open = see(kLooker, 100.0, 120.0, {});
  const BothModes behind = see(kLooker, 100.0, 120.0, {{100.0, 150.0, 0.0}});
  EXPECT_DOUBLE_EQ(behind.geometric.ball.area_px2, open.geometric.ball.area_px2);
  EXPECT_NEAR(behind.rendered.ball.area_px2, open.rendered.ball.area_px2, 0.0);
  EXPECT_LT(behind.geometric.goal.area_px2, 0.5 * open.geometric.goal.area_px2);  // it hides the goal
}

TEST(FieldRobots, NoOtherRobotGivesTodaysFeatures) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const RobotPose pose{uniform_draw(rng, 0.0, 200.0), uniform_draw(rng, 0.0, 200.0), uniform_draw(rng, 0.0, 360.0)};
    const double bx = uniform_draw(rng, 0.0, 200.0), by = uniform_draw(rng, 0.0, 200.0);
    const ImageFeatures a = geometric_features(kCamera, pose, bx, by);
    const ImageFeatures b = geometric_features(kCamera, pose, bx, by, {});
    EXPECT_EQ(a.ball.area_px2, b.ball.area_px2);
    EXPECT_EQ(a.goal.area_px2, b.goal.area_px2);
  }
}

// Distance from a point to a box's footprint, field units (0 inside).
double distance_to_box(const RobotPose& box, double x, double y) {
  const double t = box.heading_deg * std::numbers::pi / 180.0;
  const double lx = std::cos(t) * (x - box.x) + std::sin(t) * (y - box.y);
  const double ly = -std::sin(t) * (x - box.x) + std::cos(t) * (y - box.y);
  return std::hypot(std::max(0.0, std::abs(lx) - field::kRobotLength / 2), std::max(0.0, std::abs(ly) - field::kRobotWidth / 2));
}

// The largest depth two boxes overlap by along any of their edge normals (negative: apart).
double box_overlap(const RobotPose& a, const RobotPose& b) {
  const double ta = a.heading_deg * std::numbers::pi / 180.0, tb = b.heading_deg * std::numbers::pi / 180.0;
  const double axes[4][2] = {{std::cos(ta), std::sin(ta)}, {-std::sin(ta), std::cos(ta)}, {std::cos(tb), std::sin(tb)}, {-std::sin(tb), std::cos(tb)}};
  auto radius = [](double t, const double* ax) {
    return field::kRobotLength / 2 * std::abs(std::cos(t) * ax[0] + std::sin(t) * ax[1]) +
           field::kRobotWidth / 2 * std::abs(-std::sin(t) * ax[0] + std::cos(t) * ax[1]);
  };
  double least = 1e9;
  for (const auto& ax : axes) {
    const double d = std::abs((b.x - a.x) * ax[0] + (b.y - a.y) * ax[1]);
    least = std::min(least, radius(ta, ax) + radius(tb, ax) - d);
  }
  return least;
}

// A scene with another robot on the field: the camera robot, the ball, the other robot.
struct CrowdedScene {
  RobotPose camera;
  double ball_x, ball_y;
  RobotPose other;
};

// Whether the scene is one the field allows: the camera robot on the field, the other robot
// clear of it and of the ball, and in front of the goal (a body inside the field).
bool allowed(const CrowdedScene& s) {
  if (std::min(s.camera.x, s.camera.y) < 10.0 || std::max(s.camera.x, s.camera.y) > 190.0) return false;
  if (box_overlap(s.camera, s.other) > -1.0) return false;
  if (distance_to_box(s.other, s.ball_x, s.ball_y) < field::kBallRadius) return false;
  const double t = s.other.heading_deg * std::numbers::pi / 180.0;
  const double reach_y = field::kRobotLength / 2 * std::abs(std::sin(t)) + field::kRobotWidth / 2 * std::abs(std::cos(t));
  return s.other.y + reach_y <= field::kGoalLineY + 1e-9;
}

// The other robot on the camera-ball line, at a fraction along (0: the camera, 1: the ball,
// beyond 1 behind it) and across it (field units, to the left).
RobotPose on_the_line(const CrowdedScene& s, double along, double across, double heading_deg) {
  const double dx = s.ball_x - s.camera.x, dy = s.ball_y - s.camera.y, len = std::hypot(dx, dy);
  return {s.camera.x + along * dx - across * dy / len, s.camera.y + along * dy + across * dx / len, heading_deg};
}

// The hard case: the camera robot behind the ball looking at it and the goal, the other
// robot on the camera-ball segment half the time (it hides the ball), anywhere in front
// otherwise (it mostly cuts the goal).
CrowdedScene robot_in_the_way(std::mt19937_64& rng) {
  auto u = [&](double a, double b) { return uniform_draw(rng, a, b); };
  for (;;) {
    CrowdedScene s;
    s.ball_x = u(20.0, 180.0);
    s.ball_y = u(60.0, 195.0);
    const double back = u(30.0, 120.0), side = u(-60.0, 60.0) * std::numbers::pi / 180.0;
    const double to_goal = std::atan2(field::kGoalLineY - s.ball_y, field::kGoalCentreX - s.ball_x);
    s.camera = {s.ball_x - back * std::cos(to_goal + side), s.ball_y - back * std::sin(to_goal + side), 0.0};
    s.camera.heading_deg = std::atan2(s.ball_y - s.camera.y, s.ball_x - s.camera.x) * 180.0 / std::numbers::pi + u(-15.0, 15.0);
    const bool between = u(0.0, 1.0) < 0.5;
    s.other = on_the_line(s, between ? u(0.2, 0.9) : u(0.3, 1.8), between ? u(-12.0, 12.0) : u(-60.0, 60.0), u(0.0, 360.0));
    if (allowed(s)) return s;
  }
}

// The field as play leaves it: camera robot, ball and other robot uniform on the field,
// headings uniform (like the d = 1 starts), the other robot at least clear of both.
CrowdedScene anywhere(std::mt19937_64& rng) {
  auto pos = [&] { return uniform_draw(rng, 0.0, field::kSide); };
  for (;;) {
    CrowdedScene s{{pos(), pos(), uniform_draw(rng, 0.0, 360.0)}, pos(), pos(), {pos(), pos(), uniform_draw(rng, 0.0, 360.0)}};
    if (std::hypot(s.camera.x - s.ball_x, s.camera.y - s.ball_y) >= 20.0 && allowed(s)) return s;
  }
}

// The match: the camera robot behind the ball facing the goal (near_goal_scene of
// test_vision_agreement), the other robot the keeper on its line, anywhere along the mouth.
CrowdedScene facing_a_keeper(std::mt19937_64& rng) {
  auto u = [&](double a, double b) { return uniform_draw(rng, a, b); };
  const double deg = std::numbers::pi / 180.0;
  for (;;) {
    CrowdedScene s;
    const double ball_dir = (-90.0 + 60.0 * u(-1.0, 1.0)) * deg;
    const double d = u(25.0, 150.0);
    s.ball_x = field::kGoalCentreX + d * std::cos(ball_dir);
    s.ball_y = field::kGoalLineY + d * std::sin(ball_dir);
    const double robot_dir = ball_dir + 30.0 * deg * u(-1.0, 1.0);
    const double g = u(20.0, 60.0);
    s.camera = {s.ball_x + g * std::cos(robot_dir), s.ball_y + g * std::sin(robot_dir), robot_dir / deg + 180.0 + 20.0 * u(-1.0, 1.0)};
    s.other = {u(field::kGoalLeftPostX, field::kGoalRightPostX), keeper_start_pose().y, keeper_start_pose().heading_deg};
    if (allowed(s)) return s;
  }
}

// Odd frames anywhere, even ones facing a keeper, as test_vision_agreement mixes uniform
// and near-goal scenes.
CrowdedScene on_the_field(std::mt19937_64& rng, int frame) { return frame % 2 ? anywhere(rng) : facing_a_keeper(rng); }
CrowdedScene always_in_the_way(std::mt19937_64& rng, int) { return robot_in_the_way(rng); }

// How the two modes compare over a set of scenes.
struct Agreement {
  int frames = 0, agree = 0, occluded = 0;
  int agree_alone = 0;  // the same scenes with the other robot taken off the field
  double worst_goal_centroid_alone = 0.0;
  double worst_area_over_bound = 0.0;  // either blob
  double ratio_alone() const { return double(agree_alone) / frames; }
  double worst_ball_centroid = 0.0, worst_goal_centroid = 0.0;  // pixels, blobs of 100 px^2 or more
  double ratio() const { return double(agree) / frames; }
};

Agreement compare_modes(CrowdedScene (*scene)(std::mt19937_64&, int), int frames, std::uint64_t seed) {
  CameraRenderer renderer(kCamera);
  BlobDetector detector;
  Discretiser render_discretiser({}, kCamera), geometric_discretiser({}, kCamera);
  std::mt19937_64 rng(seed);
  Agreement r;
  // The centroid error beyond what the area error explains: pixels the modes disagree on
  // lie at most the extent away from the centroid, so an area error da moves it by up to
  // da * extent / area (a goal cut in two pieces far apart by a robot has a long lever).
  auto centroid_error = [](const BlobFeatures& d, const BlobFeatures& g) {
    if (!d.visible || !g.visible || g.area_px2 < 100.0) return 0.0;
    const double lever = std::abs(d.area_px2 - g.area_px2) * (g.max_x_px - g.min_x_px) / g.area_px2;
    return std::max(std::abs(d.centroid_x_px - g.centroid_x_px) - lever, std::abs(d.centroid_y_px - g.centroid_y_px));
  };
  auto area_error = [](const BlobFeatures& d, const BlobFeatures& g) {  // over its bound, as test_vision_agreement
    if (!d.visible || !g.visible || g.area_px2 < 100.0) return 0.0;
    const double extent = g.max_x_px - g.min_x_px;
    return std::abs(d.area_px2 - g.area_px2) / (extent + g.area_px2 / extent);
  };
  for (r.frames = 0; r.frames < frames; ++r.frames) {
    const CrowdedScene s = scene(rng, r.frames);
    const std::vector<RobotPose> others{s.other};
    const ImageFeatures geometric = geometric_features(kCamera, s.camera, s.ball_x, s.ball_y, others);
    const ImageFeatures alone = geometric_features(kCamera, s.camera, s.ball_x, s.ball_y);
    const ImageFeatures detected = detector.detect(renderer.render(s.camera, s.ball_x, s.ball_y, others));
    r.occluded += geometric.ball.area_px2 != alone.ball.area_px2 || geometric.goal.area_px2 != alone.goal.area_px2;
    render_discretiser.reset();  // every frame on its own
    geometric_discretiser.reset();
    const BinnedState a = render_discretiser.discretise(detected), b = geometric_discretiser.discretise(geometric);
    r.agree += a == b;
    render_discretiser.reset();
    geometric_discretiser.reset();
    const ImageFeatures detected_alone = detector.detect(renderer.render(s.camera, s.ball_x, s.ball_y));
    r.agree_alone += render_discretiser.discretise(detected_alone) == geometric_discretiser.discretise(alone);
    r.worst_goal_centroid_alone = std::max(r.worst_goal_centroid_alone, centroid_error(detected_alone.goal, alone.goal));
    if (!(a == b)) {
      std::printf("  differ: camera (%.2f, %.2f, %.2f) ball (%.2f, %.2f) other (%.2f, %.2f, %.2f): render %s, geometric %s\n",
                  s.camera.x, s.camera.y, s.camera.heading_deg, s.ball_x, s.ball_y, s.other.x, s.other.y, s.other.heading_deg,
                  StateLayout::paper().label(StateLayout::paper().index(a)).c_str(),
                  StateLayout::paper().label(StateLayout::paper().index(b)).c_str());
    }
    r.worst_ball_centroid = std::max(r.worst_ball_centroid, centroid_error(detected.ball, geometric.ball));
    r.worst_area_over_bound = std::max({r.worst_area_over_bound, area_error(detected.ball, geometric.ball), area_error(detected.goal, geometric.goal)});
    r.worst_goal_centroid = std::max(r.worst_goal_centroid, centroid_error(detected.goal, geometric.goal));
  }
  std::printf("agreement %d / %d = %.4f (without the other robot %.4f), the other robot hides something in %d frames; "
              "worst centroid error ball %.3f goal %.3f px (without %.3f), worst area error %.2f of its bound\n", r.agree, r.frames, r.ratio(), double(r.agree_alone) / r.frames,
              r.occluded, r.worst_ball_centroid, r.worst_goal_centroid, r.worst_goal_centroid_alone, r.worst_area_over_bound);
  return r;
}

// The figure of test_vision_agreement with another robot on the field, and the same scenes
// without it: the robot must not cost agreement.
TEST(FieldRobots, TheTwoModesAgreeWithAnotherRobotOnTheField) {
  const Agreement r = compare_modes(on_the_field, 4000, 20261224);
  EXPECT_GE(r.ratio(), 0.99);
  EXPECT_GE(r.ratio(), r.ratio_alone() - 0.005);
  EXPECT_GE(r.occluded, r.frames / 4);  // the scenes do exercise occlusion
  EXPECT_LE(r.worst_area_over_bound, 1.0);
  EXPECT_LE(r.worst_ball_centroid, 1.0);
  EXPECT_LE(r.worst_goal_centroid, 2.5);  // test_vision_agreement's 2, and a robot's edge besides the ball's slivers
}

// Harder scenes: the camera robot behind the ball facing the goal, the other robot in the
// way in every frame. Their goals are often cut or seen at a slant, so the end fifths'
// height ratio lands near the orientation threshold (12 %) more often and quantisation
// flips more states, with or without the robot: the robot must not cost agreement here
// either.
TEST(FieldRobots, TheTwoModesAgreeWithARobotInTheWay) {
  const Agreement r = compare_modes(always_in_the_way, 3000, 20261225);
  EXPECT_GE(r.ratio(), 0.975);
  EXPECT_GE(r.ratio(), r.ratio_alone() - 0.005);
  EXPECT_GE(r.occluded, r.frames / 2);
  EXPECT_LE(r.worst_area_over_bound, 1.0);
  EXPECT_LE(r.worst_ball_centroid, 1.0);
  EXPECT_LE(r.worst_goal_centroid, 2.5);
}

FieldRobot standing_robot(const RobotPose& pose, int agent_id) {
  FieldRobot r;
  r.agent_id = agent_id;
  r.pose = pose;
  return r;
}

constexpr WheelCommand kForward{MotorCommand::kForward, MotorCommand::kForward};
constexpr WheelCommand kStop{MotorCommand::kStop, MotorCommand::kStop};

TEST(FieldRobots, ADrivingRobotPushesAStandingOneAndNeverOverlapsIt) {
  SimWorld world;
  world.reset({{100.0, 60.0, 90.0}, 20.0, 20.0});
  const int other = world.add_robot(standing_robot({100.0, 85.0, 90.0}, 2));
  for (int i = 0; i < 60; ++i) {
    world.step(kForward);
    EXPECT_LE(box_overlap(world.robot(), world.other(other).pose), 1e-9) << "primitive " << i;
  }
  // 5 free, then 55 pushing at half speed (one field unit per primitive free): about 30 ahead.
  EXPECT_NEAR(world.other(other).pose.y, 85.0 + 0.5 * 55.0, 1.0);
  EXPECT_NEAR(world.robot().y - world.other(other).pose.y, -field::kRobotLength, 1e-6);
}

TEST(FieldRobots, TwoRobotsDrivingIntoEachOtherStall) {
  SimWorld world;
  world.reset({{100.0, 60.0, 90.0}, 20.0, 20.0});
  const int other = world.add_robot(standing_robot({100.0, 90.0, 270.0}, 2));
  world.other(other).wheels = kForward;
  for (int i = 0; i < 60; ++i) {
    world.step(kForward);
    EXPECT_LE(box_overlap(world.robot(), world.other(other).pose), 1e-9);
  }
  EXPECT_NEAR(world.robot().y, 65.0, 0.3);
  EXPECT_NEAR(world.other(other).pose.y, 85.0, 0.3);
}

// The learner drives straight up the field at x into a ball lying 50 ahead and stops
// after the kick (the ball leaves at 42 and rolls 35, over the goal line); returns the
// outcome, with a keeper of the given level if any.
Outcome shoot(double x, std::optional<KeeperLevel> keeper) {
  SimWorld world;
  world.reset({{x, 120.0, 90.0}, x, 170.0});
  std::optional<KeeperScript> script;
  int index = 0;
  if (keeper) {
    script.emplace(*keeper, PhysicsConfig{});
    index = script->join(world, 2);
  }
  Outcome outcome = Outcome::kRunning;
  for (int i = 0; i < 400 && outcome == Outcome::kRunning; ++i) {
    if (script) script->command(world, index);
    outcome = world.step(world.robot().y < 158.0 ? kForward : kStop);
  }
  return outcome;
}

TEST(FieldRobots, TheKeeperStartsOnTheGoalLineCentreFacingTheField) {
  const RobotPose k = keeper_start_pose();
  EXPECT_EQ(k.x, field::kGoalCentreX);
  EXPECT_EQ(k.y + field::kRobotLength / 2.0, field::kGoalLineY);  // its back on the line
  EXPECT_EQ(k.heading_deg, 270.0);                                  // towards -y, the field
}

TEST(FieldRobots, TheStillKeeperBlocksAStraightShot) {
  ASSERT_EQ(shoot(100.0, std::nullopt), Outcome::kGoal);
  EXPECT_NE(shoot(100.0, KeeperLevel{0.0}), Outcome::kGoal);
}

TEST(FieldRobots, OnlyAFollowingKeeperBlocksAShotBesideIt) {
  ASSERT_EQ(shoot(117.0, std::nullopt), Outcome::kGoal);
  EXPECT_EQ(shoot(117.0, KeeperLevel{0.0}), Outcome::kGoal);
  EXPECT_NE(shoot(117.0, KeeperLevel{1.0}), Outcome::kGoal);
}

TEST(FieldRobots, TheKeeperFollowsTheBallAtItsSpeedBound) {
  for (double v : {0.25, 0.5, 1.0}) {
    SimWorld world;
    world.reset({{100.0, 20.0, 90.0}, 40.0, 100.0});  // ball far left of the mouth: target x = 75
    const KeeperScript script(KeeperLevel{v}, PhysicsConfig{});
    const int index = script.join(world, 2);
    double previous = world.other(index).pose.x;
    int primitives_to_post = 0;
    for (int i = 0; i < 200; ++i) {
      script.command(world, index);
      world.step(kStop);
      const double x = world.other(index).pose.x;
      EXPECT_LE(std::abs(x - previous), v + 1e-9) << "v " << v;  // v * 30 units/s * 1/30 s
      if (x > field::kGoalLeftPostX + 1e-9) primitives_to_post = i + 2;  // it arrives on the next
      previous = x;
    }
    EXPECT_NEAR(world.other(index).pose.x, field::kGoalLeftPostX, 1e-9);
    EXPECT_EQ(primitives_to_post, int(std::ceil(25.0 / v - 1e-9)));  // 25 units at v per primitive
    EXPECT_NEAR(world.other(index).pose.y, keeper_start_pose().y, 1e-9);
  }
}

// One seeded episode against a keeper: a start from the sampler, random actions, the
// keeper's and the ball's path.
std::vector<double> seeded_episode(KeeperLevel level, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  SimWorld world;
  world.reset(sample_start(0.5, rng));
  const KeeperScript script(level, PhysicsConfig{});
  const int index = script.join(world, 2);
  std::vector<double> path;
  for (int i = 0; i < 300 && world.outcome() == Outcome::kRunning; ++i) {
    script.command(world, index);
    world.step(wheel_command(index_draw(rng, kNumActions)));
    const RobotPose& k = world.other(index).pose;
    path.insert(path.end(), {k.x, k.y, k.heading_deg, world.ball_x(), world.ball_y(), world.robot().x});
  }
  return path;
}

TEST(FieldRobots, EachKeeperLevelIsDeterministicUnderASeed) {
  for (const char* name : {"still", "0.25", "0.5", "1"}) {
    const KeeperLevel level = *parse_keeper_level(name);
    EXPECT_EQ(level.name(), name);
    EXPECT_EQ(seeded_episode(level, 11), seeded_episode(level, 11)) << name;
    EXPECT_NE(seeded_episode(level, 11), seeded_episode(level, 12)) << name;
  }
  EXPECT_FALSE(parse_keeper_level("2"));
  EXPECT_FALSE(parse_keeper_level("fast"));
  EXPECT_FALSE(parse_keeper_level("0"));
}

}  // namespace
}  // namespace vbrl

namespace vbrl {
namespace {

// SimRobotConfig::keeper puts the keeper on the field: every camera mode sees it, and a
// reset puts it back on its line.
TEST(FieldRobots, ABodyWithAKeeperSeesItInBothModes) {
  for (VisionMode mode : {VisionMode::kGeometric, VisionMode::kRender}) {
    SimRobotConfig plain;
    plain.vision = mode;
    SimRobotConfig keeper = plain;
    keeper.keeper = KeeperLevel{1.0};
    SimBody without(plain), with(keeper);
    const StartConfig start{{100.0, 100.0, 90.0}, 60.0, 60.0};
    const double open = without.reset(start, 1).features.goal.area_px2;
    const double guarded = with.reset(start, 1).features.goal.area_px2;
    EXPECT_LT(guarded, 0.8 * open) << vision_mode_name(mode);
    ASSERT_EQ(with.world().others().size(), 1u);
    for (int i = 0; i < 30; ++i) with.primitive(WheelCommand{MotorCommand::kStop, MotorCommand::kStop});
    EXPECT_NEAR(with.world().others()[0].pose.x, field::kGoalLeftPostX, 1e-9);  // it followed the ball's x, 60
    with.reset(start, 1);
    EXPECT_EQ(with.world().others()[0].pose.x, keeper_start_pose().x);
  }
}

}  // namespace
}  // namespace vbrl
