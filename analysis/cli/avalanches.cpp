// csd avalanches: the avalanche-size statistics of clog-and-unclog runs.
#include "avalanches.h"

#include "csd/avalanche.h"
#include "csd/avalanche_table.h"
#include "csd/plot.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

namespace csdcli {

namespace {

nlohmann::json stats_json(const csd::AvalancheStats &s) {
  return {
      {"n", s.n},       {"n_zero", s.n_zero}, {"mean", s.mean},     {"mean_err", s.mean_err},
      {"sd", s.sd},     {"rho1", s.rho1},     {"J", s.J},           {"J_err", s.J_err},
      {"smin", s.smin}, {"n_tail", s.n_tail}, {"J_tail", s.J_tail}, {"J_tail_err", s.J_tail_err},
      {"ks", s.ks}};
}

nlohmann::json rate_json(const csd::ClogRate &r) {
  // NaN (no clog: no J, only its bound) is written as null
  return {{"clogs", r.clogs}, {"cut", r.cut},           {"grains", r.grains},
          {"J", r.J},         {"J_err", r.J_err},       {"J_upper", r.J_upper},
          {"mean", r.mean},   {"mean_err", r.mean_err}, {"mean_lower", r.mean_lower}};
}

// A file's or a scene's JSON: the size statistics where two or more avalanches clogged, and the
// clogging rate over all grains passed ("rate").
nlohmann::json scene_json(const std::vector<long> &sizes, const csd::ClogRate &rate, long smin) {
  nlohmann::json j = sizes.size() >= 2 ? stats_json(csd::avalanche_stats(sizes, smin))
                                       : nlohmann::json{{"n", sizes.size()}};
  j["rate"] = rate_json(rate);
  return j;
}

std::string stats_row(const csd::AvalancheStats &s) {
  return fmt::format("{} | {:.4g} +- {:.2g} | {:.3g} | {:.4g} +- {:.2g} | {} | {} | {:.4g} +- "
                     "{:.2g} | {:.3f}",
                     s.n, s.mean, s.mean_err, s.rho1, s.J, s.J_err, s.smin, s.n_tail, s.J_tail,
                     s.J_tail_err, s.ks);
}

} // namespace

CLI::App *add_avalanches(CLI::App &app, AvalancheOptions &opt) {
  auto *c = app.add_subcommand(
      "avalanches",
      "Avalanche sizes of clog-and-unclog runs (in.silo -var protocol avalanche, "
      "<out>.avalanches.txt): mean size <s> with its error, clogging probability per grain "
      "J = 1/(<s>+1), geometric (exponential) fit of the tail, survival figure and <s> against L; "
      "with --json also the clogging rate over every grain passed, runs cut by tmax included");
  c->add_option("files", opt.files, "avalanches files")->required()->check(CLI::ExistingFile);
  c->add_flag("--keep-first", opt.keep_first,
              "also use avalanche 0 (it starts from the filled silo, not from an unclog)");
  c->add_option("--smin", opt.smin, "first size of the tail fit, grains (default: the median)")
      ->check(CLI::Range(0L, 1000000000L));
  add_format_flags(c, opt.format,
                   {{Format::json, "JSON output"},
                    {Format::csv, "the scene table as CSV (docs/results/avalanches.csv: "
                                  "shape,W,L,files,n,n_zero,mean,...,gain,gain_err)"},
                    {Format::markdown, "the scene table and the findings in sentences (a "
                                       "report's section)"}});
  add_output_option(c, opt.output);
  add_plot_options(c, opt.plot, "--plot", "write the figures into this directory");
  return c;
}

int cmd_avalanches(const AvalancheOptions &opt) {
  std::vector<csd::AvalancheFile> files;
  for (const auto &f : opt.files)
    files.push_back(csd::read_avalanches(f));
  const auto scenes = csd::avalanche_scenes(files, opt.keep_first, opt.smin);
  std::ofstream file;
  std::ostream &out = output(opt.output, file);
  if (opt.format == Format::csv) {
    csd::write_avalanches_csv(out, scenes);
  } else if (opt.format == Format::markdown) {
    csd::write_avalanches_markdown(out, scenes);
    out << "\n";
    csd::write_avalanches_summary(out, scenes);
  } else if (opt.format == Format::json) {
    nlohmann::json j{{"files", nlohmann::json::array()}, {"scenes", nlohmann::json::array()}};
    for (const auto &f : files) {
      auto row = scene_json(csd::avalanche_sizes(f, opt.keep_first),
                            csd::clog_rate({f}, opt.keep_first), opt.smin);
      row.update({{"file", f.path}, {"shape", f.shape}, {"W", f.W}, {"L", f.L}, {"seed", f.seed}});
      j["files"].push_back(row);
    }
    const auto gains = csd::avalanche_gains(scenes);
    std::size_t k = 0;
    for (const auto &s : scenes) {
      auto row = s.has_stats ? stats_json(s.stats) : nlohmann::json{{"n", s.stats.n}};
      row["rate"] = rate_json(s.rate);
      row.update({{"shape", s.shape}, {"W", s.W}, {"L", s.L}, {"files", s.files}});
      const auto &g = gains[k++];
      if (!std::isnan(g.gain)) row.update({{"gain", g.gain}, {"gain_err", g.gain_err}});
      j["scenes"].push_back(row);
    }
    out << j.dump(2) << "\n";
  } else {
    csd::require_stats(scenes, "the text output");
    const std::string head = "| n | <s> | rho1 | J | smin | n_tail | J_tail | KS |";
    auto rule = [](int columns) {
      std::string r = "|";
      for (int k = 0; k < columns; k++)
        r += "---|";
      return r + "\n";
    };
    out << "| file | shape | W | L | seed " << head << "\n" << rule(13);
    for (const auto &f : files)
      out << fmt::format(
          "| {} | {} | {:g} | {:g} | {} | {} |\n", f.path, f.shape, f.W, f.L, f.seed,
          stats_row(csd::avalanche_stats(csd::avalanche_sizes(f, opt.keep_first), opt.smin)));
    out << "\n";
    csd::write_avalanches_markdown(out, scenes);
  }
  if (!opt.plot.dir.empty())
    for (const auto &f : csd::plot_avalanches(scenes, "avalanches", opt.plot.options()))
      std::cerr << f << "\n";
  return 0;
}

} // namespace csdcli
