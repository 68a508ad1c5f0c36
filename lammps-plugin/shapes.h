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

// Grain centres of one structure and the reference point used for its torque.
struct Grains {
  std::vector<Point> centres;
  Point centre;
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

// Largest centre-to-centre distance between each grain and its nearest neighbour (length).
double largest_neighbour_distance(const std::vector<Point> &centres);

} // namespace SiloShapes

#endif
