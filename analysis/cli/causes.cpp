// csd causes: C_SD per shape, default and variants, against the paper (the verdict table).
#include "causes.h"

#include "csd/causes.h"
#include "csd/errors.h"
#include "csd/table.h"

#include <fstream>
#include <ostream>

namespace csdcli {

namespace {

/* ---------------------------------------------------------------------- */
// NAME=FILE or NAME=FILE:BASE read into a variant with its runs.
csd::VariantRuns parse_variant(const std::string &spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw csd::InputError("the variant '" + spec +
                          "' is not NAME=FILE or NAME=FILE:BASE: write it so.");
  csd::VariantRuns v;
  v.name = spec.substr(0, eq);
  std::string file = spec.substr(eq + 1);
  if (const auto colon = file.rfind(':'); colon != std::string::npos) {
    v.base = file.substr(colon + 1);
    file.resize(colon);
  }
  v.runs = csd::read_runs(file);
  return v;
}

} // namespace

/* ---------------------------------------------------------------------- */
CLI::App *add_causes(CLI::App &app, CausesOptions &opt) {
  auto *c = app.add_subcommand(
      "causes",
      "The verdict table (docs/results/causes.csv): C_SD per shape and exit width for the "
      "default runs and each variant (NAME=FILE, per-run tables of csd run/collect.sh; the first "
      "is the default, the others are measured against it or against NAME=FILE:BASE on the same "
      "scenes), beside the paper's simulation value with the difference in combined sigma");
  c->add_option("variants", opt.variants, "NAME=FILE or NAME=FILE:BASE, the default first")
      ->required();
  add_fit_selection(c, opt.runs);
  add_format_flags(c, opt.format, {{Format::csv, "CSV (docs/results/causes.csv)"}});
  add_output_option(c, opt.out);
  return c;
}

/* ---------------------------------------------------------------------- */
int cmd_causes(const CausesOptions &opt) {
  std::vector<csd::VariantRuns> variants;
  for (const auto &s : opt.variants)
    variants.push_back(parse_variant(s));
  if (!variants.front().base.empty())
    throw csd::InputError(
        "the first variant is the default and has no base: drop ':" + variants.front().base + "'.");
  for (std::size_t k = 1; k < variants.size(); ++k)
    if (variants[k].base.empty()) variants[k].base = variants.front().name;
  const auto rows = csd::cause_rows(variants, opt.runs.g, opt.runs.sel);
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.format == Format::csv)
    csd::write_causes_csv(os, rows);
  else
    csd::write_causes_markdown(os, rows);
  return 0;
}

} // namespace csdcli
