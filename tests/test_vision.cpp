// test_vision.cpp: rendered frames of known poses through the blob detector and the
// discretiser give the expected state labels; the discretiser's lost-side memory; the
// ball silhouette; the noise mechanism (vision_noise.h); the blob detector against
// OpenCV's connected components.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/vision/blob_detector.h"
#include "common/camera.h"
#include "robot_agent/sim/camera_renderer.h"
#include "common/discretiser.h"
#include "common/field.h"
#include "robot_agent/sim/geometric_camera.h"
#include "common/random_draws.h"
#include "common/scene_projection.h"
#include "common/vision/vision_noise.h"

namespace vbrl {
namespace {

const CameraConfig kCamera;

std::string label(const BinnedState& s) { return StateLayout::paper().label(StateLayout::paper().index(s)); }

// render -> detect -> discretise, from a fresh discretiser.
std::string seen_label(const RobotPose& robot, double ball_x, double ball_y) {
  CameraRenderer renderer(kCamera);
  BlobDetector detector;
  Discretiser discretiser({}, kCamera);
  return label(discretiser.discretise(detector.detect(renderer.render(robot, ball_x, ball_y))));
}

// Depths below are from the camera, 8 ahead of the robot centre; sizes from discretiser.h:
// ball diameter 2954 / z px (Near > 112, Far < 38.4), goal height 4924 / z px (Near > 120,
// Far < 48), less what the ball hides.
TEST(Vision, BallAtTheBumperGoalBehindIt) {
  // Ball 12 ahead (diameter about 200 px, cut by the image bottom); goal 42 ahead, 117 px
  // high unoccluded, but the ball hides half of it: Medium.
  EXPECT_EQ(seen_label({100.0, 150.0, 90.0}, 100.0, 170.0), "ball(C,N) goal(C,M,Fo)");
}

TEST(Vision, BallMediumGoalFar) {
  // Ball 52 ahead: 57 px. Goal 132 ahead: 37 px high, 187 px wide, centred.
  EXPECT_EQ(seen_label({100.0, 60.0, 90.0}, 100.0, 120.0), "ball(C,M) goal(C,F,Fo)");
}

TEST(Vision, BallOutOfViewIsLostLeftWhenNeverSeen) {
  // Ball 20 to the right at depth 12: 59 deg off the axis, outside the 18 deg half-angle.
  // Goal 92 ahead: 53.5 px high.
  EXPECT_EQ(seen_label({100.0, 100.0, 90.0}, 120.0, 120.0), "ball(lost-L) goal(C,M,Fo)");
}

TEST(Vision, TurningRightMovesTheGoalLeft) {
  EXPECT_EQ(seen_label({100.0, 60.0, 70.0}, 100.0, 120.0), "ball(lost-L) goal(L,F,Fo)");
}

TEST(Vision, RobotLeftOfTheGoalSeesItLeftOriented) {
  // From (30, 120), looking 50 deg, the left post (x = 75) is 88 away and the right post
  // (x = 125) 124: the left end looks 30% taller.
  EXPECT_EQ(seen_label({30.0, 120.0, 50.0}, 150.0, 20.0), "ball(lost-L) goal(C,M,Lo)");
  // The mirror image: right of the goal, right-oriented.
  EXPECT_EQ(seen_label({170.0, 120.0, 130.0}, 50.0, 20.0), "ball(lost-L) goal(C,M,Ro)");
}

TEST(Vision, DetectorMeasuresAKnownBlob) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(170, 170, 170));
  image(cv::Rect(100, 50, 40, 20)).setTo(cv::Scalar(30, 30, 210));  // red 40 x 20 at (100, 50)
  image(cv::Rect(10, 200, 2, 2)).setTo(cv::Scalar(30, 30, 210));     // a 4 px red speck
  image(cv::Rect(200, 100, 30, 10)).setTo(cv::Scalar(200, 60, 20));  // blue piece 30 x 10
  image(cv::Rect(250, 100, 20, 30)).setTo(cv::Scalar(200, 60, 20));  // blue piece 20 x 30
  const ImageFeatures f = BlobDetector().detect(image);
  ASSERT_TRUE(f.ball.visible);
  EXPECT_DOUBLE_EQ(f.ball.area_px2, 800.0);  // the largest red blob, not the speck
  EXPECT_DOUBLE_EQ(f.ball.centroid_x_px, 120.0);
  EXPECT_DOUBLE_EQ(f.ball.centroid_y_px, 60.0);
  EXPECT_DOUBLE_EQ(f.ball.min_x_px, 100.0);
  EXPECT_DOUBLE_EQ(f.ball.max_x_px, 140.0);
  EXPECT_DOUBLE_EQ(f.ball.left_height_px, 20.0);
  ASSERT_TRUE(f.goal.visible);  // both blue pieces: 300 + 600 px^2 spanning [200, 270]
  EXPECT_DOUBLE_EQ(f.goal.area_px2, 900.0);
  EXPECT_DOUBLE_EQ(f.goal.min_x_px, 200.0);
  EXPECT_DOUBLE_EQ(f.goal.max_x_px, 270.0);
  EXPECT_NEAR(f.goal.centroid_x_px, (300.0 * 215.0 + 600.0 * 260.0) / 900.0, 1e-9);
  // End fifths are 14 px wide: the left one is all the 10 px high piece, the right one the
  // 30 px high piece.
  EXPECT_DOUBLE_EQ(f.goal.left_height_px, 10.0);
  EXPECT_DOUBLE_EQ(f.goal.right_height_px, 30.0);
}

