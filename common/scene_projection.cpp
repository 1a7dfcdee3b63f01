// scene_projection.cpp: ball silhouette and goal quad, clipped and projected (see the header).
#include "scene_projection.h"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>

#include "field.h"

namespace vbrl {
namespace {

// A planar convex polygon in the camera frame, fixed storage like ConvexPolygon.
struct CameraPolygon {
  std::array<Eigen::Vector3d, kMaxPolygonVertices> v;
  int size = 0;
  void push(const Eigen::Vector3d& p) {
    assert(size < kMaxPolygonVertices);
    v[size++] = p;
  }
};

// Sutherland-Hodgman against the near plane z >= kNearPlaneDepth, then the pinhole; the
// clipped polygon is convex and wholly in front of the camera, so its image is convex.
ConvexPolygon clip_and_project(const CameraView& view, const CameraPolygon& poly) {
  CameraPolygon front;
  for (int i = 0; i < poly.size; ++i) {
    const Eigen::Vector3d& prev = poly.v[(i + poly.size - 1) % poly.size];
    const Eigen::Vector3d& cur = poly.v[i];
    const double d_prev = kNearPlaneDepth - prev.z();  // inside when <= 0
    const double d_cur = kNearPlaneDepth - cur.z();
    if ((d_prev <= 0.0) != (d_cur <= 0.0)) {
      Eigen::Vector3d crossing = prev + (d_prev / (d_prev - d_cur)) * (cur - prev);
      crossing.z() = kNearPlaneDepth;  // exactly on the plane despite rounding
      front.push(crossing);
    }
    if (d_cur <= 0.0) front.push(cur);
  }
  ConvexPolygon image;
  for (int i = 0; i < front.size; ++i) image.push(view.project_in_front(front.v[i]));
  const CameraConfig& c = view.config();
  return clip_to_rectangle(image, 0.0, 0.0, c.image_width_px, c.image_height_px);
}

// Two unit vectors completing the unit vector dir to an orthonormal basis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> perpendicular_basis(const Eigen::Vector3d& dir) {
  Eigen::Index smallest;
  dir.cwiseAbs().minCoeff(&smallest);
  const Eigen::Vector3d e1 = dir.cross(Eigen::Vector3d::Unit(smallest)).normalized();
  return {e1, dir.cross(e1)};
}

// cos and sin of the rim's sample angles 2 pi k / n, computed once.
const std::array<Eigen::Vector2d, kBallSilhouetteVertices>& rim_angles() {
  static const auto table = [] {
    std::array<Eigen::Vector2d, kBallSilhouetteVertices> t;
    for (int k = 0; k < kBallSilhouetteVertices; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kBallSilhouetteVertices;
      t[k] = {std::cos(a), std::sin(a)};
    }
    return t;
  }();
  return table;
}

}  // namespace

ConvexPolygon project_ball(const CameraView& view, double ball_x, double ball_y) {
  const double r = field::kBallRadius;
  const Eigen::Vector3d c = view.to_camera({ball_x, ball_y, r});
  const double d = c.norm();
  const CameraConfig& config = view.config();
  if (d <= r) {
    return ConvexPolygon::rectangle(0.0, 0.0, config.image_width_px, config.image_height_px);
  }
  const Eigen::Vector3d dir = c / d;
  const Eigen::Vector3d circle_centre = c - (r * r / d) * dir;
  const double circle_radius = r * std::sqrt(d * d - r * r) / d;
  const auto [e1, e2] = perpendicular_basis(dir);
  CameraPolygon rim;
  for (const Eigen::Vector2d& cs : rim_angles()) {
    rim.push(circle_centre + circle_radius * (cs.x() * e1 + cs.y() * e2));
  }
  return clip_and_project(view, rim);
}

ConvexPolygon project_goal(const CameraView& view) {
  CameraPolygon quad;
  const double y = field::kGoalLineY;
  quad.push(view.to_camera({field::kGoalLeftPostX, y, 0.0}));
  quad.push(view.to_camera({field::kGoalRightPostX, y, 0.0}));
  quad.push(view.to_camera({field::kGoalRightPostX, y, field::kGoalHeight}));
  quad.push(view.to_camera({field::kGoalLeftPostX, y, field::kGoalHeight}));
  return clip_and_project(view, quad);
}

SceneProjection project_scene(const CameraConfig& config, const RobotPose& robot,
                              double ball_x, double ball_y) {
  const CameraView view(config, robot);
  return {project_ball(view, ball_x, ball_y), project_goal(view)};
}

}  // namespace vbrl
