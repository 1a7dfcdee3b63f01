// action_repeater.h: one action of the paper's section 4.1b, the answer to the state-action
// deviation problem: the action's primitive (1/30 s of one wheel command) is repeated until
// the discretised state changes, the episode ends, or the repetition cap is hit. It owns the
// discretiser, so the robot's memory of lost objects (bearing layouts), or a goalkeeper's
// place (goalie layouts), follows every primitive's command. The same repeater drives the simulated and the real body (body.h).
#pragma once

#include <cstdint>

#include "common/camera.h"
#include "common/discretiser.h"
#include "robot_agent/link/body.h"

namespace vbrl {

struct ActionResult {
  int state = 0;              // s' as the (possibly noisy) camera discretised it
  double reward = 0;          // the end's reward (common/outcome.h): a shooter's 1 on a goal, a goalie layout's keeper_reward; else 0
  bool terminated = false;    // goal, ball out or robot out (goalie layouts: any end, the shooter's episode's)
  bool truncated = false;     // the episode's time (or a real run) ran out
  bool capped = false;        // repetition cap hit without a state change
  std::uint32_t primitives = 0;
  Outcome outcome = Outcome::kRunning;
};

class ActionRepeater {
 public:
  // repeat_cap: most primitives one action repeats (30 = 1 s). An action that reaches it
  // without a state change is reported as the transition s -> s with reward 0 (capped).
  ActionRepeater(const DiscretiserConfig& discretiser, const CameraConfig& camera, int repeat_cap);

  // A new episode: the memory of lost objects is cleared; returns the first frame's state.
  int begin(const ImageFeatures& first);

  // Executes `action` on `body`; after every primitive on_primitive(state) is called with the
  // state that frame gave (traces, misdetection counts).
  template <typename OnPrimitive>
  ActionResult execute(Body& body, int action, OnPrimitive&& on_primitive) {
    const WheelCommand command = wheel_command(action);
    const int before = state_;
    ActionResult r;
    Outcome outcome = Outcome::kRunning;
    do {
      const Sight sight = body.primitive(command);
      outcome = sight.outcome;
      see(command, sight);
      ++r.primitives;
      on_primitive(state_);
    } while (outcome == Outcome::kRunning && state_ == before && int(r.primitives) < repeat_cap_);
    return result(r, outcome, before);
  }
  ActionResult execute(Body& body, int action) {
    return execute(body, action, [](int) {});
  }

  int state() const { return state_; }
  int repeat_cap() const { return repeat_cap_; }

 private:
  void see(const WheelCommand& command, const Sight& sight);
  ActionResult result(ActionResult r, Outcome outcome, int before) const;

  Discretiser discretiser_;
  int repeat_cap_;
  int state_ = 0;
};

}  // namespace vbrl
