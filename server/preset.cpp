// preset.cpp: the values of the presets (preset.h).
#include "preset.h"

namespace vbrl {

std::string apply_preset(const std::string& preset, LearnerConfig& config,
                         const std::function<bool(const char* option)>& given) {
  const bool beyond = preset != "paper";
  if (!given("--alpha-visits")) config.alpha_visits = beyond ? 100.0 : 0.0;
  if (!given("--alpha-floor")) config.alpha_floor = beyond ? 0.005 : config.alpha_floor;
  if (!given("--replay")) config.replay = beyond ? 0.25 : 0.0;
  if (!given("--lambda")) config.lambda = beyond ? 0.8 : 0.0;
  if (!given("--chatter-rule")) config.chatter_rule = beyond;
  if (!given("--loop-decay")) config.loop_decay = beyond ? 0.9 : 1.0;
  const bool rich = preset == "rich";
  if (!given("--sarsa")) config.sarsa = rich;
  if (rich && !given("--lambda")) config.lambda = 0.95;
  if (rich && !given("--gamma")) config.gamma = 0.95;
  return rich ? "bearing=6" : "paper";
}

}  // namespace vbrl
