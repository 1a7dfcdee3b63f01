// preset.h: the named learning configurations the reproduction reports side by side
// (qserver --preset; learn_in_process runs beyond's). A preset sets only the options the
// command line did not give.
//   paper:  the 1994 protocol: 319 states, constant alpha, plain LEM;
//   beyond: the same 319 states, visit-count alpha down to a low floor, easy missions
//           replayed, Watkins' Q(lambda) with lambda 0.8, and the chatter and loop rules
//           (loop decay 0.9) in evaluation;
//   rich:   beyond's learning with the ball's image position against the goal's mouth
//           added to the paper's bins (layout "relative=1", 957 rows): of the richer
//           layouts tried, the one that scored best from d = 1 averaged over seeds (README).
#pragma once

#include <functional>
#include <string>

#include "learner.h"

namespace vbrl {

// given("--lambda") is true when the command line set that option (it is then left alone).
// Returns the preset's state layout spec ("paper" or "relative=1").
std::string apply_preset(const std::string& preset, LearnerConfig& config,
                         const std::function<bool(const char* option)>& given);

}  // namespace vbrl
