// sim_fleet.h: K simulated robots in one process, each a separate DDS agent of qserver.
// One thread drives them all: it waits on a waitset for actions and missions, steps the
// robot each one is for, and writes that robot's next report; while the server answers
// one robot the others are simulated, so K robots keep the control loop busy. Used by
// sim_agent.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "robot_agent/link/outcome_tally.h"
#include "robot_agent/sim/sim_robot.h"

namespace vbrl {

struct FleetSummary;

struct FleetOptions {
  int domain = 0;
  int count = 1;                 // K robots
  long long episodes = 100;      // total episodes over all K robots
  std::uint64_t seed = 1;        // evaluation starts and vision noise
  bool eval = false;             // greedy, no learning, starts from the seed at `difficulty`
  double difficulty = 1.0;       // difficulty d of evaluation starts (docs/EVALUATION.md)
  double resend_after_s = 1.0;   // an unanswered report or mission request is sent again
  double connect_timeout_s = 20.0;
  std::string id_prefix;         // agent ids are "<prefix>-<random 16 hex>-<k>"; default prefix sim-<host>-<pid>
  std::string trace_path;        // CSV of every primitive (pose, ball, action, states), empty = none
  std::string states = "auto";   // state layout: auto (the server's), paper, rich or a spec
  std::string server_id;         // the qserver to attach to (its status' server_id); empty = the first heard
  std::string role;              // the server's role the robots learn in (server/roles.h); empty = its first, the shooter
  SimRobotConfig robot;
  // Reports of one pass of the loop go as StateBatch samples (vbrl/state_batch) rather than one
  // sample each (vbrl/state; sim_agent --single).
  bool batch = true;
  // Batches a full round of the fleet is cut into: 1 sends one pass's reports together; 2 sends
  // the first half as soon as it is gathered, so the server answers it while the second half
  // is simulated (pipelining, sim_agent --batch-split).
  int batch_split = 1;
  // Called on run_fleet's thread after each pass of its loop (about every 50 ms) with the counts
  // so far, e.g. for sim_agent's progress line; it only observes.
  std::function<void(const FleetSummary& so_far)> on_progress;
};

struct FleetSummary {
  OutcomeTally outcomes;         // how the episodes ended
  long long primitives = 0, actions = 0, capped = 0;
  long long exchanges = 0;       // state reports answered by an action
  long long resends = 0;
  long long bad_actions = 0;     // answers out of the action range: each ended its episode
  long long foreign = 0;         // actions and missions from a participant other than the server's, dropped
  long long server_conflicts = 0;  // statuses under the server's id from another writer while it lived, not followed
  long long bad_missions = 0;    // the server's missions with a start out of range or not finite, refused
  long long view_flood_pauses = 0;  // times the view-request reader was closed on a participant's flood (sim_view.h)
  long long fresh_ids = 0;       // ids given up as refused (owned by another participant), each replaced
  VisionStats vision;
  double wall_s = 0;
  std::string states;            // the state layout the robots discretised in
  nlohmann::json to_json(const FleetOptions& o) const;
};

// Runs until `episodes` have finished or stop becomes true. Throws on DDS errors and when
// no server is found within connect_timeout_s.
FleetSummary run_fleet(const FleetOptions& options, const std::atomic<bool>& stop);

}  // namespace vbrl
