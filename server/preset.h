// preset.h: the named learning configurations the reproduction reports side by side
// (qserver --preset; learn_in_process runs beyond's). A preset sets only the options the
// command line did not give.
//   paper:  the 1994 protocol: 319 states, constant alpha, plain LEM;
//   beyond: the same 319 states, visit-count alpha down to a low floor, easy missions
//           replayed, Watkins' Q(lambda) with lambda 0.8, and the chatter and loop rules
//           (loop decay 0.9) in evaluation;
//   rich:   beyond's rules with SARSA(lambda) for Watkins' Q(lambda) (lambda 0.95, gamma
//           0.95) and a slower loop rule (loop decay 0.98), in the layout "bearing=6,walls=1"
//           (2640 rows: objects in view in the paper's bins, lost ones by the bearing the robot
//           dead-reckons for them, in 30-degree sectors, each view with the field's edge near
//           ahead, near behind or neither, from the field pose the robot infers from the goal's
//           posts).
//           The on-policy target values a memoryless policy by what it scores, where Watkins'
//           max over aliased states overrates it (README, "What limits success from d = 1").
#pragma once

#include <functional>
#include <string>

#include "server/learner.h"

namespace vbrl {

// given("--lambda") is true when the command line set that option (it is then left alone).
// Returns the preset's state layout spec ("paper" or "bearing=6,walls=1").
std::string apply_preset(const std::string& preset, LearnerConfig& config,
                         const std::function<bool(const char* option)>& given);

}  // namespace vbrl
