// scene_projection.cpp: ball silhouette and goal quad, clipped and projected (see the header).
#include "common/scene_projection.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>

#include "common/field.h"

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

// An image-plane polygon clipped to the image rectangle.
ConvexPolygon clip_to_image(const CameraConfig& c, const ConvexPolygon& image) {
  return clip_to_rectangle(image, 0.0, 0.0, c.image_width_px, c.image_height_px);
}

// Sutherland-Hodgman against the near plane z >= kNearPlaneDepth, then the pinhole; the
// clipped polygon is convex and wholly in front of the camera, so its image is convex.
ConvexPolygon clip_and_project(const CameraView& view, const CameraPolygon& poly) {
  CameraPolygon front;
  bool all_in_front = true;  // then the clip would copy poly unchanged
  for (int i = 0; i < poly.size && all_in_front; ++i) all_in_front = poly.v[i].z() >= kNearPlaneDepth;
  for (int i = 0, i_prev = poly.size - 1; i < poly.size && !all_in_front; i_prev = i++) {
    const Eigen::Vector3d& prev = poly.v[i_prev];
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
  const CameraPolygon& kept = all_in_front ? poly : front;
  ConvexPolygon image;
  for (int i = 0; i < kept.size; ++i) image.push(view.project_in_front(kept.v[i]));
  return clip_to_image(view.config(), image);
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

// The ball's rim points in the camera frame, one array per coordinate: the loops over all
// of them compile to packed (two-lane) arithmetic, each lane the same operations, in the same
// order, as one Eigen::Vector3d expression per point, so the same bits.
struct RimPoints {
  std::array<double, kBallSilhouetteVertices> x, y, z;
  bool all_in_front() const {
    bool in_front = true;
    for (double depth : z) in_front &= depth >= kNearPlaneDepth;
    return in_front;
  }
};

// p_k = centre + radius (cos a_k e1 + sin a_k e2), a_k = 2 pi k / n.
RimPoints rim_points(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) {
  const auto& angles = rim_angles();
  RimPoints rim;
  auto coordinate = [&](std::array<double, kBallSilhouetteVertices>& out, int i) {
    const double c = centre(i), a = e1(i), b = e2(i);
    for (int k = 0; k < kBallSilhouetteVertices; ++k) out[k] = c + radius * (angles[k].x() * a + angles[k].y() * b);
  };
  coordinate(rim.x, 0);
  coordinate(rim.y, 1);
  coordinate(rim.z, 2);
  return rim;
}

// The pinhole image of every rim point (all in front of the near plane).
ConvexPolygon project_rim(const CameraView& view, const RimPoints& rim) {
  ConvexPolygon image;
  for (int k = 0; k < kBallSilhouetteVertices; ++k) image.push(view.project_in_front({rim.x[k], rim.y[k], rim.z[k]}));
  return image;
}

// Whether the whole sphere (centre c in the camera frame, radius r) lies beyond one plane of
// the view frustum: the near plane, or a plane through the optical centre and an image edge.
// Beyond the right one, f X > (W/2) Z, so u = W/2 + f X / Z > W; likewise for the others.
// Every rim point is then clipped away or projects outside the image: nothing is seen. The
// margin (field units) keeps rounding in the rim points from mattering.
bool sphere_out_of_view(const CameraView& view, const Eigen::Vector3d& c, double r) {
  constexpr double kMargin = 1e-6;
  if (c.z() + r + kMargin < kNearPlaneDepth) return true;
  const double f = view.focal_px();
  const double half_w = 0.5 * view.config().image_width_px;
  const double half_h = 0.5 * view.config().image_height_px;
  // c lies beyond the plane f t = half Z (t = X or Y; normal (f, -half) / |(f, half)|) by
  // more than the radius.
  auto beyond = [&](double t, double half, double norm) { return f * t - half * c.z() > (r + kMargin) * norm; };
  const double norm_w = view.side_normal_w(), norm_h = view.side_normal_h();
  return beyond(c.x(), half_w, norm_w) || beyond(-c.x(), half_w, norm_w) || beyond(c.y(), half_h, norm_h) ||
         beyond(-c.y(), half_h, norm_h);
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
  if (sphere_out_of_view(view, c, r)) return {};
  const Eigen::Vector3d dir = c / d;
  const Eigen::Vector3d circle_centre = c - (r * r / d) * dir;
  const double circle_radius = r * std::sqrt(d * d - r * r) / d;
  const auto [e1, e2] = perpendicular_basis(dir);
  const RimPoints rim = rim_points(circle_centre, circle_radius, e1, e2);
  if (rim.all_in_front()) return clip_to_image(view.config(), project_rim(view, rim));
  CameraPolygon poly;  // partly behind the near plane: clipped in 3D first
  for (int k = 0; k < kBallSilhouetteVertices; ++k) poly.push({rim.x[k], rim.y[k], rim.z[k]});
  return clip_and_project(view, poly);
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

ConvexPolygon project_floor_quad(const CameraView& view, const std::array<Eigen::Vector2d, 4>& corners) {
  CameraPolygon quad;
  for (const Eigen::Vector2d& c : corners) quad.push(view.to_camera({c.x(), c.y(), 0.0}));
  return clip_and_project(view, quad);
}

// Filled member by member: a braced return of the whole struct has GCC zero its two fixed
// polygon arrays (2 kB) first, a tenth of the frame's time.
SceneProjection project_scene(const CameraView& view, double ball_x, double ball_y) {
  SceneProjection scene;
  scene.ball = project_ball(view, ball_x, ball_y);
  scene.goal = project_goal(view);
  return scene;
}

SceneProjection project_scene(const CameraConfig& config, const RobotPose& robot,
                              double ball_x, double ball_y) {
  return project_scene(CameraView(config, robot), ball_x, ball_y);
}

namespace {

// The box's corners at height z, counter-clockwise seen from above, in the field frame.
std::array<Eigen::Vector3d, 4> box_ring(const RobotPose& pose, double z) {
  const double t = pose.heading_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d forward(std::cos(t), std::sin(t)), left(-std::sin(t), std::cos(t));
  const double hx = field::kRobotLength / 2.0, hy = field::kRobotWidth / 2.0;
  const Eigen::Vector2d centre(pose.x, pose.y);
  const std::array<Eigen::Vector2d, 4> corners{centre + hx * forward - hy * left, centre + hx * forward + hy * left,
                                               centre - hx * forward + hy * left, centre - hx * forward - hy * left};
  std::array<Eigen::Vector3d, 4> ring;
  for (int i = 0; i < 4; ++i) ring[i] = {corners[i].x(), corners[i].y(), z};
  return ring;
}

}  // namespace

// The silhouette is the union of the side faces' images; it is convex, so it is their hull.
ConvexPolygon project_robot(const CameraView& view, const RobotPose& other) {
  const auto bottom = box_ring(other, 0.0), top = box_ring(other, field::kRobotHeight);
  std::array<Eigen::Vector2d, kMaxPolygonVertices> points;
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    CameraPolygon face;
    for (const Eigen::Vector3d& corner : {bottom[i], bottom[j], top[j], top[i]}) face.push(view.to_camera(corner));
    const ConvexPolygon image = clip_and_project(view, face);
    for (int k = 0; k < image.size() && count < kMaxPolygonVertices; ++k) points[count++] = image[k];
  }
  return convex_hull(points, count);
}

bool ball_in_front_of_robot(double camera_x, double camera_y, const RobotPose& other, double ball_x, double ball_y) {
  const double t = other.heading_deg * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  auto local = [&](double x, double y) {
    return Eigen::Vector2d(c * (x - other.x) + s * (y - other.y), -s * (x - other.x) + c * (y - other.y));
  };
  const Eigen::Vector2d ball = local(ball_x, ball_y), camera = local(camera_x, camera_y);
  const Eigen::Vector2d nearest(std::clamp(ball.x(), -field::kRobotLength / 2.0, field::kRobotLength / 2.0),
                                std::clamp(ball.y(), -field::kRobotWidth / 2.0, field::kRobotWidth / 2.0));
  return (camera - nearest).dot(ball - nearest) > 0.0;  // a centre inside the box gives 0: behind
}

SceneProjection project_scene(const CameraConfig& config, const RobotPose& robot, double ball_x, double ball_y,
                              std::span<const RobotPose> others) {
  SceneProjection scene = project_scene(config, robot, ball_x, ball_y);
  const CameraView view(config, robot);
  for (const RobotPose& other : others) {
    ConvexPolygon polygon = project_robot(view, other);
    if (polygon.empty()) continue;
    const bool in_front = !ball_in_front_of_robot(view.centre().x(), view.centre().y(), other, ball_x, ball_y);
    const double distance = std::hypot(other.x - view.centre().x(), other.y - view.centre().y());
    scene.robots.push_back({polygon, in_front, distance});
  }
  return scene;
}

}  // namespace vbrl
