// Reading the series of run and convergence.
#include "input.h"

#include "csd/avetime.h"
#include "csd/dump.h"
#include "csd/stream.h"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace csdcli {

namespace {

csd::Progress progress_for(const std::string &path, bool quiet) {
  if (quiet) return {};
  return [path](std::uint64_t done, std::uint64_t total) {
    constexpr std::uint64_t kLarge = std::uint64_t{64} << 20; // report only for long inputs
    if (total < kLarge) return;
    fmt::print(stderr, "\rcsd: reading {}: {:3.0f} % of {:.0f} MB", path,
               100.0 * static_cast<double>(std::min(done, total)) / static_cast<double>(total),
               static_cast<double>(total) / 1e6);
    if (done >= total) std::fputc('\n', stderr);
  };
}

// The table a run is made of: one ave/time file, or all dump files together; `title` gets
// the ave/time file's title line.
csd::Table read_table(const InputOptions &a, const std::string &file, std::string &title) {
  if (a.dump) {
    csd::DumpSeriesOptions d = a.dump_series;
    d.dt = a.series.dt;
    return csd::dump_series(a.files, d, progress_for(file, a.quiet));
  }
  const auto f = csd::read_avetime(file, progress_for(file, a.quiet));
  title = f.blocks.empty() ? std::string() : f.blocks.front().title;
  const csd::Table t = csd::merge_blocks(f);
  return a.row > 0 ? csd::select_row(t, a.row, file) : t;
}

// The scene of one file: the title's, with each option the user gave in its place (a warning
// when they differ: the option wins, as asked, but a mislabelled run is easy to make).
csd::RunMeta scene_of(const InputOptions &a, const std::string &file, const std::string &title) {
  // the title's fields, the options' values (defaults) for those it lacks; given options win
  const csd::RunMeta in_title = csd::meta_from_title(title, a.meta);
  csd::RunMeta m = in_title;
  auto take = [&](CLI::Option *opt, const char *name, auto &field, auto given, auto titled) {
    if (!opt->count()) return;
    field = given;
    if (given != titled)
      std::cerr << "csd: warning: " << file << ": --" << name << " " << given
                << " differs from the file's title (" << name << "=" << titled << "); using --"
                << name << "\n";
  };
  take(a.shape_opt, "shape", m.shape, a.meta.shape, in_title.shape);
  take(a.W_opt, "W", m.W, a.meta.W, in_title.W);
  take(a.L_opt, "L", m.L, a.meta.L, in_title.L);
  take(a.seed_opt, "seed", m.seed, a.meta.seed, in_title.seed);
  take(a.ngrains_opt, "ngrains", m.ngrains, a.meta.ngrains, in_title.ngrains);
  if (m.shape == csd::kUnknownShape)
    std::cerr << "csd: warning: " << file
              << ": no shape: the series' title names none (no 'shape=') and --shape was not "
                 "given; the run is labelled '"
              << csd::kUnknownShape
              << "', which csd fit, beverloo and plot leave out: give --shape (none for a run "
                 "without obstacle).\n";
  return m;
}

// The grain mass and the mass column of a scene with other grains (csd::grains_from_title); the
// options given on the command line win.
void grains_of(const InputOptions &a, const std::string &title, csd::SeriesOptions &so) {
  csd::grains_from_title(title, so, !a.series.mass.empty(),
                         a.mass_per_grain_opt && a.mass_per_grain_opt->count() > 0);
}

} // namespace

Loaded load(const InputOptions &a, const std::string &file) {
  csd::SeriesOptions so = a.series;
  if (a.dump) { // the columns csd::dump_series makes
    so.time = "time";
    so.count = "count";
    so.mass.clear();
    if (so.force == csd::series_column("force")) so.force = "fy";
  }
  std::string title;
  Loaded l;
  l.table = read_table(a, file, title);
  l.meta = scene_of(a, file, title);
  grains_of(a, title, so);
  l.series = csd::make_series(l.table, so, file);
  return l;
}

Loaded load_series(const InputOptions &a, const std::string &file) {
  if (a.dump) return load(a, file);
  // the title is the file's first line (fix ave/time's title1): it decides how M(t) is read
  std::string first;
  std::ifstream in(file);
  std::getline(in, first);
  csd::SeriesOptions so = a.series;
  grains_of(a, first, so);
  auto st = csd::read_series(file, so, a.row, {}, progress_for(file, a.quiet));
  Loaded l;
  l.meta = scene_of(a, file, st.title);
  l.series = std::move(st.series);
  return l;
}

std::optional<double> time_step(const InputOptions &a, const csd::Table &t,
                                const std::string &file) {
  if (a.series.dt || a.dump) return a.series.dt;
  const std::size_t cs = t.find_name("TimeStep");
  std::size_t ct = t.columns.size();
  for (const auto &n : csd::time_column_names())
    if (ct == t.columns.size()) ct = t.find_name(n);
  if (!a.series.time.empty()) ct = t.find(a.series.time, file);
  if (cs < t.columns.size() && ct < t.columns.size() && t.rows() >= 2 &&
      t.at(t.rows() - 1, cs) > t.at(0, cs))
    return (t.at(t.rows() - 1, ct) - t.at(0, ct)) / (t.at(t.rows() - 1, cs) - t.at(0, cs));
  return std::nullopt;
}

} // namespace csdcli
