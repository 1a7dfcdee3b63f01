// test_keeper_view.cpp: what the shooter's camera gives of the keeper (issue 29 item 4): the
// yellow robots blob in both vision modes (image_features.h, blob_detector.h,
// geometric_camera.h), the keeper bin of the layout key keeper=1 (discretiser.h), and the two
// modes' agreement on states of that layout in keeper matches, as test_vision_agreement holds
// them to it on the empty field.
#include <cmath>
#include <cstdio>
#include <numbers>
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

namespace vbrl {
namespace {

const CameraConfig kCamera;

// A shooter's frame: its pose, the ball, the keeper on its line.
struct KeeperScene {
  RobotPose shooter;
  double ball_x, ball_y;
  RobotPose keeper;
};

struct BothModes {
  ImageFeatures geometric, rendered;
};

BothModes see(const KeeperScene& s) {
  CameraRenderer renderer(kCamera);
  BlobDetector detector;
  const std::vector<RobotPose> others{s.keeper};
  return {geometric_features(kCamera, s.shooter, s.ball_x, s.ball_y, others),
          detector.detect(renderer.render(s.shooter, s.ball_x, s.ball_y, others))};
}

RobotPose keeper_at(double x) { return {x, keeper_start_pose().y, keeper_start_pose().heading_deg}; }

// Whether a point lies within `margin` of the keeper's footprint (field units).
bool near_keeper(const RobotPose& keeper, double x, double y, double margin) {
  // Facing the field (heading 270), the keeper's footprint spans its width along x, its length along y.
  return std::abs(x - keeper.x) < field::kRobotWidth / 2 + margin && std::abs(y - keeper.y) < field::kRobotLength / 2 + margin;
}

// The shooter behind the ball facing the goal, near enough for the keeper to matter: the ball
// 15 to 120 from the goal's centre within 60 degrees of its normal, the shooter 15 to 50
// behind it, looking at it give or take 15 degrees; the keeper anywhere along the mouth.
KeeperScene shot_at_the_keeper(std::mt19937_64& rng) {
  auto u = [&](double a, double b) { return uniform_draw(rng, a, b); };
  const double deg = std::numbers::pi / 180.0;
  for (;;) {
    KeeperScene s;
    const double from_goal = (-90.0 + u(-60.0, 60.0)) * deg, reach = u(15.0, 120.0);
    s.ball_x = field::kGoalCentreX + reach * std::cos(from_goal);
    s.ball_y = field::kGoalLineY + reach * std::sin(from_goal);
    const double behind = from_goal + u(-30.0, 30.0) * deg, gap = u(15.0, 50.0);
    s.shooter = {s.ball_x + gap * std::cos(behind), s.ball_y + gap * std::sin(behind), 0.0};
    s.shooter.heading_deg = std::atan2(s.ball_y - s.shooter.y, s.ball_x - s.shooter.x) / deg + u(-15.0, 15.0);
    s.keeper = keeper_at(u(field::kGoalLeftPostX, field::kGoalRightPostX));
    const bool clear = !near_keeper(s.keeper, s.ball_x, s.ball_y, field::kBallRadius) &&
                       !near_keeper(s.keeper, s.shooter.x, s.shooter.y, field::kRobotLength / 2 + 1.0);
    if (clear && s.shooter.x > 10.0 && s.shooter.x < 190.0 && s.shooter.y > 10.0) return s;
  }
}

// docs/EVALUATION.md's starts at d = 0, 0.3, 0.6 and 1 in turn, with the keeper along the mouth.
KeeperScene spec_start_with_a_keeper(std::mt19937_64& rng, int frame) {
  constexpr double kDifficulties[] = {0.0, 0.3, 0.6, 1.0};
  for (;;) {
    const StartConfig start = sample_start(kDifficulties[frame % 4], rng);
    KeeperScene s{start.robot, start.ball_x, start.ball_y, keeper_at(uniform_draw(rng, field::kGoalLeftPostX, field::kGoalRightPostX))};
    if (!near_keeper(s.keeper, s.ball_x, s.ball_y, field::kBallRadius) &&
        !near_keeper(s.keeper, s.shooter.x, s.shooter.y, field::kRobotLength / 2 + 1.0)) {
      return s;
    }
  }
}

TEST(KeeperView, BothModesSeeTheKeeperAsOneYellowBlob) {
  // The shooter at (100, 100) faces the goal; the keeper stands on the goal line's centre.
  const KeeperScene s{{100.0, 100.0, 90.0}, 60.0, 60.0, keeper_at(100.0)};
  const BothModes seen = see(s);
  ASSERT_TRUE(seen.geometric.robots.visible);
  ASSERT_TRUE(seen.rendered.robots.visible);
  // Its front face, 16 wide at depth 180 - 108 = 72 (camera.h: the optical centre 8 ahead of the
  // robot's, f = 492.4 px): 109.4 px about the image centre.
  const double half_px = 8.0 * 492.4 / 72.0;
  EXPECT_NEAR(seen.geometric.robots.min_x_px, 160.0 - half_px, 1.0);
  EXPECT_NEAR(seen.geometric.robots.max_x_px, 160.0 + half_px, 1.0);
  EXPECT_NEAR(seen.rendered.robots.min_x_px, seen.geometric.robots.min_x_px, 1.0);
  EXPECT_NEAR(seen.rendered.robots.max_x_px, seen.geometric.robots.max_x_px, 1.0);
  EXPECT_NEAR(seen.rendered.robots.area_px2, seen.geometric.robots.area_px2, 0.02 * seen.geometric.robots.area_px2);
  EXPECT_NEAR(seen.rendered.robots.centroid_x_px, seen.geometric.robots.centroid_x_px, 0.5);
  // The goal's blob is the two pieces beside it, spanning the whole mouth.
  EXPECT_LT(seen.geometric.goal.min_x_px, seen.geometric.robots.min_x_px);
  EXPECT_GT(seen.geometric.goal.max_x_px, seen.geometric.robots.max_x_px);
  // Turned away, neither mode sees it.
  const BothModes away = see({{100.0, 100.0, 270.0}, 100.0, 60.0, keeper_at(100.0)});
  EXPECT_FALSE(away.geometric.robots.visible);
  EXPECT_FALSE(away.rendered.robots.visible);
  EXPECT_TRUE(away.rendered.ball.visible);  // the ball ahead of it is: the frame was seen
}

TEST(KeeperView, ABallInFrontCutsTheKeeperAndTheBlobSpansBothPieces) {
  // The ball 42 ahead of the camera in line with the keeper's face 72 ahead: 6 * 72 / 42 = 10.3 of
  // the keeper's 16 width, so it hides the keeper's middle and leaves a piece on each side.
  const KeeperScene cut{{100.0, 100.0, 90.0}, 100.0, 150.0, keeper_at(100.0)};
  const BothModes seen = see(cut);
  ASSERT_TRUE(seen.geometric.robots.visible);
  ASSERT_TRUE(seen.rendered.robots.visible);
  const BothModes alone = see({cut.shooter, 20.0, 20.0, cut.keeper});  // the ball out of view
  EXPECT_LT(seen.geometric.robots.area_px2, 0.9 * alone.geometric.robots.area_px2);
  EXPECT_NEAR(seen.rendered.robots.area_px2, seen.geometric.robots.area_px2, 0.03 * alone.geometric.robots.area_px2);
  EXPECT_NEAR(seen.rendered.robots.min_x_px, seen.geometric.robots.min_x_px, 1.0);
  EXPECT_NEAR(seen.rendered.robots.max_x_px, seen.geometric.robots.max_x_px, 1.0);
  EXPECT_LT(seen.geometric.robots.min_x_px, seen.geometric.ball.min_x_px);  // a piece each side of the ball
  EXPECT_GT(seen.geometric.robots.max_x_px, seen.geometric.ball.max_x_px);
}

// The keeper bin from features alone: the yellow extent against the ball's centroid.
TEST(KeeperView, TheKeeperBinReadsTheKeeperAgainstTheBallsLine) {
  DiscretiserConfig config;
  config.layout = StateLayout::parse("relative=1,keeper=1");
  Discretiser d(config, kCamera);
  ImageFeatures f;
  f.ball = {true, 400.0, 160.0, 180.0, 149.0, 171.0};
  f.goal = {true, 3000.0, 160.0, 110.0, 100.0, 220.0};
  f.robots = {true, 1000.0, 0.0, 110.0, 180.0, 212.0};  // 32 px wide: widened by 6 px each side
  auto keeper_bin = [&](double from, double to) {
    f.robots.min_x_px = from;
    f.robots.max_x_px = to;
    return d.bin(f, config.layout).keeper;
  };
  EXPECT_EQ(keeper_bin(180.0, 212.0), 3);  // right of the ball's line
  EXPECT_EQ(keeper_bin(108.0, 140.0), 1);  // left of it
  EXPECT_EQ(keeper_bin(140.0, 172.0), 2);  // on it
  EXPECT_EQ(keeper_bin(166.0, 198.0), 2);  // the ball's radius short of it still hits it
  EXPECT_EQ(keeper_bin(225.0, 257.0), 0);  // clear of the goal's extent: not in the way
  EXPECT_EQ(keeper_bin(60.0, 99.0), 1);    // a pixel from the goal's left end: over its post
  f.robots.visible = false;
  EXPECT_EQ(d.bin(f, config.layout).keeper, 0);
  f.robots.visible = true;
  f.ball.visible = false;
  EXPECT_EQ(d.bin(f, config.layout).keeper, 0);  // no ball, no line
  EXPECT_EQ(d.bin(f, StateLayout::parse("relative=1")).keeper, 0);  // a layout without the key
}

// How often the modes give the same state of the keeper layout, over frames from `scene`.
struct KeeperAgreement {
  int frames = 0, agree = 0, keeper_agree = 0;
  int keeper_bins[4] = {0, 0, 0, 0};  // the geometric mode's keeper bins
  double ratio() const { return double(agree) / frames; }
  double keeper_ratio() const { return double(keeper_agree) / frames; }
};

template <typename Scene>
KeeperAgreement compare_modes(Scene scene, int frames, std::uint64_t seed, const StateLayout& layout) {
  CameraRenderer renderer(kCamera);
  BlobDetector detector;
  DiscretiserConfig config;
  config.layout = layout;
  Discretiser rendered(config, kCamera), geometric(config, kCamera);
  std::mt19937_64 rng(seed);
  KeeperAgreement r;
  for (r.frames = 0; r.frames < frames; ++r.frames) {
    const KeeperScene s = scene(rng, r.frames);
    const std::vector<RobotPose> others{s.keeper};
    rendered.reset();  // every frame on its own
    geometric.reset();
    const BinnedState a = rendered.bin(detector.detect(renderer.render(s.shooter, s.ball_x, s.ball_y, others)), layout);
    const BinnedState b = geometric.bin(geometric_features(kCamera, s.shooter, s.ball_x, s.ball_y, others), layout);
    r.agree += layout.index(a) == layout.index(b);
    r.keeper_agree += a.keeper == b.keeper;
    ++r.keeper_bins[b.keeper];
    if (layout.index(a) != layout.index(b)) {
      std::printf("  differ: shooter (%.2f, %.2f, %.2f) ball (%.2f, %.2f) keeper x %.2f: render %s, geometric %s\n", s.shooter.x,
                  s.shooter.y, s.shooter.heading_deg, s.ball_x, s.ball_y, s.keeper.x, layout.label(layout.index(a)).c_str(),
                  layout.label(layout.index(b)).c_str());
    }
  }
  std::printf("agreement %d / %d = %.4f, keeper bin %.4f; keeper bins none %d L %d on %d R %d\n", r.agree, r.frames, r.ratio(),
              r.keeper_ratio(), r.keeper_bins[0], r.keeper_bins[1], r.keeper_bins[2], r.keeper_bins[3]);
  return r;
}

// Shots at the keeper, the paper's bins with rel and the keeper's; every keeper bin occurs
// often. The keeper bin itself agrees in 99.5% of the frames; the whole state less often, as
// in test_field_robots' robot in the way (97.5%): the keeper cuts the goal, whose end fifths'
// height ratio then lands near the orientation threshold more often.
TEST(KeeperView, TheModesAgreeOnTheKeeperLayoutFacingTheKeeper) {
  const KeeperAgreement r = compare_modes([](std::mt19937_64& rng, int) { return shot_at_the_keeper(rng); }, 3000, 20261226,
                                          StateLayout::parse("relative=1,keeper=1"));
  EXPECT_GE(r.ratio(), 0.975);
  EXPECT_GE(r.keeper_ratio(), 0.995);
  for (int bin = 1; bin < 4; ++bin) EXPECT_GE(r.keeper_bins[bin], r.frames / 20) << "keeper bin " << bin;
}

// The 99%: the evaluation's own starts, a keeper along the mouth.
TEST(KeeperView, TheModesAgreeOnTheKeeperLayoutFromTheEvaluationsStarts) {
  const KeeperAgreement r = compare_modes(spec_start_with_a_keeper, 3000, 20261227, StateLayout::parse("relative=1,keeper=1"));
  EXPECT_GE(r.ratio(), 0.99);
  EXPECT_GE(r.keeper_ratio(), 0.995);
  EXPECT_GE(r.frames - r.keeper_bins[0], r.frames / 10);  // the keeper is in the way from many starts
}

}  // namespace
}  // namespace vbrl
