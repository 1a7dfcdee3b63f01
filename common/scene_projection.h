// scene_projection.h: the ball and the goal as convex polygons in the image (pixels, clipped
// to [0, W] x [0, H]). Both vision modes consume these same polygons: the renderer fills
// them, geometric_camera integrates them; that shared step is what makes the modes agree.
//
// Ball: a sphere of radius r = 3 centred at (x, y, 3). Seen from the optical centre at
// distance d > r from the sphere's centre c, the rays grazing the sphere touch it on a circle
// (the tangent points, where the ray is perpendicular to the radius). By the right triangle
// camera - tangent point - centre, that circle lies a distance r^2 / d in front of c towards
// the camera, its centre is c - (r^2 / d) c/|c| and its radius r sqrt(d^2 - r^2) / d. The
// disk it bounds projects exactly onto the sphere's silhouette, so the silhouette is the
// projection of a polygon inscribed in that circle (kBallSilhouetteVertices vertices; the
// area lost to inscription is 1 - sin(2 pi / n) n / (2 pi) = 0.4% for n = 40). A camera
// inside the sphere sees nothing but ball: the polygon is the whole image.
//
// Goal: the flat rectangle x in [75, 125], z in [0, 10] in the plane y = 200, painted on
// both faces (only a robot that has left the field sees the back). Its posts are vertical,
// so its image has vertical sides.
//
// Polygons are clipped in 3D to the near plane z = kNearPlaneDepth before projection (so a
// shape passing beside or behind the camera projects correctly), then clipped in 2D to the
// image. The ball is always drawn in front of the goal: it is nearer for any ball on the field.
#pragma once

#include <array>

#include <Eigen/Core>

#include "common/camera.h"
#include "common/polygon2d.h"

namespace vbrl {

inline constexpr int kBallSilhouetteVertices = 40;

struct SceneProjection {
  ConvexPolygon ball;  // empty when out of view
  ConvexPolygon goal;  // the whole goal, not yet occluded by the ball; empty when out of view
};

ConvexPolygon project_ball(const CameraView& view, double ball_x, double ball_y);
ConvexPolygon project_goal(const CameraView& view);
// A convex quadrilateral lying on the floor (z = 0), corners in field units in order around
// it, as it appears in the image (empty when out of view). robot_emulator draws the field's
// white lines with it; the learner's own vision never uses it.
ConvexPolygon project_floor_quad(const CameraView& view, const std::array<Eigen::Vector2d, 4>& corners);

SceneProjection project_scene(const CameraConfig& config, const RobotPose& robot,
                              double ball_x, double ball_y);

}  // namespace vbrl
