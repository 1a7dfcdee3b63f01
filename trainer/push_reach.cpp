// push_reach: what one straight push can score against a scripted keeper (keeper_script.h), a
// bound on what the learned shooter could reach from the evaluation's starts (docs/EVALUATION.md,
// seeded as learn_in_process's evaluation). For each start's ball, the robot is placed touching
// it on the far side along each of --directions headings (evenly spaced over 360 degrees,
// skipping those that leave the robot's centre within 10 of the field's edge) and drives straight
// ahead until the episode ends; the keeper stands where it would when the shooter arrives (its
// rule's target for that ball: the ball's x clamped to the mouth; the still keeper in the
// centre). Prints one JSON object: the share of starts with at least one scoring heading, the
// scoring headings among those tried, and their angles off the ball-to-goal-centre line in
// 5-degree bins (|angle|): how wide a window of aim a keeper leaves open.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/field.h"
#include "common/start_sampler.h"
#include "robot_agent/sim/keeper_script.h"
#include "robot_agent/sim/sim_world.h"

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kEdgeMargin = 10.0;  // field units: a robot centre nearer the edge is not placed

// Drives straight on from `start` against the keeper (if any) placed at keeper_x; the outcome.
vbrl::Outcome push(const vbrl::StartConfig& start, const std::optional<vbrl::KeeperLevel>& level, double keeper_x) {
  const vbrl::PhysicsConfig physics;
  vbrl::SimWorld world(physics);
  std::optional<vbrl::KeeperScript> keeper;
  int index = 0;
  if (level) {
    keeper.emplace(*level, physics);
    index = keeper->join(world, vbrl::kKeeperAgentId);
    world.other(index).pose.x = keeper_x;
  }
  world.reset(start);
  vbrl::Outcome outcome = vbrl::Outcome::kRunning;
  while (outcome == vbrl::Outcome::kRunning) {
    if (keeper) keeper->command(world, index);
    outcome = world.step({vbrl::MotorCommand::kForward, vbrl::MotorCommand::kForward});
  }
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  double difficulty = 0.3;
  std::string keeper_name = "0.25";
  int starts = 200, directions = 120;
  std::uint64_t seed = 2026;
  CLI::App app{"push_reach: the starts from which one straight push scores against a scripted keeper"};
  app.add_option("--difficulty", difficulty, "start difficulty d")->check(CLI::Range(0.0, 1.0));
  app.add_option("--keeper", keeper_name, "none, still, or the follower's fraction of the top speed")
      ->check([](const std::string& v) { return v == "none" || vbrl::parse_keeper_level(v) ? "" : "none, still or a fraction in (0, 1]"; });
  app.add_option("--starts", starts, "evaluation starts")->check(CLI::PositiveNumber);
  app.add_option("--directions", directions, "push headings tried per start")->check(CLI::Range(1, 3600));
  app.add_option("--seed", seed, "seed of the starts (learn_in_process --eval-seed)");
  CLI11_PARSE(app, argc, argv);
  const std::optional<vbrl::KeeperLevel> level = keeper_name == "none" ? std::nullopt : vbrl::parse_keeper_level(keeper_name);

  std::mt19937_64 rng(seed);
  int reachable = 0;
  long long tried = 0, scored = 0;
  std::vector<int> off_line(18, 0);  // scoring headings by |angle off the ball-goal line|, 5-degree bins
  for (int j = 0; j < starts; ++j) {
    const vbrl::StartConfig s = vbrl::sample_start(difficulty, rng);
    const double keeper_x = level && level->speed_fraction > 0.0
                                ? std::clamp(s.ball_x, vbrl::field::kGoalLeftPostX, vbrl::field::kGoalRightPostX)
                                : vbrl::field::kGoalCentreX;
    const double to_goal = std::atan2(vbrl::field::kGoalLineY - s.ball_y, vbrl::field::kGoalCentreX - s.ball_x);
    bool any = false;
    for (int k = 0; k < directions; ++k) {
      const double heading = 2.0 * std::numbers::pi * k / directions;
      const double back = vbrl::field::kRobotLength / 2.0 + vbrl::field::kBallRadius + 0.5;  // touching, half a unit apart
      vbrl::StartConfig start = s;
      start.robot = {s.ball_x - back * std::cos(heading), s.ball_y - back * std::sin(heading), heading * kDegPerRad};
      const double lo = std::min(start.robot.x, start.robot.y), hi = std::max(start.robot.x, start.robot.y);
      if (lo < kEdgeMargin || hi > vbrl::field::kSide - kEdgeMargin) continue;
      ++tried;
      if (push(start, level, keeper_x) != vbrl::Outcome::kGoal) continue;
      any = true;
      ++scored;
      const double off_deg = std::abs(std::remainder((heading - to_goal) * kDegPerRad, 360.0));
      ++off_line[std::size_t(std::min(17, int(off_deg / 5.0)))];
    }
    reachable += any;
  }
  const nlohmann::json out{{"difficulty", difficulty}, {"keeper", keeper_name}, {"starts", starts}, {"directions", directions},
                           {"reachable", double(reachable) / starts}, {"headings_tried", tried}, {"headings_scoring", scored},
                           {"scoring_off_line_5deg_bins", off_line}};
  std::cout << out.dump() << "\n";
  return 0;
}
