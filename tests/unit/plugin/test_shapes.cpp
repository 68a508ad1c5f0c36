// Geometry of the frozen-grain structures: sizes are the envelope's bounding box, outlines have
// no hole a grain could pass, polygons keep every grain inside, and bad sizes are refused.
#include "silo/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace SiloShapes;

namespace {

constexpr double EPS = 1e-9;

void expect_box(const Grains &g, double d, double xlo, double xhi, double ylo, double yhi) {
  const Box b = envelope(g.centres, d);
  EXPECT_NEAR(b.xlo, xlo, EPS);
  EXPECT_NEAR(b.xhi, xhi, EPS);
  EXPECT_NEAR(b.ylo, ylo, EPS);
  EXPECT_NEAR(b.yhi, yhi, EPS);
}

// Every grain's nearest neighbour is within `spacing`, hence below one diameter: no gap.
void expect_closed(const Grains &g, const Options &opt) {
  const double worst = largest_neighbour_distance(g.centres);
  EXPECT_LE(worst, opt.spacing * (1 + 1e-7));
  EXPECT_LT(worst, opt.diameter);
}

} // namespace

TEST(Shapes, CircleCentresLieOnRadiusWidthMinusDiameterOverTwo) {
  Options opt;
  const Grains g = ellipse(17.0, 6.0, 8.0, 8.0, opt);
  for (const Point &p : g.centres)
    EXPECT_NEAR(std::hypot(p.x - 17.0, p.y - 10.0), 3.5, 1e-6);
  expect_box(g, 1.0, 13.0, 21.0, 6.0, 14.0);
  expect_closed(g, opt);
  EXPECT_NEAR(g.centre.x, 17.0, EPS);
  EXPECT_NEAR(g.centre.y, 10.0, EPS);
}

TEST(Shapes, EllipseEnvelopeIsRequestedBox) {
  for (const double aspect : {1.584, 3.146}) {
    Options opt;
    const double w = 4.62, h = 4.62 * aspect;
    const Grains g = ellipse(0.0, 2.5, w, h, opt);
    expect_box(g, 1.0, -0.5 * w, 0.5 * w, 2.5, 2.5 + h);
    expect_closed(g, opt);
    // centres on the ellipse of semi-axes (w-d)/2, (h-d)/2
    const double a = 0.5 * (w - 1), b = 0.5 * (h - 1);
    for (const Point &p : g.centres)
      EXPECT_NEAR(std::pow(p.x / a, 2) + std::pow((p.y - 2.5 - 0.5 * h) / b, 2), 1.0, 1e-6);
  }
}

TEST(Shapes, TriangleAndInvertedTriangleEnvelopes) {
  Options opt;
  const double h = 7.0 * std::sqrt(3.0) / 2.0 + 1.0; // side of the centre triangle is 8 - d
  const Grains up = triangle(17.0, 3.0, 8.0, false, opt);
  expect_box(up, 1.0, 13.0, 21.0, 3.0, 3.0 + h);
  expect_closed(up, opt);
  const Grains down = triangle(17.0, 3.0, 8.0, true, opt);
  expect_box(down, 1.0, 13.0, 21.0, 3.0, 3.0 + h);
  expect_closed(down, opt);
  // apex up: the lowest row is the flat base, eight grains wide; apex down: one grain at ylow
  int low_up = 0, low_down = 0;
  for (const Point &p : up.centres)
    low_up += std::fabs(p.y - 3.5) < EPS;
  for (const Point &p : down.centres)
    low_down += std::fabs(p.y - 3.5) < EPS;
  EXPECT_EQ(low_up, 15); // 7 d of base at spacing 0.5, both ends
  EXPECT_EQ(low_down, 1);
  EXPECT_NEAR(up.centre.y, 3.5 + (h - 1.0) / 3.0, EPS); // centroid of the centre triangle
}

TEST(Shapes, BarOneGrainThickIsOneRow) {
  Options opt;
  const Grains g = bar(17.0, 5.0, 6.0, 1.0, opt);
  expect_box(g, 1.0, 14.0, 20.0, 5.0, 6.0);
  expect_closed(g, opt);
  EXPECT_EQ(g.centres.size(), 11u); // 5 d between the end centres at 0.5 spacing
  for (const Point &p : g.centres)
    EXPECT_NEAR(p.y, 5.5, EPS);
}

