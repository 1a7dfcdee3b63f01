// in_process_learning.cpp: the robots' turns.
#include "trainer/in_process_learning.h"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "trainer/in_process_agent.h"
#include "trainer/in_process_channel.h"
#include "trainer/round_pool.h"

namespace vbrl {
namespace {

// The opponent axis's part of one robot's episodes: the level it meets and whether its start
// curriculum was at the last stage, from the episode's beginning to its end.
struct OpponentEpisode {
  int level = 0;
  bool last_start_stage = false;
};

void meet_opponent(OpponentCurriculum& opponents, const Learner& learner, InProcessAgent& agent, OpponentEpisode& episode) {
  episode.level = opponents.draw();
  episode.last_start_stage = learner.curriculum().stage() + 1 >= learner.curriculum().stage_count();
  agent.robot().set_keeper(opponents.level(episode.level));
}

}  // namespace

void learn_in_process(Learner& learner, const SimRobotConfig& robot, const InProcessLearningConfig& config) {
  InProcessChannel channel(learner);
  std::vector<std::unique_ptr<InProcessAgent>> agents;
  std::vector<std::uint32_t> episode(std::size_t(config.robots), 0);
  std::vector<OpponentEpisode> opponent(std::size_t(config.robots));
  for (int i = 0; i < config.robots; ++i) {
    const AgentLinkConfig link = agent_link_config("robot-" + std::to_string(i), learner.config().states, AgentMode::kLearn);
    agents.push_back(std::make_unique<InProcessAgent>(link, robot, channel));
  }
  RoundPool pool(config.threads);
  std::vector<std::size_t> acting;             // the robots with an action this turn
  std::vector<ActionResult> results(agents.size());
  const std::function<void(int)> execute = [&](int k) { results[acting[std::size_t(k)]] = agents[acting[std::size_t(k)]]->execute(); };
  long long started = 0, finished = 0;
  while (finished < config.episodes) {
    acting.clear();
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (agents[i]->has_action()) acting.push_back(i);
    }
    pool.run(int(acting.size()), execute);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      InProcessAgent& agent = *agents[i];
      if (!agent.has_action()) {  // between episodes: the next one's mission and first report
        if (started >= config.episodes) continue;
        ++started;
        if (config.opponents) meet_opponent(*config.opponents, learner, agent, opponent[i]);
        if (!agent.begin_mission(++episode[i], std::uint64_t(started) * 7919 + config.seed) || !agent.has_action()) {
          throw std::runtime_error("learn_in_process: the learner did not start robot-" + std::to_string(i) + "'s episode");
        }
        continue;
      }
      const ActionResult& r = results[i];
      agent.report(r);
      const bool ended = r.terminated || r.truncated;
      if (ended && config.opponents) config.opponents->record(opponent[i].level, r.outcome == Outcome::kGoal, opponent[i].last_start_stage);
      if (ended) ++finished;
      else if (!agent.has_action()) throw std::runtime_error("learn_in_process: a report of robot-" + std::to_string(i) + " went unanswered");
    }
  }
}

}  // namespace vbrl
