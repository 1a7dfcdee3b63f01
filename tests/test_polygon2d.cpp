// test_polygon2d.cpp: convex clipping, area, centroid and strips against hand computations.
#include <cmath>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "common/polygon2d.h"

namespace vbrl {
namespace {

// Right triangle (0,0) (6,0) (0,3): area 9, centroid (2, 1).
ConvexPolygon triangle() {
  ConvexPolygon t;
  t.push({0.0, 0.0});
  t.push({6.0, 0.0});
  t.push({0.0, 3.0});
  return t;
}

ConvexPolygon reversed(const ConvexPolygon& p) {
  ConvexPolygon r;
  for (int i = p.size() - 1; i >= 0; --i) r.push(p[i]);
  return r;
}

TEST(Polygon2d, AreaAndCentroidOfATriangleInBothOrientations) {
  for (const ConvexPolygon& t : {triangle(), reversed(triangle())}) {
    EXPECT_DOUBLE_EQ(area(t), 9.0);
    const Eigen::Vector2d c = centroid(t);
    EXPECT_NEAR(c.x(), 2.0, 1e-12);
    EXPECT_NEAR(c.y(), 1.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(signed_area(triangle()), 9.0);
  EXPECT_DOUBLE_EQ(signed_area(reversed(triangle())), -9.0);
}

TEST(Polygon2d, HalfPlaneClipCutsTheTriangle) {
  // Keep x <= 3: the trapezoid (0,0) (3,0) (3,1.5) (0,3), area (3 + 1.5) / 2 * 3 = 6.75.
  const ConvexPolygon left = clip_half_plane(triangle(), {1.0, 0.0}, 3.0);
  EXPECT_EQ(left.size(), 4);
  EXPECT_NEAR(area(left), 6.75, 1e-12);
  // Its centroid: x = integral of x (3 - x/2) dx over [0,3] / 6.75 = (13.5 - 4.5) / 6.75.
  EXPECT_NEAR(centroid(left).x(), 9.0 / 6.75, 1e-12);
  EXPECT_TRUE(clip_half_plane(triangle(), {1.0, 0.0}, -1.0).empty());
  EXPECT_NEAR(area(clip_half_plane(triangle(), {1.0, 0.0}, 100.0)), 9.0, 1e-12);
}

TEST(Polygon2d, RectangleClip) {
  const ConvexPolygon square = ConvexPolygon::rectangle(-1.0, -1.0, 1.0, 1.0);
  EXPECT_NEAR(area(clip_to_rectangle(square, 0.0, 0.0, 5.0, 5.0)), 1.0, 1e-12);
  // The triangle is x + 2y <= 6 in the first quadrant; over x in [1, 4] its height
  // (6 - x) / 2 >= 1, so the rectangle [1, 4] x [0, 1] lies inside it: area 3.
  EXPECT_NEAR(area(clip_to_rectangle(triangle(), 1.0, 0.0, 4.0, 1.0)), 3.0, 1e-12);
  EXPECT_TRUE(clip_to_rectangle(triangle(), 7.0, 0.0, 9.0, 1.0).empty());
}

TEST(Polygon2d, IntersectionOfTwoSquares) {
  const ConvexPolygon a = ConvexPolygon::rectangle(0.0, 0.0, 2.0, 2.0);
  const ConvexPolygon b = reversed(ConvexPolygon::rectangle(1.0, 1.5, 3.0, 4.0));
  const ConvexPolygon i = intersect(a, b);
  EXPECT_NEAR(area(i), 0.5, 1e-12);  // [1, 2] x [1.5, 2]
  EXPECT_NEAR(centroid(i).x(), 1.5, 1e-12);
  EXPECT_NEAR(centroid(i).y(), 1.75, 1e-12);
  EXPECT_TRUE(intersect(a, ConvexPolygon::rectangle(5.0, 5.0, 6.0, 6.0)).empty());
}

TEST(Polygon2d, DiamondInsideASquare) {
  // The diamond |x| + |y| <= 1 (area 2) contains the square [-0.5, 0.5]^2 (its corners
  // touch the diamond's edges): the intersection is the square, area 1.
  ConvexPolygon diamond;
  diamond.push({1.0, 0.0});
  diamond.push({0.0, 1.0});
  diamond.push({-1.0, 0.0});
  diamond.push({0.0, -1.0});
  EXPECT_NEAR(area(diamond), 2.0, 1e-12);
  EXPECT_NEAR(area(intersect(diamond, ConvexPolygon::rectangle(-0.5, -0.5, 0.5, 0.5))), 1.0, 1e-12);
  // And by [0, 1]^2: the triangle (0,0) (1,0) (0,1), area 0.5.
  EXPECT_NEAR(area(intersect(diamond, ConvexPolygon::rectangle(0.0, 0.0, 1.0, 1.0))), 0.5, 1e-12);
}

TEST(Polygon2d, AreaInAVerticalStrip) {
  // Triangle height at x is 3 - x/2: area over [2, 4] is integral = 2 * 3 - (16 - 4) / 4 = 3.
  EXPECT_NEAR(area_in_strip(triangle(), 2.0, 4.0), 3.0, 1e-12);
  EXPECT_NEAR(area_in_strip(triangle(), -5.0, 10.0), 9.0, 1e-12);
  EXPECT_NEAR(area_in_strip(triangle(), 6.0, 8.0), 0.0, 1e-12);
}

TEST(Polygon2d, MomentsSubtract) {
  // The square [0,2]^2 minus its corner [1,2]^2 leaves an L of area 3, centroid (5/6, 5/6).
  const AreaMoments l = area_moments(ConvexPolygon::rectangle(0, 0, 2, 2)) -
                        area_moments(ConvexPolygon::rectangle(1, 1, 2, 2));
  EXPECT_NEAR(l.area, 3.0, 1e-12);
  EXPECT_NEAR(l.centroid().x(), 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(l.centroid().y(), 5.0 / 6.0, 1e-12);
}

TEST(Polygon2d, CircleApproximation) {
  ConvexPolygon c;
  const int n = 48;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    c.push({10.0 + 5.0 * std::cos(a), 20.0 + 5.0 * std::sin(a)});
  }
  // Inscribed n-gon: area (n / 2) r^2 sin(2 pi / n).
  EXPECT_NEAR(area(c), 0.5 * n * 25.0 * std::sin(2.0 * std::numbers::pi / n), 1e-9);
  EXPECT_NEAR(centroid(c).x(), 10.0, 1e-9);
  EXPECT_NEAR(min_x(c), 5.0, 1e-12);
  EXPECT_NEAR(max_x(c), 15.0, 1e-12);
}

// clip_to_strip and clip_to_rectangle skip the clips a polygon's bounding box settles; they
// must give exactly what clipping by every side gives.
TEST(Polygon2d, SkippedClipsGiveTheVerticesOfEveryClip) {
  auto every_side = [](const ConvexPolygon& p, double x0, double y0, double x1, double y1) {
    const ConvexPolygon strip = clip_half_plane(clip_half_plane(p, {-1.0, 0.0}, -x0), {1.0, 0.0}, x1);
    return std::pair{strip, clip_half_plane(clip_half_plane(strip, {0.0, -1.0}, -y0), {0.0, 1.0}, y1)};
  };
  auto same = [](const ConvexPolygon& a, const ConvexPolygon& b) {
    ASSERT_EQ(a.size(), b.size());
    for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "vertex " << i;
  };
  // inside, across the left side, across the right, across both, beyond the right, below
  const double boxes[][4] = {{-1, -1, 7, 4}, {1, -1, 7, 4}, {-1, -1, 5, 4}, {1, 0.5, 5, 2},
                             {-9, -1, -2, 4}, {-1, 3.5, 7, 9}};
  for (const auto& b : boxes) {
    for (const ConvexPolygon& t : {triangle(), reversed(triangle())}) {
      const auto [strip, rect] = every_side(t, b[0], b[1], b[2], b[3]);
      same(clip_to_strip(t, b[0], b[2]), strip);
      same(clip_to_rectangle(t, b[0], b[1], b[2], b[3]), rect);
    }
  }
}

TEST(Polygon2d, ContainsAndVerticalSlice) {
  EXPECT_TRUE(contains(triangle(), {1.0, 1.0}));
  EXPECT_TRUE(contains(reversed(triangle()), {1.0, 1.0}));
  EXPECT_TRUE(contains(triangle(), {3.0, 1.5}));  // on the hypotenuse
  EXPECT_FALSE(contains(triangle(), {3.0, 1.6}));
  const auto s = vertical_slice(triangle(), 2.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->y_low, 0.0, 1e-12);
  EXPECT_NEAR(s->y_high, 2.0, 1e-12);
  const auto edge = vertical_slice(triangle(), 0.0);  // along the vertical side
  ASSERT_TRUE(edge.has_value());
  EXPECT_NEAR(edge->y_high - edge->y_low, 3.0, 1e-12);
  EXPECT_FALSE(vertical_slice(triangle(), 6.5).has_value());
}

}  // namespace
}  // namespace vbrl
