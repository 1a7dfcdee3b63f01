// q_table.h: the action-value function Q(s, a) over the states of a layout (the paper's 319,
// or a richer one, state_layout.h) x 9 actions: its values and their hash. Owned by the
// server's Learner, changed only by the TD update (td_update.h); the store persists it, qctl
// reads it.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "common/action_space.h"
#include "common/state_layout.h"

namespace vbrl {

// Row s holds Q(s, .) for the 9 actions (row-major so a state's values are contiguous); one
// row per state index of the layout.
using QValues = Eigen::Matrix<double, Eigen::Dynamic, kNumActions, Eigen::RowMajor>;

class QTable {
 public:
  explicit QTable(int states = StateLayout::paper().count()) { values_.setZero(states, kNumActions); }  // the paper: "usually 0"
  explicit QTable(const QValues& values) : values_(values) {}

  double value(int state, int action) const { return values_(state, action); }
  double max_value(int state) const { return values_.row(state).maxCoeff(); }
  const double* row(int state) const { return values_.row(state).data(); }  // Q(state, .), kNumActions values
  void set(int state, int action, double q) { values_(state, action) = q; }

  const QValues& values() const { return values_; }
  int states() const { return int(values_.rows()); }
  bool valid_state(long long s) const { return s >= 0 && s < values_.rows(); }
  void replace(const QValues& values) { values_ = values; }

  // FNV-1a over the raw bytes of every value: equal hashes mean bit-identical tables.
  std::uint64_t hash() const;

 private:
  QValues values_;
};

}  // namespace vbrl