// A planar face's column heights are affine in the column: the fitted line gives each end
// strip's own mean; columns the ball hides part of are left out; a misread end strip moves
// the fit far less than it moves the strip's mean; too few columns give none.
TEST(Vision, FittedHeightsAreTheEndStripsOfAPlanarFaceAndIgnoreWhatTheBallHides) {
  constexpr int kColumns = 40, kX0 = 100;  // extent [100, 140): strips of 8 columns
  std::vector<double> counts(kColumns);
  for (int i = 0; i < kColumns; ++i) counts[i] = 10.0 + 0.25 * i;
  const double left_mean = 10.0 + 0.25 * 3.5, right_mean = 10.0 + 0.25 * 35.5;
  auto fitted = fit_column_heights(counts, kX0, kX0, kX0 + kColumns);
  ASSERT_TRUE(fitted);
  EXPECT_NEAR(fitted->first, left_mean, 1e-9);
  EXPECT_NEAR(fitted->second, right_mean, 1e-9);
  std::vector<double> hidden = counts;
  for (int i = 15; i < 22; ++i) hidden[i] -= 6.0;  // the ball in front of the middle
  fitted = fit_column_heights(hidden, kX0, kX0, kX0 + kColumns);
  ASSERT_TRUE(fitted);
  EXPECT_NEAR(fitted->first, left_mean, 1e-9);
  EXPECT_NEAR(fitted->second, right_mean, 1e-9);
  std::vector<double> misread = counts;
  for (int i = 0; i < 8; ++i) misread[i] += 1.0;  // the left strip a pixel taller
  fitted = fit_column_heights(misread, kX0, kX0, kX0 + kColumns);
  ASSERT_TRUE(fitted);
  EXPECT_GT(fitted->first, left_mean);
  EXPECT_LT(fitted->first - left_mean, 0.65);  // 0.58 of the strip's own 1: a line's ends weigh most
  EXPECT_FALSE(fit_column_heights({8.0, 9.0, 10.0}, kX0, kX0, kX0 + 3));
}

// On a clean drawn frame the fitted end heights are the strips' within a pixel, so a detector
// with fit_heights reads the goal's orientation as the geometric camera does.
TEST(Vision, FittedHeightsOnADrawnGoalKeepItsOrientation) {
  CameraRenderer renderer(kCamera);
  BlobDetector strips, fitted(BlobDetectorConfig{.fit_heights = true});
  for (const RobotPose robot : {RobotPose{30.0, 120.0, 50.0}, RobotPose{170.0, 120.0, 130.0}, RobotPose{100.0, 60.0, 90.0}}) {
    const cv::Mat& frame = renderer.render(robot, 150.0, 20.0);
    const BlobFeatures a = strips.detect(frame).goal, b = fitted.detect(frame).goal;
    ASSERT_TRUE(a.visible && b.visible);
    EXPECT_NEAR(a.left_height_px, b.left_height_px, 1.0);
    EXPECT_NEAR(a.right_height_px, b.right_height_px, 1.0);
    Discretiser one({}, kCamera), other({}, kCamera);
    ImageFeatures fa, fb;
    fa.goal = a;
    fb.goal = b;
    EXPECT_EQ(label(one.discretise(fa)), label(other.discretise(fb)));
  }
}

