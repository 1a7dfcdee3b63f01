// test_vision_agreement.cpp: the two vision modes (render + detect, geometric) give the same
// discrete state in >= 99% of frames without noise, and the same features within a small
// tolerance (docs/EVALUATION.md section 4); and, for the layouts with the dead-reckoned memory
// (rich-far's, rich-far-gate's, that with push, rich-far-hold's, that with lines and rich-far-wary's), the same state along whole simulated episodes, each mode's
// discretiser keeping its own memory of the same trajectory and the same commands.
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/vision/blob_detector.h"
#include "common/action_space.h"
#include "common/start_sampler.h"
#include "common/camera.h"
#include "robot_agent/sim/camera_renderer.h"
#include "common/discretiser.h"
#include "common/field.h"
#include "common/field_lines.h"
#include "common/random_draws.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/sim_world.h"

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

// The trajectory test's tallies: frames whose full state index agrees, and the runs of
// consecutive frames that disagree, by what differs in a run's first frame: an object in view
// in one mode and not the other, or both in view in different bins ("view": the frame's own
// vision), both lost in different memory bins ("memory"), the wall bin ("wall") or only the line bin ("line").
struct TrajectoryAgreement {
  int frames = 0, agree = 0;
  std::map<std::string, int> runs, run_frames;
  int longest_run = 0;
  std::string longest_cause, longest_start;  // the longest run's cause, and its first frame's pose and states

  static std::string cause(const StateLayout& layout, int a, int b) {
    const BinnedState x = layout.state(a), y = layout.state(b);
    const bool ball_view = x.ball_visible != y.ball_visible || (x.ball_visible && !(x.ball_pos == y.ball_pos && x.ball_size == y.ball_size));
    const bool goal_view = x.goal_visible != y.goal_visible ||
                           (x.goal_visible && !(x.goal_pos == y.goal_pos && x.goal_size == y.goal_size && x.goal_orient == y.goal_orient));
    if (ball_view || goal_view) return ball_view ? "view (ball)" : "view (goal)";
    if (!x.ball_visible && (x.ball_lost != y.ball_lost || x.ball_sector != y.ball_sector)) return "memory (ball)";
    if (!x.goal_visible && (x.goal_lost != y.goal_lost || x.goal_sector != y.goal_sector)) return "memory (goal)";
    return x.wall != y.wall ? "wall" : "line";
  }
  void print(const std::string& name) const {
    std::printf("%s: agreement %d / %d = %.4f\n", name.c_str(), agree, frames, double(agree) / frames);
    for (const auto& [c, n] : runs) {
      std::printf("  %-14s %4d disagreeing runs, %5d frames (mean %.1f)\n", c.c_str(), n, run_frames.at(c), double(run_frames.at(c)) / n);
    }
    std::printf("  longest run %d frames (%s) from %s\n", longest_run, longest_cause.c_str(), longest_start.c_str());
  }
};

