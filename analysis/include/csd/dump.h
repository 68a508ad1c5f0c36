// Reader for LAMMPS `dump custom` text files (also gzip: `dump custom ... file.gz`, or gzip'd
// afterwards), frame by frame so a 1 GB file never has to fit in memory, and the reduction of
// the frames to the series `csd run` fits (outflow count and obstacle force per frame).
#pragma once

#include "csd/lines.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace csd {

struct DumpFrame {
  double timestep = 0;
  std::optional<double> time; // "ITEM: TIME" (dump_modify time yes), in the input's time unit
  std::size_t natoms = 0;
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}}; // lo/hi per axis, in the input's length unit
  std::vector<std::string> columns;            // from "ITEM: ATOMS id type x y ..."
  std::vector<double> values;                  // natoms x columns, row-major
  std::size_t line = 0;                        // line of "ITEM: TIMESTEP"
  double at(std::size_t atom, std::size_t col) const { return values[atom * columns.size() + col]; }
};

// Calls on_frame for every frame, in file order. The frame object is reused between calls.
void read_dump(const std::string &path, const std::function<void(const DumpFrame &)> &on_frame,
               Progress progress = {});

// How to turn dump frames into a series.
struct DumpSeriesOptions {
  double exit_y = 0;               // the exit plane (length unit of the input)
  std::vector<int> obstacle_types; // atom types making up the obstacle
  std::vector<long> obstacle_ids;  // ... or atom ids (either or both)
  std::vector<int> grain_types;    // flowing grain types; empty = all non-obstacle types
  std::optional<double> dt;        // time step, when the dump has no ITEM: TIME
};

// A table with columns time, count (grains discharged since the first frame: the flowing
// grains no longer above the exit plane, so grains that left the box count as discharged),
// fx, fy (sum of the per-atom forces of the obstacle's atoms, force unit of the input; present
// only when the dump has fx/fy columns). Several files are read in order as one series.
Table dump_series(const std::vector<std::string> &paths, const DumpSeriesOptions &opt,
                  Progress progress = {});

} // namespace csd