TEST(Vision, DetectorKeepsHoles) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(50, 150, 60));
  image(cv::Rect(100, 100, 60, 30)).setTo(cv::Scalar(200, 60, 20));  // goal
  image(cv::Rect(120, 110, 10, 10)).setTo(cv::Scalar(30, 30, 210));  // ball inside it
  const ImageFeatures f = BlobDetector().detect(image);
  EXPECT_DOUBLE_EQ(f.goal.area_px2, 1800.0 - 100.0);
  EXPECT_DOUBLE_EQ(f.ball.area_px2, 100.0);
}

TEST(Vision, DetectorCountsAnIslandInAHoleAsItsOwnBlob) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(170, 170, 170));
  cv::circle(image, {100, 100}, 40, cv::Scalar(30, 30, 210), 6);  // red ring
  image(cv::Rect(96, 96, 8, 8)).setTo(cv::Scalar(30, 30, 210));  // red square in its hole
  cv::Mat ring_only = image.clone();
  ring_only(cv::Rect(96, 96, 8, 8)).setTo(cv::Scalar(170, 170, 170));
  BlobDetector detector;
  const double ring_area = detector.detect(ring_only).ball.area_px2;
  EXPECT_GT(ring_area, 64.0);
  EXPECT_DOUBLE_EQ(detector.detect(image).ball.area_px2, ring_area);  // the largest: the ring
}

// The detector against 8-connected components from OpenCV with the colour rule written out,
// on random scenes of rectangles and discs under pixel noise, with one detector for frames
// of several sizes (its buffers are reused).
TEST(Vision, DetectorAgreesWithConnectedComponents) {
  const cv::Scalar colours[] = {{170, 170, 170}, {50, 150, 60}, {200, 60, 20}, {30, 30, 210}};
  std::mt19937_64 rng(11);
  BlobDetector detector;
  for (int frame = 0; frame < 200; ++frame) {
    cv::Mat image(40 + int(rng() % 200), 20 + int(rng() % 300), CV_8UC3, colours[rng() % 2]);
    for (int k = 0, n = 1 + int(rng() % 10); k < n; ++k) {
      const cv::Scalar& colour = colours[rng() % 4];
      const cv::Point p(int(rng() % image.cols), int(rng() % image.rows));
      if (rng() % 2) {
        cv::circle(image, p, 1 + int(rng() % 30), colour, cv::FILLED);
      } else {
        cv::rectangle(image, cv::Rect(p.x, p.y, 1 + int(rng() % 60), 1 + int(rng() % 40)), colour, cv::FILLED);
      }
    }
    cv::Mat noise(image.size(), CV_16SC3);
    cv::randn(noise, 0.0, 30.0);
    cv::add(image, noise, image, cv::noArray(), CV_8UC3);
    cv::Mat red(image.size(), CV_8UC1), blue(image.size(), CV_8UC1);
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
        const int b = p[0], g = p[1], r = p[2];
        red.at<uchar>(y, x) = r >= 100 && r - std::max(g, b) >= 60 ? 255 : 0;
        blue.at<uchar>(y, x) = b >= 100 && b - std::max(g, r) >= 60 ? 255 : 0;
      }
    }
    cv::Mat labels, stats, centroids;
    int ball_area = 0, goal_area = 0;
    double ball_x = 0, ball_y = 0, goal_x = 0, goal_min_x = image.cols, goal_max_x = 0;
    for (int l = 1, n = cv::connectedComponentsWithStats(red, labels, stats, centroids, 8); l < n; ++l) {
      const int area = stats.at<int>(l, cv::CC_STAT_AREA);
      if (area < kMinBlobAreaPx2 || area < ball_area) continue;
      ball_area = area;  // of equal ones the last, whose first pixel comes last
      ball_x = centroids.at<double>(l, 0) + 0.5;
      ball_y = centroids.at<double>(l, 1) + 0.5;
    }
    for (int l = 1, n = cv::connectedComponentsWithStats(blue, labels, stats, centroids, 8); l < n; ++l) {
      const int area = stats.at<int>(l, cv::CC_STAT_AREA);
      if (area < kMinBlobAreaPx2) continue;
      goal_area += area;
      goal_x += area * (centroids.at<double>(l, 0) + 0.5);
      goal_min_x = std::min<double>(goal_min_x, stats.at<int>(l, cv::CC_STAT_LEFT));
      goal_max_x = std::max<double>(goal_max_x, stats.at<int>(l, cv::CC_STAT_LEFT) + stats.at<int>(l, cv::CC_STAT_WIDTH));
    }
    const ImageFeatures f = detector.detect(image);
    SCOPED_TRACE("frame " + std::to_string(frame));
    ASSERT_EQ(f.ball.area_px2, ball_area);
    ASSERT_EQ(f.goal.area_px2, goal_area);
    if (ball_area > 0) {
      EXPECT_NEAR(f.ball.centroid_x_px, ball_x, 1e-9);
      EXPECT_NEAR(f.ball.centroid_y_px, ball_y, 1e-9);
    }
    if (goal_area > 0) {
      EXPECT_NEAR(f.goal.centroid_x_px, goal_x / goal_area, 1e-9);
      EXPECT_EQ(f.goal.min_x_px, goal_min_x);
      EXPECT_EQ(f.goal.max_x_px, goal_max_x);
    }
  }
}

