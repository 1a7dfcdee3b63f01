// preset.cpp: the values of the presets (preset.h).
#include "server/preset.h"

#include <stdexcept>

namespace vbrl {
namespace {

LearnerConfig paper() { return LearnerConfig{}; }

LearnerConfig beyond() {
  LearnerConfig c = paper();
  c.alpha_visits = 100.0;
  c.alpha_floor = 0.005;
  c.replay = 0.25;
  c.lambda = 0.8;
  c.chatter_rule = true;
  c.loop_decay = 0.9;
  return c;
}

LearnerConfig rich() {
  LearnerConfig c = beyond();
  c.sarsa = true;
  c.lambda = 0.95;
  c.gamma = 0.95;
  // rich's loop rule waits longer before it turns to the next-best action: in its states a loop
  // through several states is often the way round the ball (docs/DESIGN.md, "The action
  // rules"; the figures in docs/RESULTS.md section 10).
  c.loop_decay = 0.98;
  c.states = StateLayout::parse("bearing=6,walls=1");
  return c;
}

// rich's learning from optimistic initial values: every Q(s, a) starts at 0.3, above what
// most states far from the goal come to be worth, so the greedy answer in a state tries the
// actions not yet taken there before settling (docs/DESIGN.md, "The presets").
LearnerConfig rich_optimistic() {
  LearnerConfig c = rich();
  c.initial_q = 0.3;
  return c;
}

// rich-optimistic with a longer horizon: gamma 0.97 (docs/DESIGN.md, "The presets": six
// seeds, d = 1 learned 66.4% -> 72.1% at 15000 episodes, 72.1% -> 76.1% at 45000).
LearnerConfig rich_far() {
  LearnerConfig c = rich_optimistic();
  c.gamma = 0.97;
  return c;
}

// rich's on-policy learning and slower loop rule on the paper's 319 states: from d = 1 they
// learn what Watkins' Q(lambda) in beyond does not (docs/DESIGN.md, "The presets").
LearnerConfig rich_319() {
  LearnerConfig c = rich();
  c.states = StateLayout::paper();
  return c;
}

// rich-far that trusts one frame less: the layout key gate=2 (state_layout.h) takes a sighting
// into the dead-reckoned memory only inside a gate around its prediction or once two frames
// running agree, so a misread frame moves no remembered ball, goal or post, and reports a new
// state only once two frames running give it (docs/DESIGN.md, "What limits success from d = 1":
// four seeds, d = 1 learned 71.3% -> 84.4% clean, 9.5% -> 19.5% at render noise 0.4).
LearnerConfig rich_far_gate() {
  LearnerConfig c = rich_far();
  c.states = StateLayout::parse("bearing=6,walls=1,gate=2");
  return c;
}

// rich-far-gate whose memory holds what it knows: gate=3 (state_layout.h) moves a known
// object's remembered place only once four sightings running agree, so spurious far blobs that
// happen to agree two frames running no longer carry the goal away (docs/DESIGN.md, "What
// limits success from d = 1").
LearnerConfig rich_far_hold() {
  LearnerConfig c = rich_far();
  c.states = StateLayout::parse("bearing=6,walls=1,gate=3");
  return c;
}

// rich-far-hold that is wary of what it has not seen yet: wary=1 (state_layout.h) takes an
// object not yet known only once three sightings running agree, so a spurious red blob in two
// frames running no longer makes up a ball (docs/DESIGN.md, "What limits success from d = 1").
LearnerConfig rich_far_wary() {
  LearnerConfig c = rich_far();
  c.states = StateLayout::parse("bearing=6,walls=1,gate=3,wary=1");
  return c;
}

}  // namespace

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = {"paper", "beyond", "rich", "rich-optimistic", "rich-far", "rich-319", "rich-far-gate", "rich-far-hold", "rich-far-wary"};
  return names;
}

LearnerConfig preset_config(std::string_view name) {
  if (name == "paper") return paper();
  if (name == "beyond") return beyond();
  if (name == "rich") return rich();
  if (name == "rich-optimistic") return rich_optimistic();
  if (name == "rich-far") return rich_far();
  if (name == "rich-319") return rich_319();
  if (name == "rich-far-gate") return rich_far_gate();
  if (name == "rich-far-hold") return rich_far_hold();
  if (name == "rich-far-wary") return rich_far_wary();
  std::string known;
  for (const std::string& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown preset '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace vbrl
