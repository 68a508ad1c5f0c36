// Reader for log.lammps: the thermo table of every run, its "Loop time" line and the MPI task
// timing breakdown, and the total wall time, so that results can be reported with their cost.
#pragma once

#include "csd/lines.h"

#include <optional>
#include <string>
#include <vector>

namespace csd {

struct TimingRow {
  std::string section;              // Pair, Neigh, Comm, Output, Modify, Other
  double min = 0, avg = 0, max = 0; // seconds of wall time (Other has only avg)
  double percent = 0;               // %total
};

struct LogRun {
  Table thermo;            // columns from the thermo header (Step ...), one row per output
  double loop_seconds = 0; // "Loop time of X on P procs for N steps with A atoms"
  int procs = 0;
  long steps = 0;
  long atoms = 0;
  std::vector<TimingRow> timing;
  std::size_t line = 0; // line of the thermo header
  // reset_timestep commands echoed before the run: in.silo resets the step at the exit's
  // opening, so the runs before it fill the silo and the runs after it discharge it
  std::size_t resets = 0;
};

struct LogFile {
  std::string path;
  std::vector<LogRun> runs;                 // completed runs (with a Loop time line)
  std::optional<double> total_wall_seconds; // "Total wall time: h:mm:ss"
};

// Only runs that finished (have their "Loop time") are returned; a run cut off mid-way is
// dropped, since its cost is unknown. Throws ParseError when the log has no finished run.
LogFile read_log(const std::string &path);

} // namespace csd