BlobFeatures seen_at(double centroid_x_px) {
  BlobFeatures b;
  b.visible = true;
  b.area_px2 = 2000.0;
  b.centroid_x_px = centroid_x_px;
  b.min_x_px = centroid_x_px - 30.0;
  b.max_x_px = centroid_x_px + 30.0;
  b.left_height_px = b.right_height_px = 2000.0 / 60.0;
  return b;
}

TEST(Discretiser, LostSideIsWhereTheObjectWasLastSeen) {
  Discretiser d({}, kCamera);
  ImageFeatures f;
  EXPECT_EQ(label(d.discretise(f)), "ball(lost-L) goal(lost-L)");  // never seen
  f.ball = seen_at(300.0);
  f.goal = seen_at(20.0);
  EXPECT_EQ(label(d.discretise(f)), "ball(R,M) goal(L,F,Fo)");
  EXPECT_EQ(label(d.discretise(ImageFeatures{})), "ball(lost-R) goal(lost-L)");
  f.ball = seen_at(159.0);  // left of the centre line, though in the centre third
  f.goal = seen_at(161.0);
  d.discretise(f);
  EXPECT_EQ(label(d.discretise(ImageFeatures{})), "ball(lost-L) goal(lost-R)");
  EXPECT_EQ(label(d.discretise(ImageFeatures{})), "ball(lost-L) goal(lost-R)");  // remembered
  d.reset();
  EXPECT_EQ(label(d.discretise(ImageFeatures{})), "ball(lost-L) goal(lost-L)");
}

TEST(Discretiser, SizeAndOrientationThresholds) {
  Discretiser d({}, kCamera);
  ImageFeatures f;
  f.ball = seen_at(160.0);
  const double near_area = std::numbers::pi * 57.0 * 57.0;  // diameter 114 > 112
  f.ball.area_px2 = near_area;
  f.goal = seen_at(160.0);
  f.goal.area_px2 = 60.0 * 121.0;  // mean height 121 > 120
  f.goal.left_height_px = 113.0;
  f.goal.right_height_px = 100.0;  // 13% taller on the left
  EXPECT_EQ(label(d.discretise(f)), "ball(C,N) goal(C,N,Lo)");
  f.ball.area_px2 = std::numbers::pi * 19.0 * 19.0;  // diameter 38 < 38.4
  f.goal.area_px2 = 60.0 * 47.0;
  f.goal.left_height_px = 111.0;  // 11%: front
  EXPECT_EQ(label(d.discretise(f)), "ball(C,F) goal(C,F,Fo)");
  f.goal.left_height_px = 80.0;
  f.goal.right_height_px = 90.0;  // 12.5% taller on the right
  EXPECT_EQ(label(d.discretise(f)), "ball(C,F) goal(C,F,Ro)");
}

