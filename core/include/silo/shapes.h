/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: pure 2d geometry of the frozen-grain structures (obstacles and
   the silo floor). No LAMMPS types, so it is unit-tested on its own.

   Conventions (lengths in grain diameters d when d = 1):
   - a shape is a set of grain centres; its envelope is the union of the
     grains' discs, and every named size (width, height, ylow) is the
     envelope's bounding box, exact to round-off;
   - xc is the shape's centre line, ylow the lowest point of its envelope;
   - neighbouring outline grains are at most `spacing` apart (centre to
     centre), so no grain of the same size passes through the outline.
------------------------------------------------------------------------- */

#ifndef SILO_SHAPES_H
#define SILO_SHAPES_H

#include <stdexcept>
#include <string>
#include <vector>

namespace SiloShapes {

struct Point {
  double x, y;
};

// Where a point of a structure lies along its outline: the arc length s of the nearest point of
// the centre outline, the outward unit normal and the unit tangent (direction of growing s).
struct Location {
  double s;
  Point normal, tangent;
};

// The curve the outline grains' centres lie on. Closed outlines run counter-clockwise from
// their start point (s in [0, length)); open ones (a bar one grain thick, the floor) run from
// their first point to their last, with the normal on their left.
class Outline {
 public:
  Outline() = default;
  // Ellipse of semi-axes a, b about c, starting at its lowest point.
  static Outline ellipse(Point c, double a, double b);
  // Polyline through the vertices (counter-clockwise if closed), s = 0 at its point nearest start.
  static Outline path(const std::vector<Point> &vertices, bool closed, Point start);
  double length() const { return total; }
  bool closed() const { return is_closed; }
  Location locate(Point p) const;
  Point at(double s) const;

 protected:
  bool is_ellipse = false, is_closed = false;
  Point c{0.0, 0.0};            // ellipse centre
  double a = 0.0, b = 0.0;      // ellipse semi-axes
  std::vector<Point> v;         // path vertices, or the ellipse tabulated at equal parameter steps
  std::vector<double> cum;      // arc length at each vertex (closed: one more, the full loop)
  double total = 0.0, s0 = 0.0; // full length; raw arc length of the start point
};

// Grain centres of one structure, the reference point used for its torque and its outline.
struct Grains {
  std::vector<Point> centres;
  Point centre;
  Outline outline;
};

// Geometry that cannot be built (negative width, too small for the grains, ...).
class GeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Options common to all obstacle shapes.
struct Options {
  double diameter = 1.0; // grain diameter (length)
  double spacing = 0.5;  // largest centre-to-centre distance along the outline (length)
  bool fill = false;     // also put grains inside the outline
};

// Ellipse with axes along x and y; a circle is an ellipse with width == height.
Grains ellipse(double xc, double ylow, double width, double height, const Options &opt);
// Equilateral triangle, flat base at ylow (apex up), or inverted (apex down at ylow).
Grains triangle(double xc, double ylow, double width, bool inverted, const Options &opt);
// Horizontal bar of the given width and thickness.
Grains bar(double xc, double ylow, double width, double thickness, const Options &opt);
// Simple polygon whose vertices are the envelope: grain centres sit on its inward offset by
// one radius, so the grains touch every edge from inside and none sticks out.
Grains polygon(const std::vector<Point> &vertices, const Options &opt);
// A touching row of grains across [xlo, xhi] at height ycentre, with an exit of clear width W
// between the envelopes of the two grains beside it, centred at xexit.
Grains floor(double xlo, double xhi, double ycentre, double W, double xexit, double diameter);

// Bounding box of the envelope of grains of the given diameter.
struct Box {
  double xlo, xhi, ylo, yhi;
};
Box envelope(const std::vector<Point> &centres, double diameter);

// Area of the intersection of the disc (centre p, radius r) with the rectangle
// [xlo, xhi] x [ylo, yhi], exact to round-off.
double disc_rectangle_area(Point p, double r, double xlo, double xhi, double ylo, double yhi);

// Largest centre-to-centre distance between each grain and its nearest neighbour (length).
double largest_neighbour_distance(const std::vector<Point> &centres);

} // namespace SiloShapes

#endif
