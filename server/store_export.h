// store_export.h: a store's contents as CSV files for users' own plotting tools (qexport):
//   curve.csv     one row per learning episode, in arrival order at the server:
//                 episode (1-based), stage (the curriculum's, highest so far), mission_stage,
//                 difficulty, goal (0/1), goals_total, success_rate (moving, over `window`
//                 learning episodes), epsilon, wall_s
//   episodes.csv  the episode log, every row, learning and evaluation, in arrival order:
//                 agent_id, episode (agent-local), eval, stage, difficulty, goal, truncated,
//                 actions, primitives, epsilon, wall_s
//   table.csv     one row per state of the table's layout: state (index), label (state_layout.h),
//                 the Q value of each of the 9 actions (columns named by action_space.h's labels,
//                 FF..BB), greedy (greedy.h's rule)
// RFC 4180 CSV: a header line, comma-separated, a field with a comma or quote quoted; numbers
// in the shortest text that reads back to the same double.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "server/episode_record.h"
#include "server/store.h"

namespace vbrl {

// A CSV field: as is, or in double quotes (inner quotes doubled) when it holds , " or a newline.
std::string csv_field(const std::string& text);

// window: learning episodes in the moving success rate (positive).
void write_curve_csv(const std::vector<EpisodeRecord>& learning, int window, std::ostream& out);
void write_episodes_csv(const std::vector<EpisodeRecord>& episodes, std::ostream& out);
void write_table_csv(const Checkpoint& checkpoint, std::ostream& out);

}  // namespace vbrl
