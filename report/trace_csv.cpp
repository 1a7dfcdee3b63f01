#include "report/trace_csv.h"

#include <fstream>

#include "common/field.h"

namespace vbrl::report {
namespace {

constexpr const char* kHeader =
    "run_episode,agent,primitive,action,state,true_state,misdetected,robot_x,robot_y,"
    "robot_heading_deg,ball_x,ball_y";
constexpr std::size_t kColumns = 12;

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

double parse_csv_number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InputError(where + ": not a number: '" + text + "'");
  return value;
}

bool TraceEpisode::goal() const {
  if (rows.empty()) return false;
  const TraceRow& last = rows.back();
  return last.ball_y > field::kGoalLineY && last.ball_x > field::kGoalLeftPostX &&
         last.ball_x < field::kGoalRightPostX;
}

bool TraceEpisode::starts_with_ball_lost() const {
  return !rows.empty() && split_state_label(rows.front().state).ball.rfind("lost", 0) == 0;
}

int TraceEpisode::misdetected_frames() const {
  int count = 0;
  for (const TraceRow& row : rows) count += row.misdetected;
  return count;
}

double TraceEpisode::seconds() const {
  return static_cast<double>(rows.size()) * field::kPrimitiveSeconds;
}

std::map<long, TraceEpisode> read_trace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read trace file " + path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file, expected a sim_agent --trace CSV");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader) {
    throw InputError(path + ":1: not a sim_agent --trace CSV (header is '" + line + "', expected '" +
                     kHeader + "')");
  }
  std::map<long, TraceEpisode> episodes;
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != kColumns) {
      throw InputError(where + ": " + std::to_string(f.size()) + " fields, expected " +
                       std::to_string(kColumns));
    }
    const long id = static_cast<long>(parse_csv_number(f[0], where));
    TraceRow row;
    row.primitive = static_cast<int>(parse_csv_number(f[2], where));
    row.action = f[3];
    row.state = f[4];
    row.true_state = f[5];
    row.misdetected = parse_csv_number(f[6], where) != 0;
    row.robot_x = parse_csv_number(f[7], where);
    row.robot_y = parse_csv_number(f[8], where);
    row.robot_heading_deg = parse_csv_number(f[9], where);
    row.ball_x = parse_csv_number(f[10], where);
    row.ball_y = parse_csv_number(f[11], where);
    try {  // reject a malformed label here, where the line number is known
      split_state_label(row.state);
      split_state_label(row.true_state);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    TraceEpisode& episode = episodes[id];
    episode.id = id;
    episode.agent = f[1];
    episode.rows.push_back(std::move(row));
  }
  if (episodes.empty()) throw InputError(path + ": no rows after the header");
  return episodes;
}

StateParts split_state_label(const std::string& label) {
  // "ball(<b>) goal(<g>)"
  const std::size_t ball_open = label.find("ball(");
  const std::size_t ball_close = label.find(')', ball_open);
  const std::size_t goal_open = label.find("goal(", ball_close);
  const std::size_t goal_close = label.find(')', goal_open);
  if (ball_open != 0 || ball_close == std::string::npos || goal_open == std::string::npos ||
      goal_close == std::string::npos) {
    throw InputError("not a state label: '" + label + "'");
  }
  return {label.substr(5, ball_close - 5), label.substr(goal_open + 5, goal_close - goal_open - 5)};
}

}  // namespace vbrl::report
