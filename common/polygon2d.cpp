// polygon2d.cpp: convex polygon clipping and integrals (formulas beside each function).
#include "common/polygon2d.h"

#include <algorithm>
#include <cmath>

namespace vbrl {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// (i + 1) % n for 0 <= i < n, without the integer division: these loops run per frame.
int next(int i, int n) { return i + 1 == n ? 0 : i + 1; }

// Twice the signed area, by the shoelace formula sum(x_i y_{i+1} - x_{i+1} y_i).
double twice_signed_area(const ConvexPolygon& poly) {
  double sum = 0.0;
  for (int i = 0, n = poly.size(); i < n; ++i) sum += cross(poly[i], poly[next(i, n)]);
  return sum;
}

}  // namespace

ConvexPolygon ConvexPolygon::rectangle(double x_min, double y_min, double x_max, double y_max) {
  ConvexPolygon r;
  r.push({x_min, y_min});
  r.push({x_max, y_min});
  r.push({x_max, y_max});
  r.push({x_min, y_max});
  return r;
}

// Walk the edges prev -> cur with signed distances d = normal . p - offset (inside: d <= 0);
// an edge that crosses the line contributes its crossing point prev + t (cur - prev) with
// t = d_prev / (d_prev - d_cur), an inside vertex contributes itself.
ConvexPolygon clip_half_plane(const ConvexPolygon& poly, const Eigen::Vector2d& normal,
                              double offset) {
  ConvexPolygon out;
  const int n = poly.size();
  if (n == 0) return out;
  double d_prev = normal.dot(poly[n - 1]) - offset;
  for (int i = 0, i_prev = n - 1; i < n; i_prev = i++) {
    const Eigen::Vector2d& prev = poly[i_prev];
    const Eigen::Vector2d& cur = poly[i];
    const double d_cur = normal.dot(cur) - offset;
    if ((d_prev <= 0.0) != (d_cur <= 0.0)) {
      out.push(prev + (d_prev / (d_prev - d_cur)) * (cur - prev));
    }
    if (d_cur <= 0.0) out.push(cur);
    d_prev = d_cur;
  }
  return out;
}

namespace {

struct Box {
  Eigen::Vector2d low, high;
};

// Two running boxes, of the even and of the odd vertices, merged at the end: neither waits
// on the other's minima and maxima (the box is exact whatever the order).
Box bounding_box(const ConvexPolygon& poly) {  // poly must not be empty of vertices
  Box even{poly[0], poly[0]}, odd = even;
  auto grow = [](Box& b, const Eigen::Vector2d& p) {
    b.low = b.low.cwiseMin(p);
    b.high = b.high.cwiseMax(p);
  };
  const int n = poly.size();
  int i = 1;
  for (; i + 1 < n; i += 2) {
    grow(odd, poly[i]);
    grow(even, poly[i + 1]);
  }
  if (i < n) grow(odd, poly[i]);
  return {even.low.cwiseMin(odd.low), even.high.cwiseMax(odd.high)};
}

// The clip to x_min <= x <= x_max, left side first, skipping a side the polygon's box lies
// wholly inside: that clip would copy the polygon unchanged.
ConvexPolygon clip_crossed_x_sides(const ConvexPolygon& poly, const Box& box, double x_min, double x_max) {
  const bool left_inside = box.low.x() >= x_min;
  const bool right_inside = box.high.x() <= x_max;
  if (left_inside && right_inside) return poly;
  if (left_inside) return clip_half_plane(poly, {1.0, 0.0}, x_max);
  if (right_inside) return clip_half_plane(poly, {-1.0, 0.0}, -x_min);
  return clip_half_plane(clip_half_plane(poly, {-1.0, 0.0}, -x_min), {1.0, 0.0}, x_max);
}

}  // namespace

ConvexPolygon clip_to_strip(const ConvexPolygon& poly, double x_min, double x_max) {
  if (poly.size() == 0) return poly;
  return clip_crossed_x_sides(poly, bounding_box(poly), x_min, x_max);
}

