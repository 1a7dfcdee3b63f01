// expert_copy: how much of a good controller a table of states can hold (issue 3's "what
// limits d = 1"). The true-geometry expert (expert_controller.h) drives N episodes (starts at
// d = 0, 0.3, 0.6, 1 in turn); every primitive counts n(s, a) for the state s it was decided
// in and the action a it took. The copy is the table Q(s, a) = n(s, a) / n(s): greedy, it
// takes each state's most frequent expert action. docs/EVALUATION.md section 5 reports such copies into
// image-state tables scoring 5-9% from d = 1 in another replica.
//
// States come from one of two views of the same world:
//   camera (--states LAYOUT): the robot's own discretised camera view, as qserver's tables see
//     it (state_layout.h; memory and bearing layouts keep their memory). The copy is evaluated
//     as a learned table is: through the Learner with the default preset's evaluation rules,
//     one action per state change ("success"), and also one primitive at a time.
//   geometry (--geometry-sectors K): the true bearing and distance of the ball and the goal
//     centre from the robot, in full circle, whether in view or not: bearing in K sectors of
//     360 / K degrees (the first centred straight ahead); ball distance < 20, < 35, < 70 or
//     beyond; goal distance < 60, < 120 or beyond (field units; PolarBins below). No camera
//     could give this view; it measures what a table of that size could hold with perfect
//     memory. Evaluated one primitive at a time.
//   tracker (--tracker-sectors K): the same bins of the robot's own estimate, from the camera
//     when an object is in view and dead-reckoned from its own wheel commands when not
//     (last_seen_tracker.h), "unknown" until first seen: how much of the perfect memory the
//     robot could have by itself. Evaluated one primitive at a time.
// Every evaluation uses the starts (docs/EVALUATION.md) of learn_in_process (--eval-seed, --eval-starts).
//
// Prints one JSON object: the view, its state count, the states the expert visited, the share
// of primitives on which the expert did its state's most frequent action ("majority_share":
// 1 would mean the state fixes the expert's action), the expert's own success per d, and the
// copy's success per d.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "research/expert_controller.h"
#include "common/field.h"
#include "robot_agent/sim/geometric_camera.h"
#include "common/last_seen_tracker.h"
#include "server/preset.h"
#include "trainer/spec_evaluation.h"
#include "common/start_sampler.h"

namespace {

struct Options {
  long long episodes = 20000;  // expert episodes copied
  std::uint64_t seed = 1;      // seed of the copied episodes' starts
  int eval_starts = 300;       // per d
  std::uint64_t eval_seed = 2026;
};

// A state view of the simulated world, one frame per primitive.
class StateView {
 public:
  virtual ~StateView() = default;
  virtual int count() const = 0;
  virtual void reset() = 0;                        // a new episode
  virtual int state(const vbrl::SimWorld& w) = 0;  // this frame's state
  virtual void moved(vbrl::WheelCommand) {}        // the primitive just sent
};

// The robot's camera, discretised in a state layout (geometric projection, no noise).
class CameraView : public StateView {
 public:
  explicit CameraView(const vbrl::SimRobotConfig& rc) : rc_(rc), view_(rc.discretiser, rc.camera) {}
  int count() const override { return rc_.discretiser.layout.count(); }
  void reset() override { view_.reset(); }
  int state(const vbrl::SimWorld& w) override {
    return view_.index(vbrl::geometric_features(rc_.camera, w.robot(), w.ball_x(), w.ball_y()));
  }
  void moved(vbrl::WheelCommand command) override { view_.move(command); }

 private:
  vbrl::SimRobotConfig rc_;
  vbrl::Discretiser view_;
};

// Full-circle polar bins of the ball and the goal centre in the robot frame (a forward, b to
// the left, field units): bearing in K sectors of 360 / K degrees, the first centred straight
// ahead, counter-clockwise; ball distance < 20, < 35, < 70 or beyond; goal distance < 60,
// < 120 or beyond; or unknown. (4 K + 1) (3 K + 1) states.
class PolarBins {
 public:
  explicit PolarBins(int sectors) : sectors_(sectors) {}
  int count() const { return (4 * sectors_ + 1) * (3 * sectors_ + 1); }
  int state(const Eigen::Vector2d* ball, const Eigen::Vector2d* goal) const {
    const int b = ball ? 1 + sector(*ball) * 4 + bin(ball->norm(), 20, 35, 70) : 0;
    const int g = goal ? 1 + sector(*goal) * 3 + bin(goal->norm(), 60, 120) : 0;
    return b * (3 * sectors_ + 1) + g;
  }

