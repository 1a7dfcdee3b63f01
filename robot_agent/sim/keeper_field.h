// keeper_field.h: `sim_agent --field keeper`: K simulated fields over DDS, each with a shooter
// (robot 0, an agent of the server's first role) and a learning goalkeeper (robot 1, an agent
// of role `keeper_role`, keeper_body.h) on one world, both learning on one qserver (issue 29
// items 3 and 5 through real processes). Used by sim_agent.
//
// Each field steps its world primitive by primitive and pauses while either robot waits for
// its answer, so both see and act on the same world as the in-process co-learning does
// (trainer/keeper_learning.h's KeeperMatch, whose order this follows): before each primitive
// the keeper looks, and reports when its state changed or its action reached the repetition
// cap (the field waits for its answer), then slides; the world steps with the shooter's
// command; the shooter sees the frame and reports when its action is done (the field waits).
// When the world ends the episode the shooter reports it and the keeper reports its end,
// terminated, rewarded by keeper_reward. In learning each episode opens after both missions
// (the shooter's gives the start; the keeper's only counts its episode for exploration); in
// evaluation the starts are drawn from the seed at the difficulty, as sim_agent --eval's.
// Vision is the geometric camera without noise (the keeper's camera is geometric only).
// One thread drives every field from one waitset; while one field waits the others step.
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "robot_agent/link/outcome_tally.h"
#include "robot_agent/sim/keeper_body.h"
#include "robot_agent/sim/sim_body.h"

namespace vbrl {

struct KeeperFieldOptions {
  int domain = 0;
  int fields = 1;                 // K fields, a shooter and a keeper each
  long long episodes = 100;       // total episodes over all fields
  std::uint64_t seed = 1;         // evaluation starts
  bool eval = false;              // both greedy, nothing learned, starts from the seed at `difficulty`
  double difficulty = 1.0;
  double resend_after_s = 1.0;
  double connect_timeout_s = 20.0;
  std::string id_prefix;          // default sim-<host>-<pid>; shooter ids end -s<k>, keeper ids -k<k>
  std::string server_id;
  std::string keeper_role = "keeper";
  SimRobotConfig robot;           // the shooter's camera, physics, repetition cap (both robots')
  KeeperBodyConfig keeper;
};

struct KeeperFieldSummary {
  OutcomeTally outcomes;          // the shooter's episodes
  long long keeper_saves = 0;     // episodes that ended without a goal
  long long primitives = 0;
  long long shooter_exchanges = 0, keeper_exchanges = 0;  // reports answered by an action
  long long resends = 0, bad_actions = 0;
  double wall_s = 0;
  std::string shooter_states, keeper_states;
  nlohmann::json to_json(const KeeperFieldOptions& o) const;
};

// Runs until `episodes` have finished or stop becomes true. Throws on DDS errors, when no
// server is found within connect_timeout_s, and when it lacks the keeper role.
KeeperFieldSummary run_keeper_fields(const KeeperFieldOptions& options, const std::atomic<bool>& stop);

}  // namespace vbrl
