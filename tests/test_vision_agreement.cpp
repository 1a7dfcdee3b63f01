// test_vision_agreement.cpp: the two vision modes (render + detect, geometric) give the same
// discrete state in >= 99% of frames without noise, and the same features within a small
// tolerance (SPEC.md section 2).
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "blob_detector.h"
#include "camera.h"
#include "camera_renderer.h"
#include "discretiser.h"
#include "field.h"
#include "geometric_camera.h"
#include "state_space.h"

namespace vbrl {
namespace {

struct Scene {
  RobotPose robot;
  double ball_x, ball_y;
};

// SPEC d = 1 starts: robot and ball uniform in the field, at least 20 apart, heading uniform.
Scene uniform_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(0.0, field::kSide), heading(0.0, 360.0);
  for (;;) {
    Scene s{{pos(rng), pos(rng), heading(rng)}, pos(rng), pos(rng)};
    if (std::hypot(s.robot.x - s.ball_x, s.robot.y - s.ball_y) >= 20.0) return s;
  }
}

// Ball in front of the goal, robot behind it roughly facing the goal: both often in view,
// often overlapping, at every size.
Scene near_goal_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), dist(5.0, 120.0), gap(20.0, 60.0);
  const double deg = std::numbers::pi / 180.0;
  const double ball_angle = 90.0 + 60.0 * u(rng);  // direction from the goal centre into the field
  const double d = dist(rng);
  const double bx = field::kGoalCentreX + d * std::cos(ball_angle * deg);
  const double by = field::kGoalLineY - d * std::sin(ball_angle * deg);
  const double robot_angle = ball_angle + 30.0 * u(rng);
  const double g = gap(rng);
  const RobotPose robot{bx + g * std::cos(robot_angle * deg), by - g * std::sin(robot_angle * deg),
                        -robot_angle + 180.0 + 20.0 * u(rng)};
  return {robot, bx, by};
}

const char* kSubNames[] = {"ball visible", "ball pos", "ball size", "goal visible", "goal pos",
                           "goal size", "goal orient"};

// Which sub-features differ, as indices into kSubNames.
std::vector<int> differences(const State& a, const State& b) {
  std::vector<int> d;
  if (a.ball.visible != b.ball.visible) d.push_back(0);
  else if (a.ball.visible) {
    if (a.ball.pos != b.ball.pos) d.push_back(1);
    if (a.ball.size != b.ball.size) d.push_back(2);
  }
  if (a.goal.visible != b.goal.visible) d.push_back(3);
  else if (a.goal.visible) {
    if (a.goal.pos != b.goal.pos) d.push_back(4);
    if (a.goal.size != b.goal.size) d.push_back(5);
    if (a.goal.orient != b.goal.orient) d.push_back(6);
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
  void print(const char* name) const {
    std::printf("%s: worst area error %.2f of its bound, worst centroid error %.3f px\n", name,
                worst_area_over_bound, worst_centroid_px);
  }
};

void check_features(const BlobFeatures& detected, const BlobFeatures& geometric, FeatureError& e) {
  if (!detected.visible || !geometric.visible || geometric.area_px2 < kCheckedAreaPx2) return;
  const double extent = geometric.max_x_px - geometric.min_x_px;
  const double area_error = std::abs(detected.area_px2 - geometric.area_px2);
  e.worst_area_over_bound = std::max(e.worst_area_over_bound, area_error / (extent + geometric.area_px2 / extent));
  e.worst_centroid_px = std::max({e.worst_centroid_px,
                                  std::abs(detected.centroid_x_px - geometric.centroid_x_px),
                                  std::abs(detected.centroid_y_px - geometric.centroid_y_px)});
}

TEST(VisionAgreement, RenderAndGeometricGiveTheSameState) {
  const CameraConfig camera;
  CameraRenderer renderer(camera);
  BlobDetector detector;
  Discretiser render_disc({}, camera), geometric_disc({}, camera);
  std::mt19937_64 rng(20240611);
  constexpr int kFrames = 4000;
  int agree = 0, both_visible = 0, ball_seen = 0, goal_seen = 0;
  std::map<int, int> disagreements;
  struct { FeatureError ball, goal; } feature_error;
  for (int i = 0; i < kFrames; ++i) {
    const Scene s = i % 2 == 0 ? uniform_scene(rng) : near_goal_scene(rng);
    const ImageFeatures detected = detector.detect(renderer.render(s.robot, s.ball_x, s.ball_y));
    const ImageFeatures geometric = geometric_features(camera, s.robot, s.ball_x, s.ball_y);
    render_disc.reset();
    geometric_disc.reset();
    const State a = render_disc.discretise(detected);
    const State b = geometric_disc.discretise(geometric);
    if (a == b) {
      ++agree;
    } else {
      for (int d : differences(a, b)) ++disagreements[d];
      std::printf("  differ: robot (%.1f, %.1f, %.1f) ball (%.1f, %.1f): render %s, geometric %s\n",
                  s.robot.x, s.robot.y, s.robot.heading_deg, s.ball_x, s.ball_y,
                  state_label(state_index(a)).c_str(), state_label(state_index(b)).c_str());
    }
    ball_seen += geometric.ball.visible;
    goal_seen += geometric.goal.visible;
    both_visible += geometric.ball.visible && geometric.goal.visible;
    check_features(detected.ball, geometric.ball, feature_error.ball);
    check_features(detected.goal, geometric.goal, feature_error.goal);
  }
  const double ratio = double(agree) / kFrames;
  std::printf("agreement %d / %d = %.4f (ball seen %d, goal seen %d, both %d)\n", agree, kFrames,
              ratio, ball_seen, goal_seen, both_visible);
  for (auto [d, n] : disagreements) std::printf("  %s: %d\n", kSubNames[d], n);
  feature_error.ball.print("ball");
  feature_error.goal.print("goal");
  EXPECT_GE(ratio, 0.99);
  // Pixel quantisation moves each boundary point by at most half a pixel: the area by at
  // most half the perimeter, about (extent + mean height) pixels; the centroid by about a
  // pixel (a goal whose column heights all round the same way), two where the ball cuts
  // slivers off the goal.
  EXPECT_LE(feature_error.ball.worst_area_over_bound, 1.0);
  EXPECT_LE(feature_error.goal.worst_area_over_bound, 1.0);
  EXPECT_LE(feature_error.ball.worst_centroid_px, 1.0);
  EXPECT_LE(feature_error.goal.worst_centroid_px, 2.0);
}

}  // namespace
}  // namespace vbrl