 private:
  int sector(const Eigen::Vector2d& p) const {
    const double width_deg = 360.0 / sectors_;
    const double bearing_deg = std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi;
    double from_edge = std::fmod(bearing_deg + width_deg / 2, 360.0);
    if (from_edge < 0) from_edge += 360.0;
    return std::min(sectors_ - 1, int(from_edge / width_deg));
  }
  template <typename... Cuts>
  static int bin(double distance, Cuts... cuts) {
    return ((distance >= cuts) + ...);
  }
  int sectors_;
};

// The true egocentric geometry, in view or not: what no camera gives.
class GeometryView : public StateView {
 public:
  explicit GeometryView(int sectors) : bins_(sectors) {}
  int count() const override { return bins_.count(); }
  void reset() override {}
  int state(const vbrl::SimWorld& w) override {
    const Eigen::Vector2d ball = robot_frame(w.robot(), w.ball_x(), w.ball_y());
    const Eigen::Vector2d goal = robot_frame(w.robot(), vbrl::field::kGoalCentreX, vbrl::field::kGoalLineY);
    return bins_.state(&ball, &goal);
  }

 private:
  static Eigen::Vector2d robot_frame(const vbrl::RobotPose& r, double x, double y) {
    const double h = r.heading_deg * std::numbers::pi / 180.0;
    const double dx = x - r.x, dy = y - r.y;
    return {std::cos(h) * dx + std::sin(h) * dy, -std::sin(h) * dx + std::cos(h) * dy};
  }
  PolarBins bins_;
};

// The robot's own memory of both objects (last_seen_tracker.h): where the camera saw them
// (position and size in the image), carried along by dead reckoning of its own commands; the
// same polar bins, "unknown" until first seen. What a camera layout could be.
class TrackerView : public StateView {
 public:
  TrackerView(const vbrl::SimRobotConfig& rc, int sectors)
      : camera_(rc.camera), tracker_(rc.camera, odometry(rc)), bins_(sectors) {}
  int count() const override { return bins_.count(); }
  void reset() override { tracker_.reset(); }
  int state(const vbrl::SimWorld& w) override {
    const vbrl::ImageFeatures f = vbrl::geometric_features(camera_, w.robot(), w.ball_x(), w.ball_y());
    if (f.ball.visible) tracker_.see_ball(f.ball);
    if (f.goal.visible) tracker_.see_goal(f.goal, f.ball);
    return bins_.state(tracker_.ball_known() ? &tracker_.ball() : nullptr, tracker_.goal_known() ? &tracker_.goal() : nullptr);
  }
  void moved(vbrl::WheelCommand command) override { tracker_.move(command); }

