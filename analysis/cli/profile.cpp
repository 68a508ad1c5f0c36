// csd profile: the load along obstacle outlines.
#include "profile.h"

#include "csd/errors.h"
#include "csd/profile.h"

#include <iostream>

namespace csdcli {

CLI::App *add_profile(CLI::App &app, ProfileOptions &opt) {
  auto *c = app.add_subcommand(
      "profile", "Time-averaged load along obstacle outlines (compute obstacle/profile, fix "
                 "ave/time mode vector files), one per shape: table and figure");
  c->add_option("files", opt.files, "fix ave/time files of compute obstacle/profile")->required();
  c->add_option("--label", opt.labels, "one label per file (default: the file names)");
  add_profile_span(c, opt.span);
  add_format_flags(c, opt.format, {{Format::csv, "CSV instead of Markdown"}});
  add_plot_options(c, opt.plot, "--plot", "write the figure into this directory");
  return c;
}

int cmd_profile(const ProfileOptions &opt) {
  const std::vector<std::string> &labels = opt.labels.empty() ? opt.files : opt.labels;
  std::vector<csd::Profile> ps;
  for (const auto &f : opt.files)
    ps.push_back(opt.span.average(f));
  if (labels.size() != ps.size()) throw csd::InputError("give one --label per file");
  csd::write_profiles(std::cout, labels, ps, opt.format == Format::csv);
  if (!opt.plot.dir.empty()) csd::plot_profiles(labels, ps, "profile", opt.plot.options());
  return 0;
}

} // namespace csdcli
