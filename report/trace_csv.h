// trace_csv.h: reads the per-primitive CSV that `sim_agent --trace FILE` writes, for the
// report tools (draw_paths, table1_log). One row per action primitive (1/30 s) of every robot:
//   run_episode,agent,primitive,action,state,true_state,misdetected,
//   robot_x,robot_y,robot_heading_deg,ball_x,ball_y
// Positions are in the field frame (field units, origin at a corner, x across, y towards the
// goal line y = 200); the heading is in degrees, 0 = +x, counter-clockwise. `state` is what the
// robot's vision saw after the primitive, `true_state` the noise-free geometric state.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace vbrl::report {

// An input file (trace or CSV) is missing, empty or malformed; the message names the file and
// line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TraceRow {
  int primitive = 0;       // primitives since the episode began, from 1
  std::string action;      // label of the primitive's action, "FS": left forward, right stop
  std::string state;       // seen after the primitive, "ball(C,F) goal(C,F,Fo)"
  std::string true_state;  // noise-free state after the primitive
  bool misdetected = false;
  double robot_x = 0, robot_y = 0;  // robot centre, field units
  double robot_heading_deg = 0;
  double ball_x = 0, ball_y = 0;    // ball centre, field units
};

// One episode of the trace: its rows in primitive order.
struct TraceEpisode {
  long id = 0;        // run_episode: the index of the start in the sim_agent run
  std::string agent;  // agent id of the robot that played it
  std::vector<TraceRow> rows;

  // The ball centre ended beyond the goal line between the posts (the simulator's success).
  bool goal() const;
  // The first frame did not see the ball ("ball(lost-L)" or "ball(lost-R)").
  bool starts_with_ball_lost() const;
  int misdetected_frames() const;
  double seconds() const;  // simulated time, primitives / 30
};

// All episodes of the file, by run_episode. Throws InputError.
std::map<long, TraceEpisode> read_trace(const std::string& path);

// Splits one CSV line into fields; a field may be double-quoted (then it may hold commas, and
// "" stands for one quote). Carriage returns are dropped.
std::vector<std::string> split_csv_line(const std::string& line);

// text as a number; where (e.g. "file:12") prefixes the message of the InputError thrown for
// anything else.
double parse_csv_number(const std::string& text, const std::string& where);

// The ball and goal parts of a state label: "ball(C,F) goal(lost-L)" -> {"C,F", "lost-L"}.
// Throws InputError for a label of another form.
struct StateParts {
  std::string ball;
  std::string goal;
};
StateParts split_state_label(const std::string& label);

}  // namespace vbrl::report
