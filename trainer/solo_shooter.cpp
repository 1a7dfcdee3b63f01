// solo_shooter.cpp: the solo shooter's configuration and learning.
#include "trainer/solo_shooter.h"

#include <chrono>

#include "trainer/in_process_learning.h"

namespace vbrl {

SoloShooter::SoloShooter(const SoloShooterOptions& o) : options_(o), config_(preset_config(o.preset)) {
  if (!o.states.empty()) config_.states = StateLayout::parse(o.states);
  config_.seed = o.seed;
  robot_.discretiser.layout = config_.states;
  if (!o.keeper_curriculum.empty()) {
    OpponentCurriculumConfig oc;
    oc.levels = parse_keeper_levels(o.keeper_curriculum);
    oc.seed = o.seed;
    opponents_.emplace(oc);
  }
  learner_ = std::make_unique<Learner>(config_);
}

double SoloShooter::learn() {
  const auto t0 = std::chrono::steady_clock::now();
  learn_in_process(*learner_, robot_, {options_.episodes, 8, config_.seed, options_.threads, opponents_ ? &*opponents_ : nullptr});
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace vbrl