// One episode from `start`: a seeded random action held, as the agent's repeater holds it, until
// the geometric mode's state changes or 30 primitives pass; at most kPrimitives. Every frame goes
// to both modes and both discretisers are moved by the same command.
void drive_episode(const StateLayout& layout, const StartConfig& start, std::mt19937_64& rng, CameraRenderer& renderer,
                   BlobDetector& detector, TrajectoryAgreement& tally) {
  constexpr int kPrimitives = 300, kRepeatCap = 30;
  const CameraConfig camera;
  DiscretiserConfig config;
  config.layout = layout;
  Discretiser rendered(config, camera), geometric(config, camera);
  SimWorld world(PhysicsConfig{});
  world.reset(start);
  std::uniform_int_distribution<int> action(0, kNumActions - 1);
  WheelCommand command = wheel_command(action(rng));
  int held = 0, last_state = -1, run = 0;
  std::string run_cause, run_start;
  for (int i = 0; i < kPrimitives && world.outcome() == Outcome::kRunning; ++i) {
    const int a = rendered.index(detector.detect(renderer.render(world.robot(), world.ball_x(), world.ball_y())));
    ImageFeatures seen = geometric_features(camera, world.robot(), world.ball_x(), world.ball_y());
    if (layout.lines) seen.line_band_px2 = line_band_area_px2(CameraView(camera, world.robot()), world.ball_x(), world.ball_y());
    const int b = geometric.index(seen);
    ++tally.frames;
    if (a == b) {
      ++tally.agree;
      run = 0;
    } else {
      if (run++ == 0) {
        run_cause = TrajectoryAgreement::cause(layout, a, b);
        char pose[96];
        std::snprintf(pose, sizeof pose, "robot (%.1f, %.1f, %.1f) ball (%.1f, %.1f)", world.robot().x, world.robot().y,
                      world.robot().heading_deg, world.ball_x(), world.ball_y());
        run_start = std::string(pose) + ": render " + layout.label(a) + ", geometric " + layout.label(b);
        ++tally.runs[run_cause];
      }
      ++tally.run_frames[run_cause];
      if (run > tally.longest_run) {
        tally.longest_run = run;
        tally.longest_cause = run_cause;
        tally.longest_start = run_start;
      }
    }
    if (b != last_state || ++held >= kRepeatCap) {
      command = wheel_command(action(rng));
      held = 0;
    }
    last_state = b;
    world.step(command);
    rendered.move(command);
    geometric.move(command);
  }
}

// The memory layouts carry state from frame to frame (the dead-reckoned ball, goal and posts),
// so one misread frame can be remembered on; agreement is measured along episodes. Starts at the
// evaluation's difficulties 0, 0.3, 0.6 and 1 (docs/EVALUATION.md section 3), 300 primitives at
// most, about 42000 frames per layout. Measured (these seeds): rich-far's layout agrees in 98.2%
// of frames, rich-far-gate's in 98.9%, rich-far-gate's with push in 98.7%, rich-far-hold's in 99.0%. Most disagreeing
// frames are the frame's own vision (the goal's size or orientation at a bin boundary, as in the
// frame test above, but held for many frames while the robot stops or turns slowly there) or
// the wall bin: the posts' pose puts an edge at the 30-unit boundary, or, once the goal is out
// of view, the two modes' last sightings placed the posts apart and the memory carries that on
// (up to 73 frames). A disagreement in the remembered bearing of the ball or goal lasts 1-2.4
// frames on average. The bound 97% is 1.2 points below the lowest (a block of 40 of these
// episodes scored 97.3%); a real break falls far below it: the rendered mode's odometry 5% fast
// (wheel speed 31.5 for 30) gives 91.3% and 89.5% (rich-far's, rich-far-gate's).
TEST(VisionAgreement, MemoryLayoutsAgreeAlongEpisodes) {
  const CameraConfig camera;
  constexpr int kEpisodes = 160;
  const double kDifficulties[] = {0.0, 0.3, 0.6, 1.0};
  for (const char* spec : {"bearing=6,walls=1", "bearing=6,walls=1,gate=2", "bearing=6,walls=1,gate=2,push=1", "bearing=6,walls=1,gate=3",
                           "bearing=6,walls=1,gate=3,lines=1", "bearing=6,walls=1,gate=3,wary=1"}) {
    const StateLayout layout = StateLayout::parse(spec);
    CameraRenderer renderer(camera, layout.lines);  // the lines drawn only for the layout that reads them
    BlobDetector detector(BlobDetectorConfig{.count_lines = layout.lines});
    std::mt19937_64 starts(20260612), actions(7);
    TrajectoryAgreement tally;
    for (int e = 0; e < kEpisodes; ++e) drive_episode(layout, sample_start(kDifficulties[e % 4], starts), actions, renderer, detector, tally);
    tally.print(spec);
    EXPECT_GE(double(tally.agree) / tally.frames, 0.97) << spec;
  }
}

}  // namespace
}  // namespace vbrl
