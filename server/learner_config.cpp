// learner_config.cpp: the config document stored with every run (learner_config.h).
#include "server/learner_config.h"

namespace vbrl {

nlohmann::json to_json(const LearnerConfig& c) {
  nlohmann::json j = {{"alpha", c.alpha},
          {"gamma", c.gamma},
          {"lambda", c.lambda},
          {"sarsa", c.sarsa},
          {"alpha_visits", c.alpha_visits},
          {"alpha_floor", c.alpha_floor},
          {"replay", c.replay},
          {"chatter_rule", c.chatter_rule},
          {"loop_decay", c.loop_decay},
          {"seed", c.seed},
          {"states", c.states.name()},
          {"state_count", c.states.count()},
          {"state_layout_code", c.states.code()},
          {"epsilon_start", c.exploration.start},
          {"epsilon_floor", c.exploration.floor},
          {"epsilon_decay_episodes", c.exploration.decay_episodes},
          {"curriculum", curriculum_name(c.curriculum.kind)},
          {"stages", c.curriculum.stages},
          {"stage_window", c.curriculum.window},
          {"advance_success", c.curriculum.advance_success}};
  // Only when set: the documents of runs with the paper's zero start stay as they were.
  if (c.initial_q != 0.0) j["initial_q"] = c.initial_q;
  if (c.out_reward != 0.0) j["out_reward"] = c.out_reward;
  return j;
}

}  // namespace vbrl
