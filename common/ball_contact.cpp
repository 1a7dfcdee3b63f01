// ball_contact.cpp: the ball pushed out of a robot's box and bounced off it (ball_contact.h).
#include "common/ball_contact.h"

#include <algorithm>
#include <cmath>

#include "common/field.h"

namespace vbrl {

// In the box's frame: the closest point p, the normal n, the push out to touch, the impulse.
void bounce_ball_off_box(const BoxMotion& box, MovingBall ball, double restitution) {
  const double c = box.cos, s = box.sin;
  const double dx = ball.x - box.x, dy = ball.y - box.y;
  const double bx = c * dx + s * dy, by = -s * dx + c * dy;  // ball in robot frame
  const double hx = field::kRobotLength / 2.0, hy = field::kRobotWidth / 2.0;
  double px = std::clamp(bx, -hx, hx), py = std::clamp(by, -hy, hy);
  double nx = bx - px, ny = by - py;
  // hypot(nx, ny) >= max(|nx|, |ny|): a ball that far off in either axis does not touch.
  if (std::abs(nx) >= field::kBallRadius || std::abs(ny) >= field::kBallRadius) return;
  double dist = std::hypot(nx, ny);
  if (dist >= field::kBallRadius) return;
  if (dist < 1e-9) {  // centre inside the body: leave through the nearest face
    const double to_front = hx - bx, to_back = bx + hx, to_left = hy - by, to_right = by + hy;
    const double m = std::min({to_front, to_back, to_left, to_right});
    nx = ny = 0;
    if (m == to_front) { nx = 1; px = hx; }
    else if (m == to_back) { nx = -1; px = -hx; }
    else if (m == to_left) { ny = 1; py = hy; }
    else { ny = -1; py = -hy; }
    dist = 0;
  } else {
    nx /= dist;
    ny /= dist;
  }
  const double new_bx = px + nx * field::kBallRadius, new_by = py + ny * field::kBallRadius;
  ball.x = box.x + c * new_bx - s * new_by;
  ball.y = box.y + s * new_bx + c * new_by;
  // Surface velocity at p in the robot frame: (v - omega p_y, v_left + omega p_x).
  const double vpx = box.v_forward - box.omega * py, vpy = box.v_left + box.omega * px;
  const double vbx = c * ball.vx + s * ball.vy, vby = -s * ball.vx + c * ball.vy;
  const double rel_n = (vbx - vpx) * nx + (vby - vpy) * ny;
  if (rel_n >= 0) return;
  const double impulse = -(1.0 + restitution) * rel_n;
  const double nvbx = vbx + impulse * nx, nvby = vby + impulse * ny;
  ball.vx = c * nvbx - s * nvby;
  ball.vy = s * nvbx + c * nvby;
}

}  // namespace vbrl
