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

void learn_in_process(Learner& learner, const SimRobotConfig& robot, const InProcessLearningConfig& config) {
  InProcessChannel channel(learner);
  std::vector<std::unique_ptr<InProcessAgent>> agents;
  std::vector<std::uint32_t> episode(std::size_t(config.robots), 0);
  for (int i = 0; i < config.robots; ++i) {
    const AgentLinkConfig link{"robot-" + std::to_string(i), "", learner.config().states, AgentMode::kLearn};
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
        if (!agent.begin_mission(++episode[i], std::uint64_t(started) * 7919 + config.seed) || !agent.has_action()) {
          throw std::runtime_error("learn_in_process: the learner did not start robot-" + std::to_string(i) + "'s episode");
        }
        continue;
      }
      const ActionResult& r = results[i];
      agent.report(r);
      const bool ended = r.terminated || r.truncated;
      if (ended) ++finished;
      else if (!agent.has_action()) throw std::runtime_error("learn_in_process: a report of robot-" + std::to_string(i) + " went unanswered");
    }
  }
}

}  // namespace vbrl
