// sim_starts.h: a start configuration written out in one call, for the simulator tests.
#pragma once

#include "common/start_sampler.h"

namespace vbrl {

// Robot centre (rx, ry) facing `heading` degrees, ball centre (bx, by), field units.
inline StartConfig at(double rx, double ry, double heading, double bx, double by) {
  StartConfig s;
  s.robot = {rx, ry, heading};
  s.ball_x = bx;
  s.ball_y = by;
  return s;
}

}  // namespace vbrl
