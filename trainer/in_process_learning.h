// in_process_learning.h: learning without DDS: K simulated robots, each an in-process agent
// (in_process_agent.h) on the same agent link sim_agent's robots run, answered by one
// Learner in this thread. The robots take turns action by action (a robot between episodes
// asks for its mission and sends its first report in its turn), so a run is deterministic for
// its options and 15000 episodes take seconds. Used by learn_in_process and the tests.
// Each turn, the robots' actions are simulated first (on config.threads threads: a robot's
// simulation reads nothing the learner or another robot writes), then the learner answers
// their reports and mission requests in robot order, as with one thread.
#pragma once

#include <cstdint>

#include "robot_agent/sim/sim_robot.h"
#include "server/learner.h"
#include "trainer/opponent_curriculum.h"

namespace vbrl {

struct InProcessLearningConfig {
  long long episodes = 15000;  // learning episodes over all robots
  int robots = 8;              // simulated robots taking turns
  std::uint64_t seed = 1;      // vision noise: episode n (from 1) has noise seed n * 7919 + seed
  int threads = 1;             // threads simulating the robots' actions of a turn (round_pool.h); no result depends on it
  // The keeper each episode meets (opponent_curriculum.h), drawn as it begins and told how it
  // ended; null: robot.keeper's, for every episode.
  OpponentCurriculum* opponents = nullptr;
};

// Runs the episodes with the learner answering; throws std::runtime_error if the learner
// refuses a mission request or leaves a report unanswered mid-episode.
void learn_in_process(Learner& learner, const SimRobotConfig& robot, const InProcessLearningConfig& config);

}  // namespace vbrl
