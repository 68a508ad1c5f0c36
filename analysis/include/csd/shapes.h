// The scene's shapes, defined once in inputs/shapes.tsv: the names in.silo takes, the obstacle
// style and envelope it builds for each, the label of the tables and the paper's Table I. csd
// carries a copy of the file built in; SILO_SHAPES names another (a test's, a new shape's).
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace csd {

// The paper's Table I for one shape: C_SD and its standard error from experiment and from
// simulation (NAN where the paper gives none).
struct PaperCsd {
  double experiment, experiment_err, simulation, simulation_err;
};

struct Shape {
  std::string name;          // -var shape of in.silo, the shape of the tables
  std::string style;         // in.silo's obstacle style (circle, bar, ellipse, square, ..., none)
  std::string width, height; // the envelope's bounding box, d, as LAMMPS expressions
  bool paper = false;        // one of the paper's scenes
  std::string label;         // the name in the tables
  int table1 = 0;            // its row in the paper's Table I, 0 = not in it
  PaperCsd csd{};            // the paper's values (meaningful when table1 > 0)
};

struct ShapeTable {
  std::string source;                               // the file it was read from, for messages
  std::vector<Shape> shapes;                        // in the file's order
  const Shape *find(const std::string &name) const; // nullptr if not listed
};

// The table of a shapes file's text; ParseError (naming source and the line) on a wrong header,
// a row without 11 fields, a repeated or blank name, or a value that does not parse.
ShapeTable parse_shapes(std::istream &in, const std::string &source);
ShapeTable read_shapes(const std::string &path);

// The file named by $SILO_SHAPES, else the copy of inputs/shapes.tsv built into csd; read once.
const ShapeTable &shapes();

// The names, the paper's first then the others: "circle, ..., none (the paper's) or bar4, ...".
std::string shape_names(const ShapeTable &t);

// The shape table of in.silo: one `if` line per shape setting ostyle, ow and oh, and the error
// for an unknown name, between the two marker lines.
std::string shapes_lammps(const ShapeTable &t);

// The text of an in.silo with the lines from its begin marker to its end marker replaced by
// shapes_lammps(t); InputError if it lacks either marker (path names it in the message).
std::string splice_lammps(const std::string &in_silo, const ShapeTable &t, const std::string &path);

// The text with its generated block, from the line `begin` to the next line `end`, replaced by
// `block` (which holds both lines); InputError naming path and `what` (the block, e.g. "shape
// table") if it lacks either line.
std::string splice_block(const std::string &text, const std::string &begin, const std::string &end,
                         const std::string &block, const std::string &what,
                         const std::string &path);

} // namespace csd