// A polygon wholly inside the rectangle comes out of the four clips unchanged, and one wholly
// beyond an edge comes out empty, so its bounding box settles both without clipping.
ConvexPolygon clip_to_rectangle(const ConvexPolygon& poly, double x_min, double y_min,
                                double x_max, double y_max) {
  if (poly.size() == 0) return poly;
  const Box b = bounding_box(poly);
  if (b.low.x() >= x_min && b.high.x() <= x_max && b.low.y() >= y_min && b.high.y() <= y_max) return poly;
  if (b.high.x() < x_min || b.low.x() > x_max || b.high.y() < y_min || b.low.y() > y_max) return {};
  const ConvexPolygon strip = clip_crossed_x_sides(poly, b, x_min, x_max);
  return clip_half_plane(clip_half_plane(strip, {0.0, -1.0}, -y_min), {0.0, 1.0}, y_max);
}

// For an edge a -> b the interior of a polygon with positive signed area lies to its left,
// cross(b - a, p - a) >= 0, i.e. n . p <= n . a with n = (e_y, -e_x), e = b - a. A clipper
// with negative signed area has its interior to the right: flip n.
//
// An edge whose half-plane holds the subject's whole bounding box is skipped: its clip
// would copy the polygon unchanged (every vertex inside, none crossing), so skipping gives
// the same bits. The box holds every vertex of the clipped polygon too (crossing points
// lie on its edges, off by rounding only), and the box is held when its corners are inside
// by more than a bound on the rounding of normal . p - offset (1e-12 of the magnitudes
// summed, thousands of times the few units in the last place the products can lose).
ConvexPolygon intersect(const ConvexPolygon& subject, const ConvexPolygon& clipper) {
  if (subject.empty() || clipper.empty()) return {};
  if (max_x(subject) < min_x(clipper) || max_x(clipper) < min_x(subject)) return {};  // apart
  const double orientation = twice_signed_area(clipper) >= 0.0 ? 1.0 : -1.0;
  const Box box = bounding_box(subject);
  auto holds_box = [&](const Eigen::Vector2d& normal, double offset) {
    const double x = normal.x() >= 0.0 ? box.high.x() : box.low.x();  // the corner furthest along normal
    const double y = normal.y() >= 0.0 ? box.high.y() : box.low.y();
    const double reach_x = std::max(std::abs(box.low.x()), std::abs(box.high.x()));  // the largest |p_x| in the box
    const double reach_y = std::max(std::abs(box.low.y()), std::abs(box.high.y()));
    const double slack = 1e-12 * (std::abs(normal.x()) * reach_x + std::abs(normal.y()) * reach_y + std::abs(offset));
    return normal.x() * x + normal.y() * y - offset < -slack;
  };
  ConvexPolygon out = subject;
  for (int i = 0, n = clipper.size(); i < n && !out.empty(); ++i) {
    const Eigen::Vector2d& a = clipper[i];
    const Eigen::Vector2d e = clipper[next(i, n)] - a;
    const Eigen::Vector2d normal = orientation * Eigen::Vector2d(e.y(), -e.x());
    const double offset = normal.dot(a);
    if (!holds_box(normal, offset)) out = clip_half_plane(out, normal, offset);
  }
  return out;
}

// Green's theorem over the boundary, one triangle (origin, p_i, p_{i+1}) per edge with
// c_i = cross(p_i, p_{i+1}): area = sum c_i / 2, integral of x = sum (x_i + x_{i+1}) c_i / 6,
// integral of y likewise; dividing by the sign of the area makes it orientation independent.
AreaMoments area_moments(const ConvexPolygon& poly) {
  AreaMoments m;
  for (int i = 0, n = poly.size(); i < n; ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[next(i, n)];
    const double c = cross(p, q);
    m.area += c / 2.0;
    m.first_x += (p.x() + q.x()) * c / 6.0;
    m.first_y += (p.y() + q.y()) * c / 6.0;
  }
  if (m.area < 0.0) m = AreaMoments{} - m;
  return m;
}

double area(const ConvexPolygon& poly) { return std::abs(twice_signed_area(poly)) / 2.0; }

