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

// What read_avetime reads, handed out as it is read: a block's header (its table still empty)
// and then that block's rows, one at a time, in the file's order. A sink that throws stops the
// reading with its exception.
class AveTimeSink {
 public:
  virtual ~AveTimeSink() = default;
  // rows_hint: an estimate of the rows of the file (its size / the first data line's length),
  // for the first block of an uncompressed file; 0 otherwise.
  virtual void begin_block(AveTimeBlock block, std::size_t rows_hint) = 0;
  // One row of the current block: its values (vector mode: the step first, as in
  // AveTimeBlock::table) and its 1-based source line.
  virtual void row(const double *values, std::size_t n, std::size_t line) = 0;
};

// Reads `path` into `sink`, with the errors of read_avetime (which is scan_avetime into an
// AveTimeCollector).
void scan_avetime(const std::string &path, AveTimeSink &sink, Progress progress = {});

// The sink that keeps everything: the AveTimeFile read_avetime returns.
class AveTimeCollector : public AveTimeSink {
 public:
  // max_reserve: at most this many rows are reserved up front from the rows hint.
  explicit AveTimeCollector(std::string path,
                            std::size_t max_reserve = static_cast<std::size_t>(-1))
      : max_reserve_(max_reserve) {
    file_.path = std::move(path);
  }
  void begin_block(AveTimeBlock block, std::size_t rows_hint) override;
  void row(const double *values, std::size_t n, std::size_t line) override;
  std::size_t rows() const { return rows_; } // rows of all blocks so far
  const AveTimeFile &file() const { return file_; }
  AveTimeFile take() { return std::move(file_); }

 private:
  AveTimeFile file_;
  std::size_t max_reserve_;
  std::size_t rows_ = 0;
};

// One table from all blocks: they must have the same columns; a block that starts at the step
// the previous one ended with (a fix redefined at the start of the next run writes that step
// again) loses that repeated row.
Table merge_blocks(const AveTimeFile &file);

// In a vector-mode table, the rows whose "Row" column equals `row` (1-based), i.e. one scalar
// series. Throws ParseError when that row never occurs.
Table select_row(const Table &vector_table, std::size_t row, const std::string &path);

// The errors of merge_blocks and select_row, shared with the streaming reader (csd/stream.h).
namespace detail {
[[noreturn]] void columns_differ(const std::string &path, std::size_t header_line,
                                 std::size_t first_line);
[[noreturn]] void no_row_column(const std::string &path);
[[noreturn]] void no_such_row(const std::string &path, std::size_t row);
} // namespace detail

} // namespace csd
