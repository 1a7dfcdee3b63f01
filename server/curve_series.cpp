// curve_series.cpp: the learning curve's series (curve_series.h).
#include "server/curve_series.h"

#include <algorithm>
#include <cstddef>

namespace vbrl {

std::vector<double> moving_success_rate(const std::vector<EpisodeRecord>& learning, int window) {
  std::vector<double> rate(learning.size());
  int goals_in_window = 0;
  for (std::size_t k = 0; k < learning.size(); ++k) {
    goals_in_window += learning[k].goal;
    if (k >= static_cast<std::size_t>(window)) goals_in_window -= learning[k - window].goal;
    const double in_window = static_cast<double>(std::min<std::size_t>(k + 1, window));
    rate[k] = goals_in_window / in_window;
  }
  return rate;
}

std::vector<long> accumulated_goals(const std::vector<EpisodeRecord>& learning) {
  std::vector<long> goals(learning.size());
  long total = 0;
  for (std::size_t k = 0; k < learning.size(); ++k) goals[k] = total += learning[k].goal;
  return goals;
}

std::vector<int> curriculum_stages(const std::vector<EpisodeRecord>& learning) {
  std::vector<int> stages(learning.size());
  for (std::size_t k = 0; k < learning.size(); ++k) {
    stages[k] = k == 0 ? learning[k].stage : std::max(stages[k - 1], learning[k].stage);
  }
  return stages;
}

}  // namespace vbrl
