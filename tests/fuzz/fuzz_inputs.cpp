#include "fuzz_inputs.h"

#include "csd/avalanche.h"
#include "csd/avetime.h"
#include "csd/beverloo.h"
#include "csd/convergence.h"
#include "csd/csdfit.h"
#include "csd/dump.h"
#include "csd/errors.h"
#include "csd/log.h"
#include "csd/profile.h"
#include "csd/run.h"
#include "csd/stream.h"
#include "csd/table.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace csdfuzz {

namespace {

// The input as a file that exists only in memory (no disk writes at thousands of runs per
// second), readable by path like any file.
class MemFile {
 public:
  MemFile(const std::uint8_t *data, std::size_t size) : fd_(::memfd_create("csd_fuzz", 0)) {
    if (fd_ < 0) throw std::runtime_error("memfd_create failed");
    for (std::size_t done = 0; done < size;) {
      const auto n = ::write(fd_, data + done, size - done);
      if (n <= 0) throw std::runtime_error("write to the memfd failed");
      done += static_cast<std::size_t>(n);
    }
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~MemFile() { ::close(fd_); }
  MemFile(const MemFile &) = delete;
  MemFile &operator=(const MemFile &) = delete;
  const std::string &path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

// A result must be numbers, not inf or NaN ("garbage").
void require_finite(const csd::RunResult &r) {
  for (double v : {r.flow.slope, r.flow.slope_err, r.force.slope, r.force.slope_err, r.window.tmin,
                   r.window.tmax})
    if (!std::isfinite(v)) throw std::logic_error("csd run gave a non-finite number");
  if (r.window.end < r.window.begin + 3) throw std::logic_error("a window of fewer than 3 points");
}

// `csd run FILE` with the default options (scene from the title, columns f_out[1], f_obs[2]);
// a vector-mode file as `csd profile FILE` and `csd run FILE --row 1`.
void avetime(const std::string &path) {
  const csd::AveTimeFile f = csd::read_avetime(path);
  csd::Table t = csd::merge_blocks(f);
  if (f.blocks.front().mode == csd::AveTimeMode::Vector) {
    csd::average_profile(t, 0, 1e300, path); // `csd profile FILE`
    t = csd::select_row(t, 1, path);
  }
  const csd::RunMeta meta = csd::meta_from_title(f.blocks.front().title, {});
  const csd::Series s = csd::make_series(t, {}, path);
  require_finite(csd::analyse_run(s, {}, meta));
  // `csd run` reads through read_series; forced to bin (max_rows = 0), its row-by-row checks
  // and bins of one row must give the same series
  csd::BinningOptions bin;
  bin.max_rows = 0;
  const std::size_t row = f.blocks.front().mode == csd::AveTimeMode::Vector ? 1 : 0;
  csd::Series b;
  try {
    b = csd::read_series(path, {}, row, bin).series;
  } catch (const std::exception &e) { // read exactly above, so no error is expected here
    throw std::logic_error(std::string("the binned reader refused a series make_series read: ") +
                           e.what());
  }
  if (b.t.size() <= bin.max_bins && (b.t != s.t || b.grains != s.grains || b.F != s.F))
    throw std::logic_error("the binned reader's series differs from make_series'");
}

// `csd run --dump FILE --obstacle-type 3 --grain-type 1 --dt 0.001`.
void dump(const std::string &path) {
  csd::DumpSeriesOptions d;
  d.obstacle_types = {3};
  d.grain_types = {1};
  d.dt = 0.001;
  const csd::Table t = csd::dump_series({path}, d);
  csd::SeriesOptions so;
  so.time = "time";
  so.count = "count";
  so.force = t.find_name("fy") < t.columns.size() ? "fy" : "none";
  require_finite(csd::analyse_run(csd::make_series(t, so, path), {}, csd::RunMeta{}));
}

void log(const std::string &path) {
  const csd::LogFile log = csd::read_log(path);
  if (!std::isfinite(csd::wall_per_time(log, 0.001)))
    throw std::logic_error("a non-finite wall time per time unit");
}

// `csd fit`, `csd beverloo` and `csd table --format csv/json` on one table.
void runs(const std::string &path) {
  const auto rows = csd::read_runs(path);
  std::ostringstream out;
  csd::write_runs_csv(out, rows, {});
  for (const auto &r : rows)
    out << csd::run_json(r, {}).dump();
  try {
    out << csd::shapes_json(csd::fit_by_shape(rows)).dump();
  } catch (const csd::AnalysisError &) { // e.g. no run with an obstacle: Beverloo may still work
  }
  csd::fit_beverloo(csd::qno_points(rows));
}

// `csd avalanches FILE`: the statistics of every scene, with and without avalanche 0.
void avalanches(const std::string &path) {
  const csd::AvalancheFile f = csd::read_avalanches(path);
  for (bool keep_first : {false, true}) {
    const auto scenes = csd::avalanche_scenes({f}, keep_first);
    for (const auto &sc : scenes) {
      for (double v : {sc.stats.mean, sc.stats.mean_err, sc.stats.J, sc.stats.J_err,
                       sc.stats.J_tail, sc.stats.J_tail_err, sc.stats.ks})
        if (!std::isfinite(v)) throw std::logic_error("csd avalanches gave a non-finite number");
      const auto &r = sc.rate; // its J or, without a clog, its bound
      for (double v : r.clogs > 0 ? std::vector<double>{r.J, r.J_err, r.mean, r.mean_err}
                                  : std::vector<double>{r.J_upper, r.mean_lower})
        if (!std::isfinite(v) || v < 0)
          throw std::logic_error("csd avalanches gave a clogging rate that is not a number >= 0");
    }
  }
}

} // namespace

const char *name(Target t) {
  switch (t) {
  case Target::AveTime:
    return "avetime";
  case Target::Dump:
    return "dump";
  case Target::Log:
    return "log";
  case Target::Runs:
    return "runs";
  case Target::Avalanches:
    return "avalanches";
  }
  return "?";
}

std::string run_one(Target t, const std::uint8_t *data, std::size_t size) {
  const MemFile file(data, size);
  try {
    switch (t) {
    case Target::AveTime:
      avetime(file.path());
      break;
    case Target::Dump:
      dump(file.path());
      break;
    case Target::Log:
      log(file.path());
      break;
    case Target::Runs:
      runs(file.path());
      break;
    case Target::Avalanches:
      avalanches(file.path());
      break;
    }
  } catch (const csd::ParseError &e) {
    if (std::string(e.what()).rfind(file.path(), 0) != 0)
      return std::string("a ParseError that does not start with the file: ") + e.what();
  } catch (const csd::InputError &) {
  } catch (const csd::AnalysisError &) {
  } catch (const std::exception &e) {
    return std::string("an untyped exception escaped: ") + e.what();
  }
  return "";
}

} // namespace csdfuzz
