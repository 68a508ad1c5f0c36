/* ----------------------------------------------------------------------
   SiloCSD: grain centres of obstacles and of the silo floor (see shapes.h)
------------------------------------------------------------------------- */

#include "silo/shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace SiloShapes {

namespace {

constexpr double PI = 3.14159265358979323846;
// Lengths below this fraction of a diameter are zero (a bar one grain thick has a centre line,
// not a centre rectangle).
constexpr double TINY = 1.0e-12;
// Sub-steps per quadrant when an ellipse's arc length is tabulated; the arc length is then
// known to ~1e-7 relative, far below any spacing a user would notice.
constexpr int ARC_STEPS = 4096;
// Closest outline spacing allowed, in diameters: a hundred grains per diameter already overlap
// almost completely; closer ones would only exhaust memory (and overflow the grain counts).
constexpr double MIN_SPACING = 0.01;

/* ---------------------------------------------------------------------- */
// Reject sizes and options that cannot make a structure of grains.

void check_options(const Options &opt) {
  if (!(opt.diameter > 0.0)) throw GeometryError("diameter must be positive");
  if (!(opt.spacing >= MIN_SPACING * opt.diameter) || opt.spacing > opt.diameter * (1.0 + TINY))
    throw GeometryError("spacing must be between 0.01 and 1 grain diameter (at most one, so that "
                        "no grain can pass between two outline grains), got " +
                        std::to_string(opt.spacing));
}

void check_size(const char *what, double size, double diameter) {
  if (!(size > 0.0)) throw GeometryError(std::string(what) + " must be positive");
  if (size < diameter * (1.0 - TINY))
    throw GeometryError(std::string(what) + " must be at least one grain diameter");
}

/* ---------------------------------------------------------------------- */
// Points from a to b (both included) at most `spacing` apart.

void sample_segment(Point a, Point b, double spacing, std::vector<Point> &out) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(len / spacing - TINY)));
  for (int j = 0; j <= n; ++j) {
    const double t = static_cast<double>(j) / n;
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
}

/* ---------------------------------------------------------------------- */
// Points along a closed polygon, every vertex included, at most `spacing` apart.

void sample_closed(const std::vector<Point> &v, double spacing, std::vector<Point> &out) {
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i) {
    const Point a = v[i], b = v[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= TINY) continue;
    const int m = std::max(1, static_cast<int>(std::ceil(len / spacing - TINY)));
    for (int j = 0; j < m; ++j) {
      const double t = static_cast<double>(j) / m;
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
}

/* ---------------------------------------------------------------------- */
// Twice the signed area of a polygon (positive when counter-clockwise).

double signed_area2(const std::vector<Point> &v) {
  double a = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Point p = v[i], q = v[(i + 1) % v.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a;
}

/* ---------------------------------------------------------------------- */
// Even-odd point-in-polygon test.

bool inside(const std::vector<Point> &v, Point p) {
  bool in = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x)
      in = !in;
  }
  return in;
}

/* ---------------------------------------------------------------------- */
// True when segments pq and rs cross at a point interior to both.

