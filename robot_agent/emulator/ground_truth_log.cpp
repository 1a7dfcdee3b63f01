// ground_truth_log.cpp: the CSV rows of robot_emulator --log (ground_truth_log.h).
#include "robot_agent/emulator/ground_truth_log.h"

#include <stdexcept>

#include "robot_agent/real/motor_line.h"

namespace vbrl {

GroundTruthLog::GroundTruthLog(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw std::runtime_error("ground truth log: cannot write " + path);
  out_.precision(8);
  out_ << "t_s,episode,robot_x,robot_y,robot_heading_deg,ball_x,ball_y,true_state,motor,outcome,sent\n";
}

void GroundTruthLog::row(double t_s, const EmulatedField& field, WheelCommand in_force, bool sent) {
  const SimWorld& w = field.world();
  std::string motor = motor_line(in_force);
  motor.pop_back();  // no LF inside a CSV field
  out_ << t_s << ',' << field.episode() << ',' << w.robot().x << ',' << w.robot().y << ',' << w.robot().heading_deg << ','
       << w.ball_x() << ',' << w.ball_y() << ',' << field.true_state() << ',' << motor << ',' << outcome_name(field.outcome()) << ','
       << int(sent) << '\n';
  if (!out_) throw std::runtime_error("ground truth log: write to " + path_ + " failed");
}

}  // namespace vbrl
