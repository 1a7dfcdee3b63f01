// expert_against_keeper.cpp: the expert's primitives with the keeper driven before each.
#include "research/expert_against_keeper.h"

#include "robot_agent/sim/keeper_script.h"

namespace vbrl {

Outcome play_expert_against_keeper(const ExpertConfig& config, const StartConfig& start, std::uint32_t episode,
                                   KeeperPlayer& keeper) {
  SimWorld world;
  world.reset(start);
  const int index = KeeperScript(KeeperLevel{0.0}, PhysicsConfig{}).join(world, kKeeperAgentId);
  keeper.begin(episode);
  Outcome outcome = Outcome::kRunning;
  while (outcome == Outcome::kRunning) {
    keeper.drive(world, index);
    outcome = world.step(wheel_command(expert_action(config, world.robot(), world.ball_x(), world.ball_y())));
  }
  keeper.finish(world, outcome);
  return outcome;
}

}  // namespace vbrl
