// sim_robot.h: one simulated robot as the agent loop sees it: a simulated body (sim_body.h)
// and the action repeater (action_repeater.h) behind "begin an episode" and "execute an
// action", plus what only a simulation can count: misdetections against the ground truth
// and a trace of every primitive. Used by sim_agent's fleet, the in-process trainer
// (trainer/) and the tests.
#pragma once

#include <cstdint>
#include <functional>

#include "common/start_sampler.h"
#include "robot_agent/link/action_repeater.h"
#include "robot_agent/sim/sim_body.h"

namespace vbrl {

// One primitive as it happened, for traces (Table-1 logs, path pictures).
struct PrimitiveTrace {
  int primitive;          // primitives since the episode began, from 1
  int action;             // 0..8
  int state;              // state seen after the primitive (noisy)
  int true_state;         // noise-free geometric state
  RobotPose robot;
  double ball_x, ball_y;
};

struct VisionStats {
  std::uint64_t frames = 0;       // frames discretised
  std::uint64_t misdetected = 0;  // frames whose state differs from the noise-free geometric one
};

class SimRobot {
 public:
  explicit SimRobot(const SimRobotConfig& config);

  // Places robot and ball, clears the robot's memory; returns the first state.
  int begin_episode(const StartConfig& start, std::uint64_t noise_seed);
  ActionResult execute(int action);

  // Everything an episode's future depends on: the body (world, ground truth, noise stream)
  // and the repeater (the robot's memory, its current state). A replay restores one, into a
  // robot of the same config, to resume an episode part-way (trainer/policy_search.cpp);
  // stats and the tracer are not part of it.
  struct Snapshot {
    SimBody::Snapshot body;
    ActionRepeater repeater;
  };
  Snapshot snapshot() const { return {body_.snapshot(), repeater_}; }
  void restore(const Snapshot& s);

  const SimWorld& world() const { return body_.world(); }
  SimBody& body() { return body_; }  // to drive a learning keeper on its field (sim_body.h)
  void set_keeper(std::optional<KeeperLevel> level) { body_.set_keeper(level); }  // between episodes (sim_body.h)
  const VisionStats& stats() const { return stats_; }
  void set_tracer(std::function<void(const PrimitiveTrace&)> tracer) { tracer_ = std::move(tracer); }

 private:
  void count(int state);  // one frame's state against the ground truth

  SimRobotConfig config_;
  SimBody body_;
  ActionRepeater repeater_;
  VisionStats stats_;
  std::function<void(const PrimitiveTrace&)> tracer_;
};

}  // namespace vbrl
