// test_field_lines.cpp: the field's white lines (common/field_lines.h) in both vision modes:
// drawn by the renderer and counted by the detector, integrated by the geometric camera; the
// two agree on the line key (state_layout.h, lines) in scripted scenes, behind a ball, and in
// at least 99% of random frames; the key is read only by a layout that has it.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "common/camera.h"
#include "common/discretiser.h"
#include "common/field.h"
#include "common/field_lines.h"
#include "common/random_draws.h"
#include "common/vision/blob_detector.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/sim/geometric_camera.h"

namespace vbrl {
namespace {

struct Look {
  double rendered_px2;   // white pixels the detector counts in the band
  double geometric_px2;  // line_band_area_px2
};

// One scene through both modes. A ball off the field (-100, -100) is out of every view here.
Look look(const RobotPose& robot, double ball_x = -100, double ball_y = -100) {
  const CameraConfig camera;
  CameraRenderer renderer(camera, true);
  BlobDetector detector(BlobDetectorConfig{.count_lines = true});
  return {detector.detect(renderer.render(robot, ball_x, ball_y)).line_band_px2,
          line_band_area_px2(CameraView(camera, robot), ball_x, ball_y)};
}

// The count is a point sampling of the same polygons: it differs from their area by at most
// about half their perimeter in the band, here a few hundred pixels of a line thousands large.
void expect_close(const Look& l, double tolerance_px2) {
  EXPECT_NEAR(l.rendered_px2, l.geometric_px2, tolerance_px2) << "rendered " << l.rendered_px2 << ", geometric " << l.geometric_px2;
}

TEST(FieldLines, ALineNearAheadFillsTheBandInBothModes) {
  // Facing the side line y = 0 from 40 (the camera 32 from it): the line lies 30 to 32 ahead,
  // rows 197 to 202 across the whole width.
  const Look l = look({100, 40, -90});
  std::printf("side line 30 ahead: rendered %.0f px, geometric %.1f px^2\n", l.rendered_px2, l.geometric_px2);
  EXPECT_GT(l.geometric_px2, 1000.0);
  expect_close(l, 0.05 * l.geometric_px2 + 330);
  // Away from every line: nothing in the band, in either mode.
  const Look none = look({50, 40, 0});
  EXPECT_EQ(none.rendered_px2, 0.0);
  EXPECT_EQ(none.geometric_px2, 0.0);
  // The same line 60 ahead is above the band: seen, but not near.
  const Look far = look({100, 68, -90});
  EXPECT_EQ(far.rendered_px2, 0.0);
  EXPECT_EQ(far.geometric_px2, 0.0);
}

TEST(FieldLines, ABallInFrontHidesTheLineBehindItInBothModes) {
  const Look open = look({100, 40, -90});
  const Look hidden = look({100, 40, -90}, 100, 10);  // the ball 22 ahead, covering the middle of the line
  std::printf("behind the ball: rendered %.0f px, geometric %.1f px^2 (open %.1f)\n", hidden.rendered_px2,
              hidden.geometric_px2, open.geometric_px2);
  EXPECT_LT(hidden.geometric_px2, 0.7 * open.geometric_px2);
  EXPECT_GT(hidden.geometric_px2, kLineNearMinPx2);
  expect_close(hidden, 0.05 * hidden.geometric_px2 + 330);
}

// Random robots, headings and balls over the whole field: the line bin agrees in at least 99% of
// frames, and the frames do see lines near (the field's edge is a line all round).
TEST(FieldLines, BothModesGiveTheSameLineBinInRandomFrames) {
  const CameraConfig camera;
  CameraRenderer renderer(camera, true);
  BlobDetector detector(BlobDetectorConfig{.count_lines = true});
  DiscretiserConfig config;
  config.layout = StateLayout::parse("lines=1");
  Discretiser rendered(config, camera), geometric(config, camera);
  std::mt19937_64 rng(20261225);
  auto pos = [&] { return uniform_draw(rng, 0.0, field::kSide); };
  constexpr int kFrames = 4000;
  int frames = 0, agree = 0, near = 0, same_state = 0;
  for (int i = 0; i < kFrames; ++i) {
    const RobotPose robot{pos(), pos(), uniform_draw(rng, 0.0, 360.0)};
    const double bx = pos(), by = pos();
    if (std::hypot(robot.x - bx, robot.y - by) < 12.0) continue;  // the ball inside the robot
    ImageFeatures g = geometric_features(camera, robot, bx, by);
    g.line_band_px2 = line_band_area_px2(CameraView(camera, robot), bx, by);
    const ImageFeatures r = detector.detect(renderer.render(robot, bx, by));
    rendered.reset();
    geometric.reset();
    ++frames;
    const BinnedState a = config.layout.state(rendered.index(r)), b = config.layout.state(geometric.index(g));
    agree += a.line == b.line;
    near += b.line;
    same_state += a == b;
    if (a.line != b.line) {
      std::printf("  differ: robot (%.1f, %.1f, %.1f): rendered %.0f px, geometric %.1f px^2\n", robot.x, robot.y,
                  robot.heading_deg, r.line_band_px2, g.line_band_px2);
    }
  }
  std::printf("line bin agrees in %d of %d frames, near in %d; whole state in %d\n", agree, frames, near, same_state);
  EXPECT_GE(frames, 0.95 * kFrames);
  EXPECT_GE(agree, 0.99 * frames);
  EXPECT_GE(near, frames / 10);
  EXPECT_GE(same_state, 0.98 * frames);
}

// A layout without lines ignores the count; a detector not asked to count gives 0.
TEST(FieldLines, OnlyALayoutWithLinesReadsThem) {
  const CameraConfig camera;
  CameraRenderer renderer(camera, true);
  const cv::Mat& frame = renderer.render({100, 40, -90}, -100, -100);
  EXPECT_EQ(BlobDetector().detect(frame).line_band_px2, 0.0);
  const ImageFeatures f = BlobDetector(BlobDetectorConfig{.count_lines = true}).detect(frame);
  EXPECT_GT(f.line_band_px2, 1000.0);
  DiscretiserConfig with, without;
  with.layout = StateLayout::parse("lines=1");
  EXPECT_EQ(with.layout.state(Discretiser(with, camera).index(f)).line, 1);
  EXPECT_EQ(without.layout.state(Discretiser(without, camera).index(f)).line, 0);
  // Without lines the renderer draws none: the band is floor.
  CameraRenderer plain(camera);
  EXPECT_EQ(BlobDetector(BlobDetectorConfig{.count_lines = true}).detect(plain.render({100, 40, -90}, -100, -100)).line_band_px2, 0.0);
}

}  // namespace
}  // namespace vbrl