TEST(Shapes, ThickBarAndFill) {
  Options opt;
  opt.fill = true;
  const Grains g = bar(0.0, 0.0, 10.0, 4.0, opt);
  expect_box(g, 1.0, -5.0, 5.0, 0.0, 4.0);
  // filled interior: a lattice point at the centre line exists
  bool centre = false;
  for (const Point &p : g.centres)
    centre |= std::fabs(p.x) < EPS && std::fabs(p.y - 2.0) < EPS;
  EXPECT_TRUE(centre);
}

TEST(Shapes, PolygonGrainsStayInsideAndTouchEveryEdge) {
  Options opt;
  const std::vector<Point> diamond = {{0, 0}, {4, 4}, {0, 8}, {-4, 4}};
  const Grains g = polygon(diamond, opt);
  expect_closed(g, opt);
  const double r = 0.5;
  for (size_t e = 0; e < diamond.size(); ++e) {
    const Point a = diamond[e], b = diamond[(e + 1) % diamond.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double closest = 1e9;
    for (const Point &p : g.centres) {
      // distance from the centre to the edge's line, positive inside (counter-clockwise input)
      const double dist = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len;
      EXPECT_GE(dist, r - EPS); // no grain sticks out
      closest = std::min(closest, dist);
    }
    EXPECT_NEAR(closest, r, EPS); // grains touch the edge
  }
  EXPECT_NEAR(g.centre.x, 0.0, EPS);
  EXPECT_NEAR(g.centre.y, 4.0, EPS);
  // a rectangle's envelope is the rectangle
  expect_box(polygon({{0, 0}, {6, 0}, {6, 3}, {0, 3}}, opt), 1.0, 0.0, 6.0, 0.0, 3.0);
}

TEST(Shapes, FloorGapIsWAndRowSpansTheBox) {
  const Grains g = floor(0.0, 34.0, 0.0, 6.0, 17.0, 1.0);
  double left = -1e9, right = 1e9;
  for (const Point &p : g.centres) {
    if (p.x < 17.0) left = std::max(left, p.x + 0.5);
    if (p.x > 17.0) right = std::min(right, p.x - 0.5);
    EXPECT_GE(p.x - 0.5, -EPS);
    EXPECT_LE(p.x + 0.5, 34.0 + EPS);
  }
  EXPECT_NEAR(right - left, 6.0, EPS);
  EXPECT_EQ(g.centres.size(), 28u); // 14 touching grains on each side of the gap
  EXPECT_TRUE(floor(0.0, 34.0, 0.0, 34.0, 17.0, 1.0).centres.empty());
  EXPECT_EQ(floor(0.0, 34.0, 0.0, 0.0, 17.0, 1.0).centres.size(), 34u);
}

TEST(Shapes, BadSizesAreRefusedWithTheReason) {
  Options opt;
  auto message = [](auto &&f) {
    try {
      f();
    } catch (const GeometryError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { ellipse(0, 0, -8, -8, opt); }), "width must be positive");
  EXPECT_EQ(message([&] { bar(0, 0, 0.5, 1, opt); }), "width must be at least one grain diameter");
  EXPECT_EQ(message([&] { floor(0, 34, 0, 40, 17, 1); }),
            "exit width W = 40.000000 is wider than the box (34.000000)");
  EXPECT_NE(message([&] { floor(0, 34, 0, 10, 2, 1); }).find("extends beyond the box"),
            std::string::npos);
  EXPECT_EQ(message([&] {
              polygon({{0, 0}, {4, 4}, {4, 0}, {0, 4}}, opt);
            }),
            "polygon edges cross each other (it must be simple)");
  EXPECT_NE(message([&] {
              polygon({{0, 0}, {10, 0}, {10, 0.6}, {0, 0.6}}, opt);
            }).find("too thin"),
            std::string::npos);
  Options wide;
  wide.spacing = 1.5;
  EXPECT_NE(message([&] { ellipse(0, 0, 8, 8, wide); }).find("spacing"), std::string::npos);
}

// Outlines: arc length from the start point, outward normals, and the point at an arc length.
TEST(Shapes, CircleOutlineStartsAtTheBottomAndRunsCounterClockwise) {
  const Grains g = ellipse(17.0, 6.0, 8.0, 8.0, Options());
  const Outline &o = g.outline;
  const double R = 3.5, P = 2.0 * M_PI * R;
  EXPECT_TRUE(o.closed());
  EXPECT_NEAR(o.length(), P, 1e-6);
  for (const double theta : {0.0, 0.3, 1.0, 2.5, 4.0, 6.0}) { // angle from the bottom, CCW
    const Point p{17.0 + R * std::sin(theta), 10.0 - R * std::cos(theta)};
    const Location loc = o.locate(p);
    EXPECT_NEAR(loc.s, R * theta, 1e-6) << theta;
    EXPECT_NEAR(loc.normal.x, std::sin(theta), 1e-9);
    EXPECT_NEAR(loc.normal.y, -std::cos(theta), 1e-9);
    EXPECT_NEAR(loc.tangent.x, std::cos(theta), 1e-9);
    EXPECT_NEAR(loc.tangent.y, std::sin(theta), 1e-9);
    const Point q = o.at(R * theta);
    EXPECT_NEAR(q.x, p.x, 1e-6);
    EXPECT_NEAR(q.y, p.y, 1e-6);
  }
}

TEST(Shapes, TriangleOutlineEdgesVerticesAndStart) {
  const Grains g = triangle(17.0, 3.0, 8.0, false, Options());
  const Outline &o = g.outline;
  const double side = 7.0, h = side * std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(o.length(), 3.0 * side, 1e-12);
  // s = 0 at the middle of the base, which faces down
  Location loc = o.locate({17.0, 3.5});
  EXPECT_NEAR(loc.s, 0.0, 1e-12);
  EXPECT_NEAR(loc.normal.y, -1.0, 1e-12);
  // the apex is half-way round; its normal is the bisector (straight up)
  loc = o.locate({17.0, 3.5 + h});
  EXPECT_NEAR(loc.s, 1.5 * side, 1e-12);
  EXPECT_NEAR(loc.normal.x, 0.0, 1e-12);
  EXPECT_NEAR(loc.normal.y, 1.0, 1e-12);
  // mid right edge: normal at 30 degrees above the horizontal
  loc = o.locate({17.0 + 0.25 * side, 3.5 + 0.5 * h});
  EXPECT_NEAR(loc.s, side, 1e-12);
  EXPECT_NEAR(loc.normal.x, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(loc.normal.y, 0.5, 1e-12);
  // every grain of the outline lies on it
  for (const Point &p : g.centres) {
    const Point q = o.at(o.locate(p).s);
    EXPECT_NEAR(std::hypot(q.x - p.x, q.y - p.y), 0.0, 1e-9);
  }
}

TEST(Shapes, ThinBarOutlineIsOpenLeftToRightFacingUp) {
  const Grains g = bar(17.0, 5.0, 6.0, 1.0, Options());
  const Outline &o = g.outline;
  EXPECT_FALSE(o.closed());
  EXPECT_NEAR(o.length(), 5.0, 1e-12);
  const Location loc = o.locate({18.5, 5.5});
  EXPECT_NEAR(loc.s, 4.0, 1e-12);
  EXPECT_NEAR(loc.normal.y, 1.0, 1e-12);
  EXPECT_NEAR(loc.tangent.x, 1.0, 1e-12);
}

TEST(Shapes, DiscRectangleAreaIsExact) {
  const double r = 0.5, A = M_PI * r * r;
  EXPECT_NEAR(disc_rectangle_area({0, 0}, r, -1, 1, -1, 1), A, 1e-15);
  EXPECT_NEAR(disc_rectangle_area({0, 0}, r, 0, 1, -1, 1), 0.5 * A, 1e-15);
  EXPECT_NEAR(disc_rectangle_area({0, 0}, r, 0, 1, 0, 1), 0.25 * A, 1e-15);
  EXPECT_EQ(disc_rectangle_area({0, 0}, r, 0.6, 1, -1, 1), 0.0);
  // a band 0 < y < h through the disc: the circular segment r^2 asin(h/r) + h sqrt(r^2 - h^2)
  for (const double h : {0.1, 0.25, 0.4}) {
    const double band = r * r * std::asin(h / r) + h * std::sqrt(r * r - h * h);
    EXPECT_NEAR(disc_rectangle_area({0.3, 0}, r, -5, 5, 0, h), band, 1e-15) << h;
    EXPECT_NEAR(disc_rectangle_area({0, 0.7}, r, h, 5, 0, 5), 0.5 * A - band, 1e-15);
  }
  // cells of a grid add up to the disc
  double sum = 0.0;
  for (int i = -3; i < 3; ++i)
    for (int j = -3; j < 3; ++j)
      sum +=
          disc_rectangle_area({0.13, -0.07}, r, 0.21 * i, 0.21 * (i + 1), 0.19 * j, 0.19 * (j + 1));
  EXPECT_NEAR(sum, A, 1e-14);
}
