// preset.cpp: the values of the presets (preset.h).
#include "server/preset.h"

namespace vbrl {

std::string apply_preset(const std::string& preset, LearnerConfig& config,
                         const std::function<bool(const char* option)>& given) {
  const bool beyond = preset != "paper", rich = preset == "rich";
  if (!given("--alpha-visits")) config.alpha_visits = beyond ? 100.0 : 0.0;
  if (!given("--alpha-floor")) config.alpha_floor = beyond ? 0.005 : config.alpha_floor;
  if (!given("--replay")) config.replay = beyond ? 0.25 : 0.0;
  if (!given("--sarsa")) config.sarsa = rich;
  if (!given("--lambda")) config.lambda = rich ? 0.95 : beyond ? 0.8 : 0.0;
  if (!given("--gamma") && rich) config.gamma = 0.95;  // else the paper's 0.8, or as configured
  if (!given("--chatter-rule")) config.chatter_rule = beyond;
  // rich's loop rule waits longer before it turns to the next-best action: in its states a loop
  // through several states is often the way round the ball (measured: README, "What limits
  // success from d = 1", the loop rule, slower).
  if (!given("--loop-decay")) config.loop_decay = rich ? 0.98 : beyond ? 0.9 : 1.0;
  return rich ? "bearing=6,walls=1" : "paper";
}

}  // namespace vbrl
