// The series of run and convergence: what their input options (options.h) name, read.
#pragma once

#include "options.h"

#include "csd/lines.h"
#include "csd/run.h"
#include "csd/series.h"

#include <optional>
#include <string>

namespace csdcli {

// One input file: its table, the series made from it and its scene.
struct Loaded {
  csd::Table table;
  csd::Series series;
  csd::RunMeta meta;
};
Loaded load(const InputOptions &a, const std::string &file);
// The same without the table: an ave/time file is streamed (csd/stream.h: rows beyond a
// threshold reduced into bounded time bins), so memory does not grow with its length.
Loaded load_series(const InputOptions &a, const std::string &file);

// Time per step: --dt, else from an ave/time file's TimeStep and time columns (nullopt if
// neither tells it).
std::optional<double> time_step(const InputOptions &a, const csd::Table &t,
                                const std::string &file);

} // namespace csdcli