bool segments_cross(Point p, Point q, Point r, Point s) {
  auto orient = [](Point a, Point b, Point c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  const double d1 = orient(p, q, r), d2 = orient(p, q, s);
  const double d3 = orient(r, s, p), d4 = orient(r, s, q);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

bool is_simple(const std::vector<Point> &v) {
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue; // adjacent through the closing edge
      if (segments_cross(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) return false;
    }
  return true;
}

/* ---------------------------------------------------------------------- */
// Interior grains on a square lattice of pitch d, kept clear of the outline grains.

void fill_inside(const std::vector<Point> &outline, Point origin, double d,
                 std::vector<Point> &out) {
  double xlo = outline[0].x, xhi = xlo, ylo = outline[0].y, yhi = ylo;
  for (const Point &p : outline) {
    xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x);
    ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
  }
  const int ilo = static_cast<int>(std::floor((xlo - origin.x) / d));
  const int ihi = static_cast<int>(std::ceil((xhi - origin.x) / d));
  const int jlo = static_cast<int>(std::floor((ylo - origin.y) / d));
  const int jhi = static_cast<int>(std::ceil((yhi - origin.y) / d));
  std::vector<Point> added;
  for (int i = ilo; i <= ihi; ++i)
    for (int j = jlo; j <= jhi; ++j) {
      const Point p{origin.x + i * d, origin.y + j * d};
      if (!inside(outline, p)) continue;
      bool clear = true;
      for (const Point &q : outline)
        if (std::hypot(p.x - q.x, p.y - q.y) < 0.5 * d) {
          clear = false;
          break;
        }
      if (clear) added.push_back(p);
    }
  out.insert(out.end(), added.begin(), added.end());
}

/* ---------------------------------------------------------------------- */
// Grains on a closed counter-clockwise centre polygon, optionally filled; s = 0 at start.

Grains closed_shape(const std::vector<Point> &centre_polygon, Point reference, Point start,
                    const Options &opt) {
  Grains g;
  g.centre = reference;
  g.outline = Outline::path(centre_polygon, true, start);
  sample_closed(centre_polygon, opt.spacing, g.centres);
  if (opt.fill) {
    const std::vector<Point> outline = g.centres;
    fill_inside(outline, reference, opt.diameter, g.centres);
  }
  return g;
}

} // namespace

/* ---------------------------------------------------------------------- */
// Ellipse: centres on the ellipse of semi-axes (width-d)/2 and (height-d)/2, so the envelope's
// bounding box is width x height; each quadrant sampled at equal arc length, so the four
// extreme grains (which set the bounding box) are always present.

Grains ellipse(double xc, double ylow, double width, double height, const Options &opt) {
  check_options(opt);
  check_size("width", width, opt.diameter);
  check_size("height", height, opt.diameter);
  const double a = 0.5 * (width - opt.diameter), b = 0.5 * (height - opt.diameter);
  const Point c{xc, ylow + 0.5 * height};
  Grains g;
  g.centre = c;
  if (a <= TINY * opt.diameter || b <= TINY * opt.diameter) {
    const Point lo{c.x - a, c.y - b}, hi{c.x + a, c.y + b};
    sample_segment(lo, hi, opt.spacing, g.centres);
    if (a <= TINY * opt.diameter && b <= TINY * opt.diameter) g.centres.resize(1);
    g.outline = Outline::path({lo, hi}, false, lo);
    return g;
  }
  g.outline = Outline::ellipse(c, a, b);
  const double quarter = 0.25 * g.outline.length();
  const int m = std::max(1, static_cast<int>(std::ceil(quarter / opt.spacing - TINY)));
  std::vector<Point> q1; // first-quadrant offsets, bottom point included, right point not
  for (int j = 0; j < m; ++j) {
    const Point p = g.outline.at(quarter * j / m);
    q1.push_back({p.x - c.x, p.y - c.y});
  }
  q1[0] = {0.0, -b};
  // mirror the quadrant around the ellipse: bottom -> right -> top -> left
  for (const Point &p : q1)
    g.centres.push_back({c.x + p.x, c.y + p.y});
  for (int j = m; j > 0; --j) {
    const Point p = j == m ? Point{a, 0.0} : q1[j];
    g.centres.push_back({c.x + p.x, c.y - p.y});
  }
  for (const Point &p : q1)
    g.centres.push_back({c.x - p.x, c.y - p.y});
  for (int j = m; j > 0; --j) {
    const Point p = j == m ? Point{a, 0.0} : q1[j];
    g.centres.push_back({c.x - p.x, c.y + p.y});
  }
  if (opt.fill) {
    const std::vector<Point> outline = g.centres;
    fill_inside(outline, c, opt.diameter, g.centres);
  }
  return g;
}

/* ---------------------------------------------------------------------- */
// Equilateral triangle: centres on a triangle of side width-d, one radius above ylow.

