// preset.h: the named learning configurations the reproduction reports side by side, each a
// whole LearnerConfig, its state layout included (qserver --preset and learn_in_process
// --preset start from one; config_overrides.h then applies the options given on the command
// line; the search tools take beyond's evaluation rules from it).
//   paper:  the 1994 protocol: 319 states, constant alpha, plain LEM (LearnerConfig's defaults);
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
//           max over aliased states overrates it (docs/DESIGN.md, "What limits success from d = 1").
//   rich-optimistic: rich with every Q(s, a) starting at 0.3 (optimistic initial values)
//           instead of 0, so each state's untried actions are tried before it settles.
//   rich-far: rich-optimistic with gamma 0.97 for 0.95: a goal k actions away is worth
//           0.97^k, so the long approaches of d = 1 starts keep more of their value.
//   rich-319: rich's learning and rules on the paper's 319 states (the layout "paper").
//   rich-far-gate: rich-far in "bearing=6,walls=1,gate=2": the same states, with a memory
//           that takes a sighting only when it agrees with its prediction or with the next
//           frame's, and a state reported only once two frames running give it, so a camera
//           that misreads one frame neither moves the memory nor is acted on.
//   rich-far-hold: rich-far in "bearing=6,walls=1,gate=3": rich-far-gate whose memory moves a
//           known object only once four sightings running agree.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "server/learner_config.h"

namespace vbrl {

// The preset names, in the order above.
const std::vector<std::string>& preset_names();

// The preset's whole config; std::invalid_argument naming the known presets for any other name.
LearnerConfig preset_config(std::string_view name);

}  // namespace vbrl
