// orbit_policy.cpp: the hand-written orbit policy over bearing layouts (orbit_policy.h).
#include "research/orbit_policy.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/action_space.h"
#include "common/camera.h"

namespace vbrl {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
enum Act { FF = 0, FS, FB, SF, SS, SB, BF, BS, BB };  // action_space.h: left * 3 + right

// Degrees, positive to the left: the centre of image position bin p of `positions`.
double bin_bearing_deg(int p, int positions) {
  const CameraConfig camera;  // the default camera: the bins are fractions of its width
  const double u_px = (p + 0.5) / positions * camera.image_width_px;
  return std::atan((camera.image_width_px / 2.0 - u_px) / focal_length_px(camera)) * kDegPerRad;
}

// Degrees: the centre of remembered sector k (0 ahead) of `sectors` on side 0 (left) or 1.
double sector_bearing_deg(int side, int k, int sectors) {
  const double b = (k + 0.5) * 180.0 / sectors;
  return side == 0 ? b : -b;
}

double wrap_deg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

int steer(double phi_deg, const OrbitConfig& c) {
  if (phi_deg > c.spin_deg) return BF;
  if (phi_deg < -c.spin_deg) return FB;
  if (phi_deg > c.arc_deg) return SF;
  if (phi_deg < -c.arc_deg) return FS;
  return FF;
}

// The ball lost: face it when behind it, else keep it at +-orbit_deg and drive on.
int orbit(double phi_b, double delta, const OrbitConfig& c) {
  if (std::abs(delta) < c.tol_deg) return steer(phi_b, c);
  const double off = phi_b - (delta > 0 ? c.orbit_deg : -c.orbit_deg);
  if (off > c.band_deg) return BF;
  if (off < -c.band_deg) return FB;
  return FF;
}

}  // namespace

int orbit_action(const StateLayout& layout, const BinnedState& s, const OrbitConfig& c) {
  if (layout.bearing == 0)
    throw std::invalid_argument("orbit policy: layout '" + layout.name() + "' has no bearing sectors");
  const bool ball_known = s.ball_visible || s.ball_sector >= 0, goal_known = s.goal_visible || s.goal_sector >= 0;
  if (!ball_known || !goal_known) return BF;  // look round until both have been seen
  const double phi_b = s.ball_visible ? bin_bearing_deg(s.ball_pos, layout.positions)
                                      : sector_bearing_deg(s.ball_lost, s.ball_sector, layout.bearing);
  const double phi_g = s.goal_visible ? bin_bearing_deg(s.goal_pos, layout.positions)
                                      : sector_bearing_deg(s.goal_lost, s.goal_sector, layout.bearing);
  const bool near = s.ball_visible && (s.ball_size == 0 || s.ball_size == 3);  // N or T
  if (s.ball_visible && s.goal_visible) {
    if (!layout.relative || s.rel == 1 || !near) return steer(phi_b, c);
    return s.rel == 0 ? SF : FS;
  }
  double delta = wrap_deg(phi_g - phi_b);
  if (std::abs(delta) > 150.0) delta = 179.0;
  if (!s.ball_visible) return orbit(phi_b, delta, c);
  if (!near || std::abs(delta) < c.tol_deg) return steer(phi_b, c);
  return delta > 0 ? FB : BF;  // turn the ball out of view on the orbit's side
}

QValues orbit_table(const StateLayout& layout, const OrbitConfig& config) {
  QValues q = QValues::Zero(layout.count(), kNumActions);
  for (int i = 0; i < layout.count(); ++i)
    if (layout.valid(i)) q(i, orbit_action(layout, layout.state(i), config)) = 1.0;
  return q;
}

}  // namespace vbrl
