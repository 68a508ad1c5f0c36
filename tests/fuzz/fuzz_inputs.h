// What every fuzz target does with one input, shared by the libFuzzer executables
// (scripts/fuzz.sh) and the unit test that replays the committed corpus and the truncated
// series in every build: the bytes become a file that goes through a reader and everything
// `csd` does with the reader's result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace csdfuzz {

enum class Target {
  AveTime,   // fix ave/time series (scalar or vector mode), to Q and dF/dt as `csd run`
  Dump,      // dump custom frames, to Q and dF/dt as `csd run --dump`
  Log,       // log.lammps, to the wall time per time unit as `csd convergence --log`
  Runs,      // csd run --csv/--json tables, to C_SD and Beverloo fits as `csd fit` / `beverloo`
  Avalanches // <out>.avalanches.txt, to the size statistics as `csd avalanches`
};

// Target name as used for the corpus directories and executables (avetime, dump, log, runs,
// avalanches).
const char *name(Target t);

// Runs one input. Returns "" when it gave a result with finite numbers or one of csd's typed
// errors (ParseError naming the file, InputError, AnalysisError); otherwise what went wrong
// (another exception type, a non-finite result, a ParseError without the file).
std::string run_one(Target t, const std::uint8_t *data, std::size_t size);

} // namespace csdfuzz