TEST(Discretiser, RichLayoutCutsTheSameFeaturesFiner) {
  DiscretiserConfig config;
  config.layout = StateLayout::rich();
  Discretiser d(config, kCamera);
  const StateLayout& rich = config.layout;
  ImageFeatures f;
  f.ball = seen_at(300.0);  // the right fifth (x > 256)
  f.ball.area_px2 = std::numbers::pi * 100.0 * 100.0;  // diameter 200 > 0.6 W = 192: touching
  f.goal = seen_at(20.0);   // the left fifth; mean height 20 px: Far
  f.goal.min_x_px = 0.0;
  f.goal.max_x_px = 100.0;  // mouth 20..80: the ball at 300 is right of it
  f.goal.left_height_px = 140.0;
  f.goal.right_height_px = 100.0;  // 40% taller on the left: strongly left
  EXPECT_EQ(rich.label(d.index(f)), "ball(RR,T) goal(LL,F,Lo+) rel(R)");
  f.ball.centroid_x_px = 50.0;      // inside the mouth, the left fifth (x < 64)
  f.ball.area_px2 = std::numbers::pi * 57.0 * 57.0;  // diameter 114: Near, not touching
  f.goal.left_height_px = 120.0;    // 20%: Lo
  EXPECT_EQ(rich.label(d.index(f)), "ball(LL,N) goal(LL,F,Lo) rel(in)");
  f.ball.centroid_x_px = 10.0;      // left of the mouth
  f.goal.centroid_x_px = 130.0;     // the middle fifth (64..128 is L, 128..192 is C)
  EXPECT_EQ(rich.label(d.index(f)), "ball(LL,N) goal(C,F,Lo) rel(L)");
  EXPECT_EQ(rich.label(d.index(ImageFeatures{})), "ball(lost-L) goal(lost-L)");  // both last seen left
  f.goal.centroid_x_px = 200.0;
  d.index(f);
  EXPECT_EQ(rich.label(d.index(ImageFeatures{})), "ball(lost-L) goal(lost-R)");
}

TEST(Discretiser, MemoryLayoutsRememberWhatALostObjectLookedLike) {
  DiscretiserConfig config;
  config.layout = StateLayout::parse("memory=2");
  Discretiser d(config, kCamera);
  const StateLayout memory = config.layout;
  EXPECT_EQ(memory.label(d.index(ImageFeatures{})), "ball(unseen) goal(unseen)");
  ImageFeatures f;
  f.ball = seen_at(300.0);
  f.goal = seen_at(20.0);
  f.goal.left_height_px = 80.0;
  f.goal.right_height_px = 90.0;  // 12.5% taller on the right: Ro
  EXPECT_EQ(memory.label(d.index(f)), "ball(R,M) goal(L,F,Ro)");
  EXPECT_EQ(memory.label(d.index(ImageFeatures{})), "ball(lost-R,M) goal(lost-L,F,Ro)");
  config.layout = StateLayout::parse("memory=1");  // the goal's orientation forgotten
  Discretiser sizes(config, kCamera);
  sizes.index(f);
  EXPECT_EQ(config.layout.label(sizes.index(ImageFeatures{})), "ball(lost-R,M) goal(lost-L,F)");
  d.reset();
  EXPECT_EQ(memory.label(d.index(ImageFeatures{})), "ball(unseen) goal(unseen)");
}

TEST(Discretiser, PaperLayoutIndexIsThePaperState) {
  Discretiser d({}, kCamera);
  Discretiser same({}, kCamera);
  ImageFeatures f;
  f.ball = seen_at(213.34);  // just right of 2W/3: R
  f.goal = seen_at(106.66);  // just left of W/3: L
  EXPECT_EQ(d.index(f), StateLayout::paper().index(same.discretise(f)));
  EXPECT_EQ(StateLayout::paper().label(d.index(f)), "ball(R,M) goal(L,F,Fo)");
  f.ball = seen_at(320.0 * 2.0 / 3.0);  // on the boundary: the centre third is closed
  EXPECT_EQ(StateLayout::paper().label(d.index(f)), "ball(C,M) goal(L,F,Fo)");
}

TEST(SceneProjection, BallOnTheAxisIsACircleOfTheTangentCone) {
  CameraConfig camera;
  camera.height = field::kBallRadius;  // optical axis through the ball centre
  const RobotPose robot{100.0, 50.0, 90.0};
  const double d = 40.0;                // ball centre to camera
  const ConvexPolygon ball = project_ball(CameraView(camera, robot), 100.0, 58.0 + d);
  // Cone half-angle asin(r / d): image radius f tan(asin(r / d)) = f r / sqrt(d^2 - r^2).
  const double r = field::kBallRadius;
  const double radius_px = focal_length_px(camera) * r / std::sqrt(d * d - r * r);
  const double n = kBallSilhouetteVertices;
  const double inscribed = 0.5 * n * radius_px * radius_px * std::sin(2.0 * std::numbers::pi / n);
  EXPECT_NEAR(area(ball), inscribed, 1e-6);
  EXPECT_NEAR(centroid(ball).x(), 160.0, 1e-9);
  EXPECT_NEAR(centroid(ball).y(), 120.0, 1e-9);
}