Grains triangle(double xc, double ylow, double width, bool inverted, const Options &opt) {
  check_options(opt);
  check_size("width", width, opt.diameter);
  const double r = 0.5 * opt.diameter, side = width - opt.diameter;
  const double h = side * std::sqrt(3.0) / 2.0;
  const double y0 = ylow + r;
  std::vector<Point> v;
  Point centroid;
  if (!inverted) {
    v = {{xc - 0.5 * side, y0}, {xc + 0.5 * side, y0}, {xc, y0 + h}};
    centroid = {xc, y0 + h / 3.0};
  } else {
    v = {{xc, y0}, {xc + 0.5 * side, y0 + h}, {xc - 0.5 * side, y0 + h}};
    centroid = {xc, y0 + 2.0 * h / 3.0};
  }
  if (side <= TINY * opt.diameter)
    return Grains{{{xc, y0}}, {xc, y0}, Outline::path({{xc, y0}}, false, {xc, y0})};
  return closed_shape(v, centroid, {xc, y0}, opt);
}

/* ---------------------------------------------------------------------- */
// Horizontal bar: centres on a rectangle (width-d) x (thickness-d); one grain thick, a line.

Grains bar(double xc, double ylow, double width, double thickness, const Options &opt) {
  check_options(opt);
  check_size("width", width, opt.diameter);
  check_size("thickness", thickness, opt.diameter);
  const double r = 0.5 * opt.diameter;
  const double hw = 0.5 * (width - opt.diameter), ht = thickness - opt.diameter;
  const Point c{xc, ylow + 0.5 * thickness};
  if (ht <= TINY * opt.diameter || hw <= TINY * opt.diameter) {
    Grains g;
    g.centre = c;
    const Point lo{xc - hw, ylow + r}, hi{xc + hw, ylow + r + std::max(ht, 0.0)};
    sample_segment(lo, hi, opt.spacing, g.centres);
    if (hw <= TINY * opt.diameter && ht <= TINY * opt.diameter) g.centres.resize(1);
    g.outline = Outline::path({lo, hi}, false, lo);
    return g;
  }
  const std::vector<Point> v = {
      {xc - hw, ylow + r}, {xc + hw, ylow + r}, {xc + hw, ylow + r + ht}, {xc - hw, ylow + r + ht}};
  return closed_shape(v, c, {xc, ylow + r}, opt);
}

/* ---------------------------------------------------------------------- */
// Polygon: the vertices are the envelope; centres on the inward offset by one radius.

