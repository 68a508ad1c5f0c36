// csd shapes: the scene's shapes (inputs/shapes.tsv, or $SILO_SHAPES) for in.silo and scripts.
#include "shapes.h"

#include "options.h"

#include "csd/columns.h"
#include "csd/errors.h"
#include "csd/shapes.h"
#include "csd/thresholds.h"

#include <fstream>
#include <ostream>
#include <sstream>

namespace csdcli {

CLI::App *add_shapes(CLI::App &app, ShapesOptions &opt) {
  auto *c = app.add_subcommand(
      "shapes", "The scene's shapes ($SILO_SHAPES, else inputs/shapes.tsv as built): their names, "
                "one a line, or in.silo's shape table; --in-silo FILE writes FILE with its shape "
                "table, its thresholds (inputs/thresholds.tsv) and its series columns "
                "(inputs/series.tsv) replaced (after editing any of them: csd shapes --in-silo "
                "inputs/in.silo -o inputs/in.silo)");
  auto *format = c->add_option("--format", opt.format, "list or lammps")
                     ->capture_default_str()
                     ->check(CLI::IsMember({"list", "lammps"}));
  c->add_option("--in-silo", opt.in_silo,
                "an in.silo: written with its shape table, thresholds and series columns replaced")
      ->check(CLI::ExistingFile)
      ->excludes(format);
  add_output_option(c, opt.out);
  return c;
}

int cmd_shapes(const ShapesOptions &opt) {
  const csd::ShapeTable &t = csd::shapes();
  std::string text;
  if (!opt.in_silo.empty()) {
    std::ifstream in(opt.in_silo); // read whole before -o opens what may be the same file
    if (!in) throw csd::ParseError(opt.in_silo, 0, "the file cannot be opened.");
    std::ostringstream all;
    all << in.rdbuf();
    text = csd::splice_lammps(all.str(), t, opt.in_silo);
    text = csd::splice_thresholds_lammps(text, csd::thresholds(), opt.in_silo);
    text = csd::splice_series_lammps(text, csd::series_schema(), opt.in_silo);
  } else if (opt.format == "lammps") {
    text = csd::shapes_lammps(t);
  } else {
    for (const auto &s : t.shapes)
      text += s.name + "\n";
  }
  std::ofstream file;
  output(opt.out, file) << text;
  return 0;
}

} // namespace csdcli
