// curve_series.h: the learning curve's series, computed from a store's learning episodes in
// arrival order: the moving success rate, the accumulated goals and the curriculum stage as
// it stood (the highest mission stage seen so far). Shared by learning_curve (the PNG) and
// qexport (curve.csv), so the two never disagree.
#pragma once

#include <vector>

#include "server/episode_record.h"

namespace vbrl {

// rate[k] = goals / episodes over learning episodes max(0, k - window + 1) .. k (fewer at the
// start); a fraction in [0, 1]. window must be positive.
std::vector<double> moving_success_rate(const std::vector<EpisodeRecord>& learning, int window);

// goals[k] = goals scored in learning episodes 0 .. k.
std::vector<long> accumulated_goals(const std::vector<EpisodeRecord>& learning);

// stage[k] = the curriculum's stage after episode k: the highest mission stage of episodes
// 0 .. k. It never goes back; missions replayed from earlier stages (qserver --replay) do not
// lower it.
std::vector<int> curriculum_stages(const std::vector<EpisodeRecord>& learning);

}  // namespace vbrl
