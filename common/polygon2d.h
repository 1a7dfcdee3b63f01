// polygon2d.h: small convex polygons in the image plane (pixels) and the few operations the
// vision needs on them: Sutherland-Hodgman clipping, area, first moments, centroid, the area
// inside a vertical strip, vertical slices. Used by scene_projection (clipping to the image),
// geometric_camera (features of the visible parts) and the tests.
//
// Storage is a fixed array, so the geometric fast path never allocates. Clipping a convex
// polygon against one half-plane adds at most one vertex, so the largest polygon in use (ball
// silhouette of n + 1 near-plane + 4 image edges, intersected with a goal of at most 9
// edges) stays below kMaxPolygonVertices even for a 48-gon silhouette. Vertices may run
// either way round.
#pragma once

#include <array>
#include <cassert>
#include <optional>

#include <Eigen/Core>

namespace vbrl {

inline constexpr int kMaxPolygonVertices = 64;

// A convex polygon (or an empty one), vertices in order around the boundary.
class ConvexPolygon {
 public:
  static ConvexPolygon rectangle(double x_min, double y_min, double x_max, double y_max);

  // User-provided, so that value-initialisation (`return {};`, `ConvexPolygon{}`) does not
  // zero the whole fixed array first: an empty polygon needs only its size.
  ConvexPolygon() {}  // NOLINT(modernize-use-equals-default)
  // Copies move only the vertices in use, not the whole fixed array (the geometric camera
  // copies polygons on every frame).
  ConvexPolygon(const ConvexPolygon& o) : size_(o.size_) { copy_vertices(o); }
  ConvexPolygon& operator=(const ConvexPolygon& o) {
    size_ = o.size_;
    copy_vertices(o);
    return *this;
  }

  void push(const Eigen::Vector2d& p) {
    assert(size_ < kMaxPolygonVertices);
    vertices_[size_++] = p;
  }
  void clear() { size_ = 0; }
  int size() const { return size_; }
  bool empty() const { return size_ < 3; }  // fewer than 3 vertices enclose no area
  const Eigen::Vector2d& operator[](int i) const { return vertices_[i]; }

 private:
  void copy_vertices(const ConvexPolygon& o) {
    for (int i = 0; i < size_; ++i) vertices_[i] = o.vertices_[i];
  }

  std::array<Eigen::Vector2d, kMaxPolygonVertices> vertices_;
  int size_ = 0;
};

// Integrals over a region: area = integral of 1, first_x = integral of x, first_y = of y
// (pixels^2, pixels^3). Moments add and subtract, which is how an occluded part is removed.
struct AreaMoments {
  double area = 0.0;
  double first_x = 0.0;
  double first_y = 0.0;

  AreaMoments operator-(const AreaMoments& o) const {
    return {area - o.area, first_x - o.first_x, first_y - o.first_y};
  }
  Eigen::Vector2d centroid() const { return {first_x / area, first_y / area}; }  // area > 0
};

// The part of the polygon where normal . p <= offset (Sutherland-Hodgman, one edge).
ConvexPolygon clip_half_plane(const ConvexPolygon& poly, const Eigen::Vector2d& normal,
                              double offset);
// The part inside the axis-aligned rectangle [x_min, x_max] x [y_min, y_max].
ConvexPolygon clip_to_rectangle(const ConvexPolygon& poly, double x_min, double y_min,
                                double x_max, double y_max);
// The part of x_min <= x <= x_max.
ConvexPolygon clip_to_strip(const ConvexPolygon& poly, double x_min, double x_max);
// The intersection of two convex polygons: subject clipped by each edge of clipper.
ConvexPolygon intersect(const ConvexPolygon& subject, const ConvexPolygon& clipper);

AreaMoments area_moments(const ConvexPolygon& poly);  // orientation independent
double area(const ConvexPolygon& poly);
// Positive when the vertices run so that the interior is on the left of each edge in a
// right-handed (x, y) frame: then (e_y, -e_x) is the outward normal of edge e.
double signed_area(const ConvexPolygon& poly);
Eigen::Vector2d centroid(const ConvexPolygon& poly);  // poly must have area > 0
double area_in_strip(const ConvexPolygon& poly, double x_min, double x_max);
double min_x(const ConvexPolygon& poly);  // poly must not be empty
double max_x(const ConvexPolygon& poly);

// The convex hull of points (Andrew's monotone chain), counter-clockwise in a right-handed
// frame; fewer than 3 distinct points give an empty polygon. At most kMaxPolygonVertices points.
ConvexPolygon convex_hull(std::array<Eigen::Vector2d, kMaxPolygonVertices> points, int count);

// Inside or on the boundary, within tolerance (pixels).
bool contains(const ConvexPolygon& poly, const Eigen::Vector2d& p, double tolerance = 1e-9);

// contains() for many points of one polygon: its orientation and edge vectors are found
// once, not per point, and the edge that last rejected a point is tested first (a point is
// inside when no edge rejects it, so the order of the tests never changes the answer).
class ConvexContainment {
 public:
  explicit ConvexContainment(const ConvexPolygon& poly);
  bool operator()(const Eigen::Vector2d& p, double tolerance = 1e-9) const;

 private:
  struct Edge {
    Eigen::Vector2d from;  // the edge's first vertex, pixels
    Eigen::Vector2d step;  // to its second vertex, pixels
  };
  std::array<Edge, kMaxPolygonVertices> edges_;
  int size_;
  bool empty_;
  double orientation_;  // +1 or -1, the sign of the signed area
  mutable int first_test_ = 0;  // the edge that rejected the last point rejected
};

// The interval [y_low, y_high] where the vertical line at x crosses the polygon; nullopt
// when it misses.
struct VerticalSlice {
  double y_low;
  double y_high;
};
std::optional<VerticalSlice> vertical_slice(const ConvexPolygon& poly, double x);

}  // namespace vbrl
