// geometric_camera.cpp: blob features as integrals over the clipped scene polygons.
#include "robot_agent/sim/geometric_camera.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/polygon2d.h"
#include "common/scene_projection.h"

namespace vbrl {
namespace {

// Bisection steps for an extent end: 2^-30 of the image width is far below a pixel.
constexpr int kBisectionSteps = 30;

// Whether the ball polygon hides the goal's whole column at x (the column is an interval,
// the ball convex: both end points inside suffice).
bool column_hidden(const ConvexPolygon& goal, const ConvexContainment& in_ball, double x) {
  const auto slice = vertical_slice(goal, x);
  return slice && in_ball({x, slice->y_low}) && in_ball({x, slice->y_high});
}

// Where the visible part of the goal begins when walking from x_from (a goal end) towards
// x_to (its other end). The hidden columns form one interval (a convex ball over a goal
// with straight top and bottom edges), so bisection finds where it ends.
double first_visible_column(const ConvexPolygon& goal, const ConvexPolygon& ball,
                            double x_from, double x_to) {
  const ConvexContainment in_ball(ball);
  if (!column_hidden(goal, in_ball, x_from)) return x_from;
  double hidden = x_from;
  double visible = x_to;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (hidden + visible);
    (column_hidden(goal, in_ball, mid) ? hidden : visible) = mid;
  }
  return visible;
}

// The mean heights of the end fifths: area of the visible part in each strip / strip width.
void end_strip_heights(const ConvexPolygon& shape, const ConvexPolygon& hidden,
                       BlobFeatures& blob) {
  const double strip = kEndStripFraction * (blob.max_x_px - blob.min_x_px);
  auto visible_in = [&](double a, double b) {
    return area_in_strip(shape, a, b) - (hidden.empty() ? 0.0 : area_in_strip(hidden, a, b));
  };
  blob.left_height_px = visible_in(blob.min_x_px, blob.min_x_px + strip) / strip;
  blob.right_height_px = visible_in(blob.max_x_px - strip, blob.max_x_px) / strip;
}

// Features of shape minus hidden (hidden must lie inside shape, or be empty), with the
// horizontal extent [x_min, x_max] of the visible part supplied by the caller. The end-strip
// heights only when asked: only the goal's orientation reads them.
BlobFeatures blob_features(const ConvexPolygon& shape, const ConvexPolygon& hidden,
                           double x_min, double x_max, bool end_strips) {
  BlobFeatures blob;
  const AreaMoments m = area_moments(shape) - area_moments(hidden);
  if (m.area < kMinBlobAreaPx2 || x_max <= x_min) return blob;
  blob.visible = true;
  blob.area_px2 = m.area;
  const Eigen::Vector2d c = m.centroid();
  blob.centroid_x_px = c.x();
  blob.centroid_y_px = c.y();
  blob.min_x_px = x_min;
  blob.max_x_px = x_max;
  if (end_strips) end_strip_heights(shape, hidden, blob);
  return blob;
}

BlobFeatures ball_features(const ConvexPolygon& ball) {
  if (ball.empty()) return {};
  return blob_features(ball, ConvexPolygon{}, min_x(ball), max_x(ball), false);
}

BlobFeatures goal_features(const ConvexPolygon& goal, const ConvexPolygon& ball) {
  if (goal.empty()) return {};
  const ConvexPolygon hidden = intersect(ball, goal);
  double left = min_x(goal);
  double right = max_x(goal);
  if (!hidden.empty()) {
    const double new_left = first_visible_column(goal, ball, left, right);
    right = first_visible_column(goal, ball, right, new_left);
    left = new_left;
  }
  return blob_features(goal, hidden, left, right, true);
}

// [from, to] column intervals, pixels.
struct ColumnInterval {
  double from, to;
};

// The columns of [0, width] outside every hidden interval, left to right.
std::vector<ColumnInterval> visible_strips(std::vector<ColumnInterval> hidden, double width) {
  std::sort(hidden.begin(), hidden.end(), [](const ColumnInterval& a, const ColumnInterval& b) { return a.from < b.from; });
  std::vector<ColumnInterval> visible;
  double start = 0.0;
  for (const ColumnInterval& h : hidden) {
    if (h.from > start) visible.push_back({start, h.from});
    start = std::max(start, h.to);
  }
  if (start < width) visible.push_back({start, width});
  return visible;
}

std::vector<ColumnInterval> robot_columns(const SceneProjection& scene, bool only_in_front_of_ball) {
  std::vector<ColumnInterval> hidden;
  for (const RobotSilhouette& r : scene.robots) {
    if (!only_in_front_of_ball || r.in_front_of_ball) hidden.push_back({min_x(r.polygon), max_x(r.polygon)});
  }
  return hidden;
}

// Whether any pixel column's centre (i + 0.5) lies in [from, to): a piece narrower than
// that gets no pixel from the renderer's fill rule, whatever its area.
bool holds_a_pixel_column(double from, double to) { return std::ceil(from - 0.5) < std::ceil(to - 0.5); }

BlobFeatures ball_features_cut(const ConvexPolygon& ball, const std::vector<ColumnInterval>& strips) {
  ConvexPolygon largest;
  double largest_area = 0.0;
  for (const ColumnInterval& s : strips) {
    const ConvexPolygon piece = clip_to_strip(ball, s.from, s.to);
    const double a = piece.empty() || !holds_a_pixel_column(min_x(piece), max_x(piece)) ? 0.0 : area(piece);
    if (a > largest_area) {
      largest_area = a;
      largest = piece;
    }
  }
  return ball_features(largest);
}

// One strip's part of an object (the goal, or a robot), and the part of that the ball hides.
struct Piece {
  ConvexPolygon shape, hidden;
  double left, right;  // its visible columns, pixels
};

// The pieces of shape in the strips, each minus the part of it `ball` hides (none when ball is
// empty), that the detector would see: at least kMinBlobAreaPx2 and holding a pixel column's
// centre. Their visible moments are added to m.
void add_pieces(const ConvexPolygon& shape, const ConvexPolygon& ball, const std::vector<ColumnInterval>& strips,
                std::vector<Piece>& pieces, AreaMoments& m) {
  for (const ColumnInterval& s : strips) {
    Piece p{clip_to_strip(shape, s.from, s.to), {}, 0.0, 0.0};
    if (p.shape.empty()) continue;
    if (!ball.empty()) p.hidden = intersect(ball, p.shape);
    const AreaMoments visible = area_moments(p.shape) - area_moments(p.hidden);
    p.left = min_x(p.shape);
    p.right = max_x(p.shape);
    if (visible.area < kMinBlobAreaPx2 || !holds_a_pixel_column(p.left, p.right)) continue;
    if (!p.hidden.empty()) {
      p.left = first_visible_column(p.shape, ball, p.left, p.right);
      p.right = first_visible_column(p.shape, ball, p.right, p.left);
    }
    m = {m.area + visible.area, m.first_x + visible.first_x, m.first_y + visible.first_y};
    pieces.push_back(p);
  }
}

// The union of the pieces as one blob: areas and moments add, the extent spans them all.
BlobFeatures pieces_features(const std::vector<Piece>& pieces, const AreaMoments& m) {
  BlobFeatures blob;
  if (pieces.empty() || m.area < kMinBlobAreaPx2) return blob;
  blob.visible = true;
  blob.area_px2 = m.area;
  blob.centroid_x_px = m.centroid().x();
  blob.centroid_y_px = m.centroid().y();
  blob.min_x_px = pieces.front().left;
  blob.max_x_px = pieces.front().right;
  for (const Piece& p : pieces) {
    blob.min_x_px = std::min(blob.min_x_px, p.left);
    blob.max_x_px = std::max(blob.max_x_px, p.right);
  }
  return blob;
}

BlobFeatures goal_features_cut(const ConvexPolygon& goal, const ConvexPolygon& ball, const std::vector<ColumnInterval>& strips) {
  std::vector<Piece> pieces;
  AreaMoments m;
  add_pieces(goal, ball, strips, pieces, m);
  BlobFeatures blob = pieces_features(pieces, m);
  if (!blob.visible) return blob;
  const double strip = kEndStripFraction * (blob.max_x_px - blob.min_x_px);
  auto visible_in = [&](double a, double b) {
    double sum = 0.0;
    for (const Piece& p : pieces) {
      sum += area_in_strip(p.shape, a, b) - (p.hidden.empty() ? 0.0 : area_in_strip(p.hidden, a, b));
    }
    return sum;
  };
  blob.left_height_px = visible_in(blob.min_x_px, blob.min_x_px + strip) / strip;
  blob.right_height_px = visible_in(blob.max_x_px - strip, blob.max_x_px) / strip;
  return blob;
}

// The yellow union of the robots, nearest first: each is cut by the columns of the nearer ones
// (which hide every row of it there, as they do the goal's) and, standing behind the ball,
// by the ball.
BlobFeatures robots_features(const SceneProjection& scene, double width) {
  std::vector<const RobotSilhouette*> nearest_first;
  for (const RobotSilhouette& r : scene.robots) nearest_first.push_back(&r);
  std::sort(nearest_first.begin(), nearest_first.end(),
            [](const RobotSilhouette* a, const RobotSilhouette* b) { return a->distance < b->distance; });
  std::vector<ColumnInterval> nearer;
  std::vector<Piece> pieces;
  AreaMoments m;
  for (const RobotSilhouette* r : nearest_first) {
    add_pieces(r->polygon, r->in_front_of_ball ? ConvexPolygon{} : scene.ball, visible_strips(nearer, width), pieces, m);
    nearer.push_back({min_x(r->polygon), max_x(r->polygon)});
  }
  return pieces_features(pieces, m);
}

}  // namespace

ImageFeatures geometric_features(const CameraConfig& config, const RobotPose& robot, double ball_x, double ball_y,
                                 std::span<const RobotPose> others) {
  if (others.empty()) return geometric_features(config, robot, ball_x, ball_y);
  const SceneProjection scene = project_scene(config, robot, ball_x, ball_y, others);
  const double width = config.image_width_px;
  return {ball_features_cut(scene.ball, visible_strips(robot_columns(scene, true), width)),
          goal_features_cut(scene.goal, scene.ball, visible_strips(robot_columns(scene, false), width)),
          robots_features(scene, width)};
}

ImageFeatures geometric_features(const CameraView& view, double ball_x, double ball_y) {
  const SceneProjection scene = project_scene(view, ball_x, ball_y);
  return {ball_features(scene.ball), goal_features(scene.goal, scene.ball), {}};
}

ImageFeatures geometric_features(const CameraConfig& config, const RobotPose& robot,
                                 double ball_x, double ball_y) {
  return geometric_features(CameraView(config, robot), ball_x, ball_y);
}

}  // namespace vbrl
