// field_lines.cpp: the field's line strips and their area in the camera's bottom band (see the header).
#include "common/field_lines.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/field.h"
#include "common/polygon2d.h"
#include "common/scene_projection.h"

namespace vbrl {
namespace {

constexpr int kCircleArcs = 36;
constexpr double kCircleRadius = 25.0;
const Eigen::Vector2d kCentre(field::kSide / 2, field::kSide / 2);

// The strip of width w along the segment a -> b, on its left (counter-clockwise corners).
FloorStrip strip(Eigen::Vector2d a, Eigen::Vector2d b, double w) {
  const Eigen::Vector2d along = (b - a).normalized();
  const Eigen::Vector2d left(-along.y(), along.x());
  return {a, b, b + w * left, a + w * left};
}

std::vector<FloorStrip> make_strips() {
  const double s = field::kSide, w = kLineWidth;
  std::vector<FloorStrip> lines = {
      strip({0, 0}, {s, 0}, w), strip({s, 0}, {s, s}, w), strip({s, s}, {0, s}, w), strip({0, s}, {0, 0}, w),  // sides, inside
      strip({0, s / 2 - w / 2}, {s, s / 2 - w / 2}, w),                                                          // half-way line
  };
  const double x0 = field::kGoalLeftPostX - 30, x1 = field::kGoalRightPostX + 30, y0 = s - 30;  // the goal area
  lines.push_back(strip({x0, s}, {x0, y0}, w));
  lines.push_back(strip({x0, y0}, {x1, y0}, w));
  lines.push_back(strip({x1, y0}, {x1, s}, w));
  for (int k = 0; k < kCircleArcs; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kCircleArcs, a1 = 2 * std::numbers::pi * (k + 1) / kCircleArcs;
    lines.push_back(strip(kCentre + kCircleRadius * Eigen::Vector2d(std::cos(a0), std::sin(a0)),
                          kCentre + kCircleRadius * Eigen::Vector2d(std::cos(a1), std::sin(a1)), w));
  }
  return lines;
}

// Distance from p to the segment a -> b, field units.
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::span<const FloorStrip> field_line_strips() {
  static const std::vector<FloorStrip> strips = make_strips();
  return strips;
}

// The band sees the floor at depths Z (camera frame) from f h / (H/2) to f h / (top - H/2) and
// at most Z tan(hfov/2) to either side: no point of it is farther from the optical centre's
// foot than `reach`. A strip none of whose points is within reach (its centre line farther
// than reach + w) cannot reach the band.
double line_band_area_px2(const CameraView& view, double ball_x, double ball_y) {
  const CameraConfig& camera = view.config();
  const double top = line_band_top_px(camera), half_h = 0.5 * camera.image_height_px;
  const double z_far = view.focal_px() * camera.height / (top - half_h);
  const double reach = z_far * std::hypot(1.0, 0.5 * camera.image_width_px / view.focal_px()) + kLineWidth;
  const Eigen::Vector2d foot = view.centre().head<2>();
  const std::span<const FloorStrip> strips = field_line_strips();
  const std::size_t straight = strips.size() - kCircleArcs;
  const bool circle_near = (foot - kCentre).norm() <= kCircleRadius + reach;
  // The ball hides band pixels only when some of it stands within the band's reach.
  const bool ball_near = (Eigen::Vector2d(ball_x, ball_y) - foot).norm() <= reach + field::kBallRadius;
  double total = 0.0;
  ConvexPolygon ball;
  bool ball_projected = !ball_near;
  for (std::size_t i = 0; i < strips.size(); ++i) {
    if (i >= straight && !circle_near) break;
    const FloorStrip& s = strips[i];
    if (distance_to_segment(foot, s[0], s[1]) > reach) continue;
    const ConvexPolygon in_band =
        clip_to_rectangle(project_floor_quad(view, s), 0.0, top, camera.image_width_px, camera.image_height_px);
    if (in_band.empty()) continue;
    if (!ball_projected) {
      ball = project_ball(view, ball_x, ball_y);
      ball_projected = true;
    }
    total += area(in_band) - (ball.empty() ? 0.0 : area(intersect(in_band, ball)));
  }
  return total;
}

}  // namespace vbrl