TEST(SceneProjection, CameraInsideTheBallSeesOnlyBall) {
  const RobotPose robot{100.0, 50.0, 90.0};  // camera at (100, 58, 5)
  const ImageFeatures f = geometric_features(kCamera, robot, 100.0, 58.5);
  EXPECT_DOUBLE_EQ(f.ball.area_px2, 320.0 * 240.0);
  EXPECT_FALSE(f.goal.visible);
}

// Poses like the agreement test's near-goal ones: ball and goal often both in view.
struct Scene {
  RobotPose robot;
  double ball_x, ball_y;
};

Scene random_scene(std::mt19937_64& rng) {
  auto x = [&] { return uniform_draw(rng, 40.0, 160.0); };
  auto y = [&] { return uniform_draw(rng, 20.0, 180.0); };
  const double bx = x(), by = y();
  const double rx = x(), ry = by - 20.0 - 0.3 * y();
  const double towards_goal = std::atan2(field::kGoalLineY - ry, field::kGoalCentreX - rx);
  return {{rx, ry, towards_goal * 180.0 / std::numbers::pi + uniform_draw(rng, -25.0, 25.0)}, bx, by};
}

// Fraction of frames whose state with noise p differs from the noise-free one.
double render_error_ratio(double p, int frames) {
  CameraRenderer renderer(kCamera);
  BlobDetector detector;
  Discretiser clean({}, kCamera), noisy({}, kCamera);
  std::mt19937_64 scene_rng(7), noise_rng(8);
  cv::Mat frame;
  int errors = 0;
  for (int i = 0; i < frames; ++i) {
    const Scene s = random_scene(scene_rng);
    renderer.render(s.robot, s.ball_x, s.ball_y).copyTo(frame);
    clean.reset();
    noisy.reset();
    const BinnedState truth = clean.discretise(detector.detect(frame));
    add_image_noise(frame, p, noise_rng);
    errors += noisy.discretise(detector.detect(frame)) != truth;
  }
  return double(errors) / frames;
}

double geometric_error_ratio(double p, int frames) {
  Discretiser clean({}, kCamera), noisy({}, kCamera);
  std::mt19937_64 scene_rng(7), noise_rng(8);
  int errors = 0;
  for (int i = 0; i < frames; ++i) {
    const Scene s = random_scene(scene_rng);
    ImageFeatures f = geometric_features(kCamera, s.robot, s.ball_x, s.ball_y);
    clean.reset();
    noisy.reset();
    const BinnedState truth = clean.discretise(f);
    perturb_features(f, kCamera, p, noise_rng);
    errors += noisy.discretise(f) != truth;
  }
  return double(errors) / frames;
}

TEST(VisionNoise, MisdetectsSomeFramesAtP015AndNoneAtP0) {
  const double render_ratio = render_error_ratio(0.15, 1000);
  const double geometric_ratio = geometric_error_ratio(0.15, 4000);
  std::printf("state error ratio at P = 0.15: render %.3f, geometric %.3f\n", render_ratio,
              geometric_ratio);
  EXPECT_GT(render_ratio, 0.02);
  EXPECT_LT(render_ratio, 0.5);
  EXPECT_GT(geometric_ratio, 0.02);
  EXPECT_LT(geometric_ratio, 0.5);
  EXPECT_EQ(render_error_ratio(0.0, 300), 0.0);
  EXPECT_EQ(geometric_error_ratio(0.0, 1000), 0.0);
}

TEST(VisionNoise, PixelNoiseAloneChangesNoState) {
  // P tiny: disturbances (almost) never happen, but the Gaussian pixel noise is always on.
  EXPECT_EQ(render_error_ratio(1e-9, 300), 0.0);
}

TEST(VisionNoise, SameSeedSameNoise) {
  CameraRenderer renderer(kCamera);
  cv::Mat a = renderer.render({100.0, 100.0, 90.0}, 100.0, 140.0).clone();
  cv::Mat b = a.clone();
  std::mt19937_64 rng_a(42), rng_b(42);
  for (int i = 0; i < 20; ++i) {
    add_image_noise(a, 0.5, rng_a);
    add_image_noise(b, 0.5, rng_b);
  }
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace vbrl
