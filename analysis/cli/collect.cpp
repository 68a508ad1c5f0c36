// csd scenes, csd merge: the status of finished scenes, and new rows merged into a table.
#include "collect.h"

#include "options.h"

#include "csd/collect.h"
#include "csd/errors.h"

#include <fstream>
#include <sstream>

namespace csdcli {

namespace {

/* ---------------------------------------------------------------------- */
// The whole text of a file, or ParseError.
std::string read_text(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw csd::ParseError(path, 0, "the file cannot be opened.");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

/* ---------------------------------------------------------------------- */
CLI::App *add_scenes(CLI::App &app, ScenesOptions &opt) {
  auto *c = app.add_subcommand(
      "scenes", "The status of the finished scenes of sweeps (inputs/sweep --runs directories): "
                "one tab-separated row per scene.done, with its wall time from scene.wall");
  c->add_option("runs", opt.runs, "runs directories")->required()->check(CLI::ExistingDirectory);
  add_output_option(c, opt.out);
  return c;
}

/* ---------------------------------------------------------------------- */
int cmd_scenes(const ScenesOptions &opt) {
  std::ofstream file;
  output(opt.out, file) << csd::scenes_tsv(opt.runs);
  return 0;
}

/* ---------------------------------------------------------------------- */
CLI::App *add_merge(CLI::App &app, MergeOptions &opt) {
  auto *c = app.add_subcommand(
      "merge", "Merge a new table into a committed one with the same header (rows keyed by their "
               "first field, the new ones win), sorted by that key; rewrites the committed table");
  c->add_option("old", opt.old_table, "the committed table")->required()->check(CLI::ExistingFile);
  c->add_option("new", opt.new_table, "the rows to merge in")->required()->check(CLI::ExistingFile);
  c->add_flag("--tsv", opt.tsv, "tab-separated tables (else comma-separated)");
  return c;
}

/* ---------------------------------------------------------------------- */
int cmd_merge(const MergeOptions &opt) {
  const std::string merged = csd::merge_tables(read_text(opt.old_table), read_text(opt.new_table),
                                               opt.tsv ? '\t' : ',', opt.old_table);
  open_for_writing(opt.old_table) << merged;
  return 0;
}

} // namespace csdcli
