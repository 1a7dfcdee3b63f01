// trace_csv_writer.h: writes the per-primitive trace CSV that report/trace_csv.h reads
// (draw_paths, table1_log): its header and one row per primitive. sim_agent --trace and
// learn_in_process --trace write through it, so both files have the one format:
//   run_episode,agent,primitive,action,state,true_state,misdetected,
//   robot_x,robot_y,robot_heading_deg,ball_x,ball_y
// (field units, heading in degrees; states as the layout labels them).
#pragma once

#include <fstream>
#include <string>

#include "common/state_layout.h"
#include "robot_agent/sim/sim_robot.h"

namespace vbrl {

class TraceCsvWriter {
 public:
  // Opens path and writes the header; throws std::runtime_error naming the file if it cannot.
  TraceCsvWriter(const std::string& path, const StateLayout& layout);

  // One primitive of episode run_episode (the start's index in the run) of robot `agent`.
  void write(long run_episode, const std::string& agent, const PrimitiveTrace& t);

 private:
  std::ofstream out_;
  StateLayout layout_;
};

}  // namespace vbrl
