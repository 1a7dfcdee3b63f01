// test_vision_agreement.cpp: the two vision modes (render + detect, geometric) give the same
// discrete state in >= 99% of frames without noise, and the same features within a small
// tolerance (docs/EVALUATION.md section 4).
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/vision/blob_detector.h"
#include "common/camera.h"
#include "robot_agent/sim/camera_renderer.h"
#include "common/discretiser.h"
#include "common/field.h"
#include "common/random_draws.h"
#include "robot_agent/sim/geometric_camera.h"

namespace vbrl {
namespace {

struct Scene {
  RobotPose robot;
  double ball_x, ball_y;
};

// Like the d = 1 starts of docs/EVALUATION.md (without the margin to the lines): robot and ball uniform in the
// field, at least 20 apart, heading uniform.
Scene uniform_scene(std::mt19937_64& rng) {
  auto pos = [&] { return uniform_draw(rng, 0.0, field::kSide); };
  for (;;) {
    Scene s{{pos(), pos(), uniform_draw(rng, 0.0, 360.0)}, pos(), pos()};
    if (std::hypot(s.robot.x - s.ball_x, s.robot.y - s.ball_y) >= 20.0) return s;
  }
}

// Ball 5..120 in front of the goal, up to 60 deg off its normal; robot 20..60 behind the
// ball (seen from the goal), up to 30 deg off that line, heading at the ball +-20 deg:
// ball and goal often both in view and overlapping, at every size.
Scene near_goal_scene(std::mt19937_64& rng) {
  auto u = [&] { return uniform_draw(rng, -1.0, 1.0); };
  const double deg = std::numbers::pi / 180.0;
  const double ball_dir = (-90.0 + 60.0 * u()) * deg;  // from the goal centre into the field
  const double d = uniform_draw(rng, 5.0, 120.0);
  const double bx = field::kGoalCentreX + d * std::cos(ball_dir);
  const double by = field::kGoalLineY + d * std::sin(ball_dir);
  const double robot_dir = ball_dir + 30.0 * deg * u();  // from the ball, away from the goal
  const double g = uniform_draw(rng, 20.0, 60.0);
  const RobotPose robot{bx + g * std::cos(robot_dir), by + g * std::sin(robot_dir),
                        robot_dir / deg + 180.0 + 20.0 * u()};
  return {robot, bx, by};
}

const char* kSubNames[] = {"ball visible", "ball pos", "ball size", "goal visible", "goal pos",
                           "goal size", "goal orient"};

// Which sub-features differ, as indices into kSubNames.
std::vector<int> differences(const BinnedState& a, const BinnedState& b) {
  std::vector<int> d;
  auto note = [&](bool differs, int index) {
    if (differs) d.push_back(index);
  };
  note(a.ball_visible != b.ball_visible, 0);
  if (a.ball_visible && b.ball_visible) {
    note(a.ball_pos != b.ball_pos, 1);
    note(a.ball_size != b.ball_size, 2);
  }
  note(a.goal_visible != b.goal_visible, 3);
  if (a.goal_visible && b.goal_visible) {
    note(a.goal_pos != b.goal_pos, 4);
    note(a.goal_size != b.goal_size, 5);
    note(a.goal_orient != b.goal_orient, 6);
  }
  return d;
}

// Features are compared for blobs of at least this area, pixels^2: a thinner sliver of goal
// around the ball breaks into pieces the detector drops (below kMinBlobAreaPx2 each).
constexpr double kCheckedAreaPx2 = 100.0;

// Worst feature differences between the modes over frames where both see the object.
struct FeatureError {
  double worst_area_over_bound = 0.0;  // |area difference| / (extent + mean height)
  double worst_centroid_px = 0.0;      // largest centroid difference, either axis, pixels

  void add(const BlobFeatures& detected, const BlobFeatures& geometric) {
    if (!detected.visible || !geometric.visible || geometric.area_px2 < kCheckedAreaPx2) return;
    const double extent = geometric.max_x_px - geometric.min_x_px;
    const double bound = extent + geometric.area_px2 / extent;
    worst_area_over_bound = std::max(worst_area_over_bound,
                                     std::abs(detected.area_px2 - geometric.area_px2) / bound);
    worst_centroid_px = std::max({worst_centroid_px,
                                  std::abs(detected.centroid_x_px - geometric.centroid_x_px),
                                  std::abs(detected.centroid_y_px - geometric.centroid_y_px)});
  }
  void print(const char* name) const {
    std::printf("%s: worst area error %.2f of its bound, worst centroid error %.3f px\n", name,
                worst_area_over_bound, worst_centroid_px);
  }
};

TEST(VisionAgreement, RenderAndGeometricGiveTheSameState) {
  const CameraConfig camera;
  CameraRenderer renderer(camera);
  BlobDetector detector;
  Discretiser render_discretiser({}, camera), geometric_discretiser({}, camera);
  std::mt19937_64 rng(20240611);
  constexpr int kFrames = 4000;
  int agree = 0, both_visible = 0;
  std::map<int, int> disagreements;
  FeatureError ball_error, goal_error;
  for (int i = 0; i < kFrames; ++i) {
    const Scene s = i % 2 == 0 ? uniform_scene(rng) : near_goal_scene(rng);
    const ImageFeatures detected = detector.detect(renderer.render(s.robot, s.ball_x, s.ball_y));
    const ImageFeatures geometric = geometric_features(camera, s.robot, s.ball_x, s.ball_y);
    render_discretiser.reset();  // every frame on its own: lost sides are lost-L in both
    geometric_discretiser.reset();
    const BinnedState a = render_discretiser.discretise(detected);
    const BinnedState b = geometric_discretiser.discretise(geometric);
    if (a == b) {
      ++agree;
    } else {
      for (int d : differences(a, b)) ++disagreements[d];
      std::printf("  differ: robot (%.2f, %.2f, %.2f) ball (%.2f, %.2f): render %s, geometric %s\n",
                  s.robot.x, s.robot.y, s.robot.heading_deg, s.ball_x, s.ball_y,
                  StateLayout::paper().label(StateLayout::paper().index(a)).c_str(),
                  StateLayout::paper().label(StateLayout::paper().index(b)).c_str());
    }
    both_visible += geometric.ball.visible && geometric.goal.visible;
    ball_error.add(detected.ball, geometric.ball);
    goal_error.add(detected.goal, geometric.goal);
  }
  const double ratio = double(agree) / kFrames;
  std::printf("agreement %d / %d = %.4f (ball and goal both in view in %d frames)\n", agree,
              kFrames, ratio, both_visible);
  for (auto [d, n] : disagreements) std::printf("  %s differs in %d frames\n", kSubNames[d], n);
  ball_error.print("ball");
  goal_error.print("goal");
  EXPECT_GE(ratio, 0.99);
  EXPECT_GE(both_visible, kFrames / 4);  // the scenes do exercise occlusion
  // Pixel quantisation moves each boundary point by at most half a pixel: the area by at
  // most half the perimeter, about (extent + mean height) pixels; the centroid by about a
  // pixel (a goal whose column heights all round the same way), two where the ball cuts
  // slivers off the goal.
  EXPECT_LE(ball_error.worst_area_over_bound, 1.0);
  EXPECT_LE(goal_error.worst_area_over_bound, 1.0);
  EXPECT_LE(ball_error.worst_centroid_px, 1.0);
  EXPECT_LE(goal_error.worst_centroid_px, 2.0);
}

}  // namespace
}  // namespace vbrl
