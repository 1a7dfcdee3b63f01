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
//
// Other robots: boxes kRobotLength x kRobotWidth x kRobotHeight (field.h) standing on the
// floor. A box's silhouette is the convex hull of its four side faces, each clipped to the
// near plane and projected; the optical axis is horizontal, so its vertical edges stay
// vertical and the silhouette covers, in every column it spans, every row of anything
// behind it (it is taller than the ball and the goal, and nearer along that column). So a
// robot in front of an object hides whole columns of it, and the geometric camera cuts
// objects by vertical strips. Depth order: every robot is in front of the goal (the robots
// stay on the field, the goal stands on its edge). A robot and the ball stand on disjoint
// footprints (a rectangle and a disk), and for disjoint convex footprints every ray meets
// them in the same order: the line through the rectangle's point p nearest the ball
// centre b, perpendicular to b - p, separates them, and the one on the camera's side of it
// is in front.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "common/camera.h"
#include "common/polygon2d.h"

namespace vbrl {

inline constexpr int kBallSilhouetteVertices = 40;

// Another robot's silhouette and where it stands in depth relative to the ball.
struct RobotSilhouette {
  ConvexPolygon polygon;      // clipped to the image; never empty (out-of-view ones are left out)
  bool in_front_of_ball;      // it hides the ball where they overlap
  double distance;            // from the camera's optical centre to the box's centre, field units (depth order among robots)
};

struct SceneProjection {
  ConvexPolygon ball;  // empty when out of view
  ConvexPolygon goal;  // the whole goal, not yet occluded by the ball; empty when out of view
  std::vector<RobotSilhouette> robots;  // the other robots in view (empty: none on the field)
};

ConvexPolygon project_ball(const CameraView& view, double ball_x, double ball_y);
ConvexPolygon project_goal(const CameraView& view);
// A convex quadrilateral lying on the floor (z = 0), corners in field units in order around
// it, as it appears in the image (empty when out of view). robot_emulator draws the field's
// white lines with it; the learner's own vision never uses it.
ConvexPolygon project_floor_quad(const CameraView& view, const std::array<Eigen::Vector2d, 4>& corners);

// Another robot's box as it appears in the image (empty when out of view).
ConvexPolygon project_robot(const CameraView& view, const RobotPose& other);
// Whether the camera at (camera_x, camera_y) sees the ball in front of the robot other
// (the separating-line rule above).
bool ball_in_front_of_robot(double camera_x, double camera_y, const RobotPose& other, double ball_x, double ball_y);

SceneProjection project_scene(const CameraConfig& config, const RobotPose& robot,
                              double ball_x, double ball_y);
// The same seen from a camera already placed (the simulator's, with its heading pair).
SceneProjection project_scene(const CameraView& view, double ball_x, double ball_y);
// The same scene with other robots on the field (poses in the field frame).
SceneProjection project_scene(const CameraConfig& config, const RobotPose& robot, double ball_x, double ball_y,
                              std::span<const RobotPose> others);

}  // namespace vbrl