 private:
  static vbrl::OdometryConfig odometry(const vbrl::SimRobotConfig& rc) {
    vbrl::OdometryConfig o = rc.discretiser.odometry;
    o.wheel_speed = rc.physics.wheel_speed;  // the robot knows its own motors
    return o;
  }
  vbrl::CameraConfig camera_;
  vbrl::LastSeenTracker tracker_;
  PolarBins bins_;
};

// The expert's action counts per state, normalised per row: Q(s, a) = n(s, a) / n(s).
vbrl::QValues copy_expert(StateView& view, const Options& o, nlohmann::json& out) {
  vbrl::QValues counts = vbrl::QValues::Zero(view.count(), vbrl::kNumActions);
  std::mt19937_64 rng(o.seed);
  for (long long e = 0; e < o.episodes; ++e) {
    view.reset();
    const double d = vbrl::kEvalDifficulties[e % 4].first;
    vbrl::run_expert_episode({}, vbrl::sample_start(d, rng), [&](const vbrl::SimWorld& w, int action) {
      counts(view.state(w), action) += 1;
      view.moved(vbrl::wheel_command(action));
    });
  }
  const double primitives = counts.sum();
  int seen = 0;
  double covered = 0;
  for (int s = 0; s < counts.rows(); ++s) {
    const double n = counts.row(s).sum();
    if (n == 0) continue;
    ++seen;
    covered += counts.row(s).maxCoeff();
    counts.row(s) /= n;
  }
  out["primitives"] = primitives;
  out["states_seen"] = seen;
  out["majority_share"] = primitives > 0 ? covered / primitives : 0.0;
  return counts;
}

// The copy driving the robot one primitive at a time, as the expert decides: each frame's
// state picks that primitive's action (the row's largest value, the first on a tie).
double evaluate_per_primitive(const vbrl::QValues& q, StateView& view, double d, const Options& o) {
  std::mt19937_64 rng(o.eval_seed);
  int goals = 0;
  for (int j = 0; j < o.eval_starts; ++j) {
    vbrl::SimWorld world;
    world.reset(vbrl::sample_start(d, rng));
    view.reset();
    while (world.outcome() == vbrl::Outcome::kRunning) {
      int action = 0;
      q.row(view.state(world)).maxCoeff(&action);
      world.step(vbrl::wheel_command(action));
      view.moved(vbrl::wheel_command(action));
    }
    goals += world.outcome() == vbrl::Outcome::kGoal;
  }
  return double(goals) / o.eval_starts;
}

double evaluate_expert(double d, const Options& o) {
  std::mt19937_64 rng(o.eval_seed);
  int goals = 0;
  for (int j = 0; j < o.eval_starts; ++j)
    goals += vbrl::run_expert_episode({}, vbrl::sample_start(d, rng)).outcome == vbrl::Outcome::kGoal;
  return double(goals) / o.eval_starts;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string states = "paper";
  int sectors = 0, tracker_sectors = 0;
  CLI::App app{"expert_copy: copy the true-geometry expert's actions into a table of states and evaluate the copy"};
  app.add_option("--episodes", o.episodes, "expert episodes copied")->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "seed of the copied episodes' starts");
  auto* states_opt = app.add_option("--states", states, "camera view: the state layout (as qserver --states)");
  app.add_option("--geometry-sectors", sectors, "true-geometry view instead: bearing sectors per full circle")
      ->check(CLI::Range(1, 72))
      ->excludes(states_opt);
  app.add_option("--tracker-sectors", tracker_sectors, "the robot's own dead-reckoned memory instead, in these polar bins")
      ->check(CLI::Range(1, 72))
      ->excludes(states_opt)
      ->excludes("--geometry-sectors");
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per d")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  CLI11_PARSE(app, argc, argv);

  vbrl::LearnerConfig config = vbrl::preset_config("beyond");  // its evaluation rules
  vbrl::SimRobotConfig rc;
  std::unique_ptr<StateView> view;
  nlohmann::json out;
  if (sectors > 0) {
    view = std::make_unique<GeometryView>(sectors);
    out["view"] = "geometry";
    out["sectors"] = sectors;
  } else if (tracker_sectors > 0) {
    view = std::make_unique<TrackerView>(rc, tracker_sectors);
    out["view"] = "tracker";
    out["sectors"] = tracker_sectors;
  } else {
    try {
      config.states = rc.discretiser.layout = vbrl::StateLayout::parse(states);
    } catch (const std::invalid_argument& e) {
      std::cerr << "expert_copy: --states: " << e.what() << "\n";
      return 2;
    }
    view = std::make_unique<CameraView>(rc);
    out["view"] = "camera";
    out["states"] = config.states.name();
  }
  out["state_count"] = view->count();
  out["episodes"] = o.episodes;
  const vbrl::QValues copy = copy_expert(*view, o, out);
  std::unique_ptr<vbrl::Learner> learner;
  if (sectors == 0 && tracker_sectors == 0) {
    learner = std::make_unique<vbrl::Learner>(config);
    learner->replace_table(copy);
  }
  for (const auto& [d, name] : vbrl::kEvalDifficulties) {
    out["expert_success"][name] = evaluate_expert(d, o);
    out["per_primitive_success"][name] = evaluate_per_primitive(copy, *view, d, o);
    if (!learner) continue;
    vbrl::EvalTally tally;
    out["success"][name] = vbrl::evaluate(*learner, rc, d, o.eval_starts, o.eval_seed, tally);
    if (d == 1.0) out["outcomes_d1"] = tally.outcomes;
  }
  std::cout << out.dump() << "\n";
  return 0;
}
