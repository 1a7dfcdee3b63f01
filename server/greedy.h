// greedy.h: the one greedy rule, the action the server answers in evaluation episodes (the
// learned policy): the best value of Q(s, .), ties broken by a fixed rotation per state,
//     greedy(s) = ties[(7 s) mod n],  ties = the n actions of highest value, in action order.
// Deterministic, so a policy is a function of its table, and an untrained (all-zero) row does
// not always answer "FF". Used by the Learner (evaluation and qctl policy), qctl table and,
// through the Learner, the policy search. Learning episodes break ties at random instead
// (action_selection.h): that is part of exploration, not of the policy.
#pragma once

#include "common/action_space.h"

namespace vbrl {

// The actions of highest value in `values` (one per action), leaving out `excluded` (-1: none);
// returns how many were written to ties. A NaN is never best; when every value is NaN (never
// written by the learner) every action but `excluded` ties, so the choice is never empty.
int best_actions(const double* values, int excluded, int (&ties)[kNumActions]);

// The greedy rule above over `values` (Q(state, .), or scores ranked like it) in `state`.
int greedy_action(const double* values, int state, int excluded = -1);

}  // namespace vbrl
