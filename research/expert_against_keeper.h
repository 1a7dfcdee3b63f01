// expert_against_keeper.h: the true-geometry expert shooter (expert_controller.h) as a
// scripted shooter for the learning keeper (trainer/keeper_learning.h, learn_keeper
// --scripted-shooter-share): one episode of the expert alone against the keeper on a fresh
// field, the keeper on its line where the scripted keeper stands (keeper_script.h). The
// expert is keeper-blind: it aims at the goal's centre through the keeper, pushing behind the
// ball on the goal-ball line.
#pragma once

#include <cstdint>

#include "common/start_sampler.h"
#include "research/expert_controller.h"
#include "trainer/keeper_learning.h"

namespace vbrl {

// Plays episode `episode` of the keeper against the expert from `start`; returns the outcome.
Outcome play_expert_against_keeper(const ExpertConfig& config, const StartConfig& start, std::uint32_t episode,
                                   KeeperPlayer& keeper);

}  // namespace vbrl