Grains polygon(const std::vector<Point> &vertices, const Options &opt) {
  check_options(opt);
  if (vertices.size() < 3) throw GeometryError("a polygon needs at least 3 vertices");
  std::vector<Point> v = vertices;
  if (!is_simple(v)) throw GeometryError("polygon edges cross each other (it must be simple)");
  double area2 = signed_area2(v);
  if (std::fabs(area2) <= TINY) throw GeometryError("polygon has zero area");
  if (area2 < 0.0) {
    std::reverse(v.begin(), v.end());
    area2 = -area2;
  }
  // area centroid of the envelope polygon: the reference point for the torque
  Point centroid{0.0, 0.0};
  for (size_t i = 0; i < v.size(); ++i) {
    const Point p = v[i], q = v[(i + 1) % v.size()];
    const double w = p.x * q.y - q.x * p.y;
    centroid.x += (p.x + q.x) * w;
    centroid.y += (p.y + q.y) * w;
  }
  centroid.x /= 3.0 * area2;
  centroid.y /= 3.0 * area2;

  const double r = 0.5 * opt.diameter;
  const size_t n = v.size();
  std::vector<Point> off(n);
  for (size_t i = 0; i < n; ++i) {
    const Point p0 = v[(i + n - 1) % n], p1 = v[i], p2 = v[(i + 1) % n];
    const double l1 = std::hypot(p1.x - p0.x, p1.y - p0.y);
    const double l2 = std::hypot(p2.x - p1.x, p2.y - p1.y);
    if (l1 <= TINY || l2 <= TINY) throw GeometryError("polygon has two coincident vertices");
    // inward (left) normals of the edges meeting at p1, for a counter-clockwise polygon
    const Point n1{-(p1.y - p0.y) / l1, (p1.x - p0.x) / l1};
    const Point n2{-(p2.y - p1.y) / l2, (p2.x - p1.x) / l2};
    const double cross = n1.x * n2.y - n1.y * n2.x, dot = n1.x * n2.x + n1.y * n2.y;
    if (std::fabs(cross) < 1e-12 && dot > 0) {
      off[i] = {p1.x + r * n1.x, p1.y + r * n1.y};
    } else {
      // the offset vertex lies along the bisector at r / cos(half the turning angle)
      const double k = r / (1.0 + dot);
      off[i] = {p1.x + k * (n1.x + n2.x), p1.y + k * (n1.y + n2.y)};
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const Point a = v[i], b = v[(i + 1) % n], oa = off[i], ob = off[(i + 1) % n];
    if ((ob.x - oa.x) * (b.x - a.x) + (ob.y - oa.y) * (b.y - a.y) <= 0.0)
      throw GeometryError("polygon is too thin for grains of this diameter: its inward offset by "
                          "one grain radius folds over");
  }
  if (!is_simple(off) || signed_area2(off) <= 0.0)
    throw GeometryError("polygon is too thin for grains of this diameter: its inward offset by "
                        "one grain radius is not a simple polygon");
  return closed_shape(off, centroid, off[0], opt);
}

/* ---------------------------------------------------------------------- */
// Floor: touching grains outward from the exit gap until the next would leave [xlo, xhi].

Grains floor(double xlo, double xhi, double ycentre, double W, double xexit, double diameter) {
  if (!(diameter > 0.0)) throw GeometryError("diameter must be positive");
  if (!(xhi > xlo)) throw GeometryError("floor needs xhi > xlo");
  if (!(W >= 0.0)) throw GeometryError("exit width W must not be negative");
  if (W > xhi - xlo + TINY)
    throw GeometryError("exit width W = " + std::to_string(W) + " is wider than the box (" +
                        std::to_string(xhi - xlo) + ")");
  if (xexit - 0.5 * W < xlo - TINY || xexit + 0.5 * W > xhi + TINY)
    throw GeometryError("the exit gap [" + std::to_string(xexit - 0.5 * W) + ", " +
                        std::to_string(xexit + 0.5 * W) + "] extends beyond the box");
  const double r = 0.5 * diameter, tol = TINY * diameter;
  Grains g;
  g.centre = {xexit, ycentre};
  for (double x = xexit - 0.5 * W - r; x - r >= xlo - tol; x -= diameter)
    g.centres.push_back({x, ycentre});
  std::reverse(g.centres.begin(), g.centres.end());
  for (double x = xexit + 0.5 * W + r; x + r <= xhi + tol; x += diameter)
    g.centres.push_back({x, ycentre});
  if (!g.centres.empty())
    g.outline = Outline::path({g.centres.front(), g.centres.back()}, false, g.centres.front());
  return g;
}

/* ---------------------------------------------------------------------- */
// Bounding box of the union of the grains' discs.

Box envelope(const std::vector<Point> &centres, double diameter) {
  if (centres.empty()) throw GeometryError("no grains");
  const double r = 0.5 * diameter;
  Box b{centres[0].x, centres[0].x, centres[0].y, centres[0].y};
  for (const Point &p : centres) {
    b.xlo = std::min(b.xlo, p.x), b.xhi = std::max(b.xhi, p.x);
    b.ylo = std::min(b.ylo, p.y), b.yhi = std::max(b.yhi, p.y);
  }
  return {b.xlo - r, b.xhi + r, b.ylo - r, b.yhi + r};
}

/* ---------------------------------------------------------------------- */
// An ellipse tabulated at equal steps of its parameter t (from the lowest point, t = -pi/2).

Outline Outline::ellipse(Point c, double a, double b) {
  Outline o;
  o.is_ellipse = o.is_closed = true;
  o.c = c, o.a = a, o.b = b;
  const int n = 4 * ARC_STEPS;
  o.cum.assign(n + 1, 0.0);
  for (int k = 0; k <= n; ++k) {
    const double t = -0.5 * PI + 2.0 * PI * k / n;
    o.v.push_back({a * std::cos(t), b * std::sin(t)});
    if (k > 0)
      o.cum[k] = o.cum[k - 1] + std::hypot(o.v[k].x - o.v[k - 1].x, o.v[k].y - o.v[k - 1].y);
  }
  o.total = o.cum[n];
  return o;
}

/* ---------------------------------------------------------------------- */
// A polyline; its arc length is counted from the point nearest start.

Outline Outline::path(const std::vector<Point> &vertices, bool closed, Point start) {
  Outline o;
  o.is_closed = closed;
  o.v = vertices;
  const size_t n = o.v.size(), nseg = closed ? n : (n > 0 ? n - 1 : 0);
  o.cum.assign(nseg + 1, 0.0);
  for (size_t i = 0; i < nseg; ++i) {
    const Point p = o.v[i], q = o.v[(i + 1) % n];
    o.cum[i + 1] = o.cum[i] + std::hypot(q.x - p.x, q.y - p.y);
  }
  o.total = o.cum[nseg];
  o.s0 = o.locate(start).s;
  return o;
}

/* ---------------------------------------------------------------------- */
// Nearest outline point: its arc length from the start, the outward normal and the tangent.

Location Outline::locate(Point p) const {
  if (is_ellipse) {
    double u = std::atan2((p.y - c.y) / b, (p.x - c.x) / a) + 0.5 * PI; // parameter from the bottom
    if (u < 0.0) u += 2.0 * PI;
    const double step = 2.0 * PI / (static_cast<double>(cum.size()) - 1.0);
    const size_t k = std::min(static_cast<size_t>(u / step), cum.size() - 2);
    const double f = u / step - static_cast<double>(k);
    const double t = u - 0.5 * PI;
    const double nx = std::cos(t) / a, ny = std::sin(t) / b, nl = std::hypot(nx, ny);
    const Point n{nx / nl, ny / nl};
    return {cum[k] + f * (cum[k + 1] - cum[k]), n, {-n.y, n.x}};
  }
  const size_t nv = v.size(), nseg = cum.size() - 1;
  if (nseg == 0) return {0.0, {0.0, 1.0}, {1.0, 0.0}};
  // outward normal of segment i: right of the direction if closed (counter-clockwise), else left
  auto normal = [&](size_t i) {
    const Point q = v[i], r = v[(i + 1) % nv];
    const double l = std::hypot(r.x - q.x, r.y - q.y);
    if (l <= TINY) return Point{0.0, 0.0};
    const double ex = (r.x - q.x) / l, ey = (r.y - q.y) / l;
    return is_closed ? Point{ey, -ex} : Point{-ey, ex};
  };
  size_t best = 0;
  double bestd = std::numeric_limits<double>::infinity(), bestt = 0.0;
  for (size_t i = 0; i < nseg; ++i) {
    const Point q = v[i], r = v[(i + 1) % nv];
    const double dx = r.x - q.x, dy = r.y - q.y, l2 = dx * dx + dy * dy;
    const double t =
        l2 > 0.0 ? std::clamp(((p.x - q.x) * dx + (p.y - q.y) * dy) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(q.x + t * dx - p.x, q.y + t * dy - p.y);
    if (d < bestd - TINY) best = i, bestd = d, bestt = t;
  }
  Point n = normal(best);
  // at a vertex between two segments the normal is the bisector of theirs
  const bool at_start = bestt <= TINY && (is_closed || best > 0);
  const bool at_end = bestt >= 1.0 - TINY && (is_closed || best + 1 < nseg);
  if (at_start || at_end) {
    const Point m = normal(at_start ? (best + nseg - 1) % nseg : (best + 1) % nseg);
    const double l = std::hypot(n.x + m.x, n.y + m.y);
    if (l > TINY) n = {(n.x + m.x) / l, (n.y + m.y) / l};
  }
  double s = cum[best] + bestt * (cum[best + 1] - cum[best]) - s0;
  if (is_closed && s < 0.0) s += total;
  if (is_closed && s >= total) s -= total;
  const Point tangent = is_closed ? Point{-n.y, n.x} : Point{n.y, -n.x};
  return {s, n, tangent};
}

/* ---------------------------------------------------------------------- */
// The outline point at arc length s from the start (taken modulo the length if closed).

Point Outline::at(double s) const {
  if (cum.size() < 2) return v.empty() ? c : v[0];
  double raw = s + s0;
  if (is_closed) raw -= total * std::floor(raw / total);
  const auto it = std::lower_bound(cum.begin(), cum.end(), raw);
  const size_t k = std::clamp(static_cast<size_t>(it - cum.begin()), size_t(1), cum.size() - 1);
  const double f = cum[k] > cum[k - 1] ? (raw - cum[k - 1]) / (cum[k] - cum[k - 1]) : 0.0;
  if (is_ellipse) {
    const double t = -0.5 * PI + 2.0 * PI * (static_cast<double>(k - 1) + f) / (cum.size() - 1.0);
    return {c.x + a * std::cos(t), c.y + b * std::sin(t)};
  }
  const Point q = v[k - 1], r = v[k % v.size()];
  return {q.x + f * (r.x - q.x), q.y + f * (r.y - q.y)};
}

/* ---------------------------------------------------------------------- */
// Area of the disc of radius r about the origin with x <= X and y <= Y: the integral over x of
// the chord below Y, whose pieces (2h, Y + h or 0, h = sqrt(r^2 - x^2)) integrate in closed form.

namespace {
double quadrant_area(double X, double Y, double r) {
  if (X <= -r || Y <= -r) return 0.0;
  X = std::min(X, r);
  auto H = [r](double x) { // antiderivative of h
    const double h = std::sqrt(std::max(0.0, r * r - x * x));
    return 0.5 * (x * h + r * r * std::asin(std::clamp(x / r, -1.0, 1.0)));
  };
  // integral of piece (0: nothing, 1: Y + h, 2: 2h) over [lo, hi] cut at X
  auto piece = [&](int kind, double lo, double hi) {
    hi = std::min(hi, X);
    if (hi <= lo || kind == 0) return 0.0;
    return kind == 2 ? 2.0 * (H(hi) - H(lo)) : Y * (hi - lo) + H(hi) - H(lo);
  };
  if (Y >= r) return piece(2, -r, r);
  const double xs = std::sqrt(r * r - Y * Y); // where the chord's top crosses y = Y
  const int outer = Y >= 0.0 ? 2 : 0;
  return piece(outer, -r, -xs) + piece(1, -xs, xs) + piece(outer, xs, r);
}
} // namespace

double disc_rectangle_area(Point p, double r, double xlo, double xhi, double ylo, double yhi) {
  if (xhi <= xlo || yhi <= ylo) return 0.0;
  const double x1 = xlo - p.x, x2 = xhi - p.x, y1 = ylo - p.y, y2 = yhi - p.y;
  return quadrant_area(x2, y2, r) - quadrant_area(x1, y2, r) - quadrant_area(x2, y1, r) +
         quadrant_area(x1, y1, r);
}

/* ---------------------------------------------------------------------- */
// Largest nearest-neighbour distance: the widest hole in the outline.

double largest_neighbour_distance(const std::vector<Point> &centres) {
  double worst = 0.0;
  for (size_t i = 0; i < centres.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < centres.size(); ++j)
      if (i != j)
        best = std::min(best, std::hypot(centres[i].x - centres[j].x, centres[i].y - centres[j].y));
    worst = std::max(worst, best);
  }
  return centres.size() > 1 ? worst : 0.0;
}

} // namespace SiloShapes