double signed_area(const ConvexPolygon& poly) { return twice_signed_area(poly) / 2.0; }

Eigen::Vector2d centroid(const ConvexPolygon& poly) {
  const AreaMoments m = area_moments(poly);
  assert(m.area > 0.0);
  return m.centroid();
}

double area_in_strip(const ConvexPolygon& poly, double x_min, double x_max) {
  return area(clip_to_strip(poly, x_min, x_max));
}

double min_x(const ConvexPolygon& poly) {
  assert(poly.size() > 0);
  double x = poly[0].x();
  for (int i = 1; i < poly.size(); ++i) x = std::min(x, poly[i].x());
  return x;
}

double max_x(const ConvexPolygon& poly) {
  assert(poly.size() > 0);
  double x = poly[0].x();
  for (int i = 1; i < poly.size(); ++i) x = std::max(x, poly[i].x());
  return x;
}

bool contains(const ConvexPolygon& poly, const Eigen::Vector2d& p, double tolerance) {
  return ConvexContainment(poly)(p, tolerance);
}

ConvexContainment::ConvexContainment(const ConvexPolygon& poly)
    : size_(poly.size()), empty_(poly.empty()), orientation_(twice_signed_area(poly) >= 0.0 ? 1.0 : -1.0) {
  for (int i = 0; i < size_; ++i) edges_[i] = {poly[i], poly[next(i, size_)] - poly[i]};
}

// Inside a convex polygon means on the interior side of every edge (see intersect()), within
// tolerance times the edge's length; the length is only needed for a point on the outside.
bool ConvexContainment::operator()(const Eigen::Vector2d& p, double tolerance) const {
  if (empty_) return false;
  for (int k = 0, i = first_test_; k < size_; ++k, i = next(i, size_)) {
    const Edge& edge = edges_[i];
    const double side = orientation_ * cross(edge.step, p - edge.from);
    if (side < 0.0 && side < -tolerance * edge.step.norm()) {
      first_test_ = i;
      return false;
    }
  }
  return true;
}

// Every edge spanning x contributes its crossing height (a vertical edge both end points);
// the slice of a convex polygon is the range of those heights.
std::optional<VerticalSlice> vertical_slice(const ConvexPolygon& poly, double x) {
  bool hit = false;
  VerticalSlice s{0.0, 0.0};
  auto include = [&](double y) {
    s = hit ? VerticalSlice{std::min(s.y_low, y), std::max(s.y_high, y)} : VerticalSlice{y, y};
    hit = true;
  };
  for (int i = 0, n = poly.size(); i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[next(i, n)];
    if ((a.x() - x) * (b.x() - x) > 0.0) continue;
    if (a.x() == b.x()) {
      include(a.y());
      include(b.y());
    } else {
      include(a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y()));
    }
  }
  if (!hit || poly.empty()) return std::nullopt;
  return s;
}

}  // namespace vbrl

namespace vbrl {

// Sort by x then y; the lower chain keeps left turns walking right, the upper chain left
// turns walking back; a point making a right turn or going straight (cross <= 0) is popped.
ConvexPolygon convex_hull(std::array<Eigen::Vector2d, kMaxPolygonVertices> points, int count) {
  assert(count <= kMaxPolygonVertices);
  std::sort(points.begin(), points.begin() + count, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::array<Eigen::Vector2d, 2 * kMaxPolygonVertices> chain;
  int k = 0;
  auto turns_left = [&](const Eigen::Vector2d& p) { return cross(chain[k - 1] - chain[k - 2], p - chain[k - 2]) > 0.0; };
  for (int i = 0; i < count; ++i) {
    while (k >= 2 && !turns_left(points[i])) --k;
    chain[k++] = points[i];
  }
  for (int i = count - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && !turns_left(points[i])) --k;
    chain[k++] = points[i];
  }
  ConvexPolygon hull;
  for (int i = 0; i + 1 < k && hull.size() < kMaxPolygonVertices; ++i) hull.push(chain[i]);
  return hull;
}

}  // namespace vbrl
