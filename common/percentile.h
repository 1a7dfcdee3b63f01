// percentile.h: the nearest-rank percentile of sorted figures, as vbrl's latency figures
// (loop_latency's rows, robot_emulator's frame-to-motor-line times) report them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace vbrl {

// The smallest of `sorted` (ascending, not empty) with at least p percent of them at or
// below it; p in (0, 100].
inline double percentile(const std::vector<double>& sorted, double p) {
  const std::size_t rank = std::size_t(std::ceil(p / 100.0 * double(sorted.size())));
  return sorted[std::min(std::max<std::size_t>(rank, 1), sorted.size()) - 1];
}

}  // namespace vbrl
