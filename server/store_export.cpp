// store_export.cpp: the CSV writers of store_export.h.
#include "server/store_export.h"

#include <fmt/format.h>

#include <cstddef>

#include "common/action_space.h"
#include "server/curve_series.h"
#include "server/greedy.h"

namespace vbrl {
namespace {

std::string number(double value) { return fmt::format("{}", value); }  // shortest round-trip text

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

void write_curve_csv(const std::vector<EpisodeRecord>& learning, int window, std::ostream& out) {
  const std::vector<double> rate = moving_success_rate(learning, window);
  const std::vector<long> goals = accumulated_goals(learning);
  const std::vector<int> stages = curriculum_stages(learning);
  out << "episode,stage,mission_stage,difficulty,goal,goals_total,success_rate,epsilon,wall_s\n";
  for (std::size_t k = 0; k < learning.size(); ++k) {
    const EpisodeRecord& r = learning[k];
    out << k + 1 << ',' << stages[k] << ',' << r.stage << ',' << number(r.difficulty) << ',' << int(r.goal) << ','
        << goals[k] << ',' << number(rate[k]) << ',' << number(r.epsilon) << ',' << number(r.wall_s) << '\n';
  }
}

void write_episodes_csv(const std::vector<EpisodeRecord>& episodes, std::ostream& out) {
  out << "agent_id,episode,eval,stage,difficulty,goal,truncated,actions,primitives,epsilon,wall_s\n";
  for (const EpisodeRecord& r : episodes) {
    out << csv_field(r.agent_id) << ',' << r.episode << ',' << int(r.eval) << ',' << r.stage << ','
        << number(r.difficulty) << ',' << int(r.goal) << ',' << int(r.truncated) << ',' << r.actions << ','
        << r.primitives << ',' << number(r.epsilon) << ',' << number(r.wall_s) << '\n';
  }
}

void write_table_csv(const Checkpoint& checkpoint, std::ostream& out) {
  out << "state,label";
  for (int a = 0; a < kNumActions; ++a) out << ',' << action_label(a);
  out << ",greedy\n";
  const StateLayout& layout = checkpoint.states;
  for (int s = 0; s < layout.count(); ++s) {
    if (!layout.valid(s)) continue;  // indices that name no state (a lost object's relation) have no row
    const double* q = checkpoint.q.row(s).data();
    out << s << ',' << csv_field(layout.label(s));
    for (int a = 0; a < kNumActions; ++a) out << ',' << number(q[a]);
    out << ',' << action_label(greedy_action(q, s)) << '\n';
  }
}

}  // namespace vbrl
