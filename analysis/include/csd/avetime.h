// Reader for files written by LAMMPS `fix ave/time ... file F` in scalar and vector mode.
//
// Scalar mode:                          Vector mode:
//   # Time-averaged data for fix ID       # Time-averaged data for fix ID
//   # TimeStep v_time f_out[1] ...         # TimeStep Number-of-rows
//   1000 0.1 12 6.28 ...                   # Row c_prof[1] c_prof[2]
//                                          1000 3
//                                          1 0.5 2.0      (3 rows follow each step line)
// A file may hold several such blocks, e.g. when the outputs of successive LAMMPS inputs were
// concatenated; merge_blocks() joins them into one series.
#pragma once

#include "csd/lines.h"

#include <string>
#include <vector>

namespace csd {

enum class AveTimeMode { Scalar, Vector };

struct AveTimeBlock {
  std::string title;           // the "# Time-averaged data for fix ID" line, without '#'
  std::size_t header_line = 0; // line of the column header
  AveTimeMode mode = AveTimeMode::Scalar;
  // Scalar mode: the header's columns, one row per output step. Vector mode: "TimeStep"
  // followed by the row header ("Row", values...), one row per (step, row) pair.
  Table table;
};

struct AveTimeFile {
  std::string path;
  std::vector<AveTimeBlock> blocks;
};

AveTimeFile read_avetime(const std::string &path, Progress progress = {});

// One table from all blocks: they must have the same columns; a block that starts at the step
// the previous one ended with (a fix redefined at the start of the next run writes that step
// again) loses that repeated row.
Table merge_blocks(const AveTimeFile &file);

// In a vector-mode table, the rows whose "Row" column equals `row` (1-based), i.e. one scalar
// series. Throws ParseError when that row never occurs.
Table select_row(const Table &vector_table, std::size_t row, const std::string &path);

} // namespace csd
