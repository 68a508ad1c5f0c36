// Reading a fix ave/time series in memory independent of the file's length.
//
// Up to BinningOptions::max_rows rows the file is read as before (read_avetime, merge_blocks,
// select_row, make_series): every row is a point of the Series, and every result is the same
// to the last bit. A longer file is reduced while it is read: consecutive points of the series
// are summed into bins of 2^k rows (k grows by one, merging neighbouring bins pairwise,
// whenever max_bins bins are full), and each bin becomes one point of the Series: the mean time,
// the mean count, load and surface height of its rows. Memory is then O(max_bins) whatever the
// length, and the window search and the fits run on at most max_bins points.
//
// The approximation (docs/analysis.md, "Large files"): the OLS slope over bin means equals the
// slope over the rows up to the rows' spread inside a bin (bins are 1/max_bins of the series or
// less), and the window's ends move by at most one bin. Binned, LineFit::n, tau_int and the
// HAC window count bins, not rows; Series::rows_per_point says how many rows a point holds.
#pragma once

#include "csd/avetime.h"
#include "csd/series.h"

#include <cstddef>
#include <string>
#include <vector>

namespace csd {

struct BinningOptions {
  // Longest series (rows of the file) read exactly, one point per row: 100 000 rows is 25 times
  // the longest series of the study (3923 rows) and 7 MB of table for 9 columns.
  std::size_t max_rows = 100000;
  // Most points (bins) a longer series is reduced to; even, at least 16. A 172-time-unit
  // discharge ends up in 8192-16384 bins 0.01-0.02 time units wide, 1/250 of the clog time or
  // less; the analysis of 16384 points takes ~0.05 s.
  std::size_t max_bins = 16384;
};

// Throws std::invalid_argument when the options cannot work (max_bins odd or below 16).
void check_binning(const BinningOptions &opt);

// Sums of the points of the series in bins of equal numbers of rows (the last bin may hold
// fewer): what a Series of bin means is made of. Units: those of the Series' columns.
class SeriesBinner {
 public:
  // max_bins as in BinningOptions (checked).
  explicit SeriesBinner(std::size_t max_bins);
  // One point: time (time unit), grains since t0, load difference f - f(t0) before the force
  // sign is applied (force unit), surface height (d; ignored unless with_surface), source line.
  void add(double t, double grains, double load, double surface, std::size_t line);
  std::size_t bins() const { return bins_.size() + (cur_.n > 0 ? 1 : 0); } // filled so far
  std::size_t rows() const { return rows_; }                               // points added
  std::size_t rows_per_bin() const { return per_bin_; } // 2^k rows in each full bin
  // The Series of bin means (t, grains, M, F = force_sign * load, surface when with_surface;
  // lines: the first row of each bin).
  Series series(const std::string &source, double mass_per_grain, int force_sign, bool has_force,
                bool with_surface) const;

 private:
  struct Bin {
    std::size_t n = 0, line = 0; // rows, first row's source line
    // sums over the rows of: time (time unit), grains since t0, load difference (force unit),
    // surface height (d)
    double t = 0, grains = 0, load = 0, h = 0;
  };
  void push(const Bin &b);
  std::size_t max_bins_, per_bin_ = 1, rows_ = 0;
  std::vector<Bin> bins_; // full bins, per_bin_ rows each
  Bin cur_;               // the bin being filled
};

struct StreamedSeries {
  Series series;
  std::string title;    // the first block's "# Time-averaged data ..." line, as read_avetime's
  std::size_t rows = 0; // rows of the file's table (every block, before merging and --row)
  bool binned = false;  // whether rows > max_rows: series.rows_per_point > 1 may then hold
};

// The series of a fix ave/time file (vector_row > 0: that row of a vector-mode file), as
// make_series(select_row(merge_blocks(read_avetime(path)))) up to max_rows rows, and binned
// beyond (see above), with the same checks and errors; in the binned case the first problem in
// the file's order is the one reported.
StreamedSeries read_series(const std::string &path, const SeriesOptions &opt,
                           std::size_t vector_row = 0, const BinningOptions &bin = {},
                           Progress progress = {});

} // namespace csd
