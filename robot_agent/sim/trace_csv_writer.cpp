// trace_csv_writer.cpp: the trace CSV's header and rows (format in the header file).
#include "robot_agent/sim/trace_csv_writer.h"

#include <stdexcept>

#include "common/action_space.h"

namespace vbrl {

TraceCsvWriter::TraceCsvWriter(const std::string& path, const StateLayout& layout) : out_(path), layout_(layout) {
  if (!out_) throw std::runtime_error("cannot write trace file " + path);
  out_ << "run_episode,agent,primitive,action,state,true_state,misdetected,robot_x,robot_y,robot_heading_deg,ball_x,ball_y\n";
}

void TraceCsvWriter::write(long run_episode, const std::string& agent, const PrimitiveTrace& t) {
  out_ << run_episode << ',' << agent << ',' << t.primitive << ',' << action_label(t.action) << ",\"" << layout_.label(t.state)
       << "\",\"" << layout_.label(t.true_state) << "\"," << (t.state != t.true_state) << ',' << t.robot.x << ',' << t.robot.y
       << ',' << t.robot.heading_deg << ',' << t.ball_x << ',' << t.ball_y << '\n';
}

}  // namespace vbrl
