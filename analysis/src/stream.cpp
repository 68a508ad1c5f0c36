#include "csd/stream.h"

#include "csd/errors.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace csd {

void check_binning(const BinningOptions &opt) {
  if (opt.max_bins < 16 || opt.max_bins % 2 != 0)
    throw std::invalid_argument(
        "The most bins of a long series (max_bins = " + std::to_string(opt.max_bins) +
        ") must be an even number of at least 16, since full bins are "
        "merged pairwise.");
}

SeriesBinner::SeriesBinner(std::size_t max_bins) : max_bins_(max_bins) {
  BinningOptions o;
  o.max_bins = max_bins;
  check_binning(o);
  bins_.reserve(max_bins_);
}

void SeriesBinner::add(double t, double grains, double load, double surface, std::size_t line) {
  ++rows_;
  if (cur_.n == 0) { // the first row's values as they are: a bin of one row is that row
    cur_ = {1, line, t, grains, load, surface};
  } else {
    ++cur_.n;
    cur_.t += t;
    cur_.grains += grains;
    cur_.load += load;
    cur_.h += surface;
  }
  if (cur_.n == per_bin_) {
    push(cur_);
    cur_ = Bin{};
  }
}

void SeriesBinner::push(const Bin &b) {
  bins_.push_back(b);
  if (bins_.size() < max_bins_) return;
  // Full: neighbours merge pairwise into max_bins / 2 bins of twice the rows (exact: sums add).
  for (std::size_t j = 0; j < max_bins_ / 2; ++j) {
    const Bin &x = bins_[2 * j], &y = bins_[2 * j + 1];
    bins_[j] = {x.n + y.n, x.line, x.t + y.t, x.grains + y.grains, x.load + y.load, x.h + y.h};
  }
  bins_.resize(max_bins_ / 2);
  per_bin_ *= 2;
}

Series SeriesBinner::series(const std::string &source, double mass_per_grain, int force_sign,
                            bool has_force, bool with_surface) const {
  Series s;
  s.source = source;
  s.mass_per_grain = mass_per_grain;
  s.force_sign = force_sign;
  s.has_force = has_force;
  s.rows_per_point = per_bin_;
  const std::size_t n = bins();
  s.t.reserve(n);
  s.grains.reserve(n);
  s.M.reserve(n);
  s.F.reserve(n);
  s.lines.reserve(n);
  if (with_surface) s.surface.reserve(n);
  auto point = [&](const Bin &b) {
    const auto rows = static_cast<double>(b.n);
    s.t.push_back(b.t / rows);
    s.grains.push_back(b.grains / rows);
    s.M.push_back(s.grains.back() * mass_per_grain);
    s.F.push_back(force_sign * (b.load / rows));
    s.lines.push_back(b.line);
    if (with_surface) s.surface.push_back(b.h / rows);
  };
  for (const Bin &b : bins_)
    point(b);
  if (cur_.n > 0) point(cur_);
  return s;
}

namespace {

// One row as a one-row table, for check_repeat's message.
Table one_row(const std::vector<std::string> &columns, const double *v, std::size_t line) {
  Table t;
  t.columns = columns;
  t.values.assign(v, v + columns.size());
  t.lines.push_back(line);
  return t;
}

// merge_blocks, select_row and make_series done row by row, into a SeriesBinner: only the
// previous row and the bins are kept.
class BinnedSink : public AveTimeSink {
 public:
  BinnedSink(std::string path, const SeriesOptions &opt, std::size_t vector_row,
             std::size_t max_bins)
      : path_(std::move(path)), opt_(opt), vector_row_(vector_row), binner_(max_bins) {
    check_mass_per_grain(opt_);
  }

  void begin_block(AveTimeBlock block, std::size_t) override {
    if (blocks_++ == 0) {
      header_.columns = block.table.columns;
      first_header_line_ = block.header_line;
      if (vector_row_ > 0) {
        row_col_ = header_.find_name("Row");
        if (row_col_ == header_.columns.size()) detail::no_row_column(path_);
      }
      col_ = series_columns(header_, opt_, path_);
    } else {
      if (block.table.columns != header_.columns)
        detail::columns_differ(path_, block.header_line, first_header_line_);
      skipping_ = true; // the repeat of the previous block's last step (see merge_blocks)
    }
  }

  void row(const double *v, std::size_t n, std::size_t line) override {
    // merge_blocks: a block's first rows at the step the previous one ended with are dropped
    if (skipping_ && !last_.empty()) {
      if (v[0] == last_[0]) {
        check_repeat(one_row(header_.columns, last_.data(), last_line_), 0,
                     one_row(header_.columns, v, line), 0, path_);
        return;
      }
      skipping_ = false;
    }
    last_.assign(v, v + n);
    last_line_ = line;
    // select_row
    if (vector_row_ > 0 && v[row_col_] != static_cast<double>(vector_row_)) return;
    // make_series
    const double t = v[col_.time] * col_.scale_t;
    if (selected_++ == 0) t0_ = opt_.t0 ? *opt_.t0 : t;
    if (t < prev_t_) detail::time_backwards(path_, line, t, prev_t_, prev_line_);
    if (selected_ > 1 && v[col_.count] < prev_[col_.count])
      detail::count_decreases(path_, header_.columns[col_.count], line, v[col_.count], prev_line_,
                              prev_[col_.count]);
    if (t == prev_t_) { // the same output step written twice at a run boundary
      check_repeat(one_row(header_.columns, prev_.data(), prev_line_), 0,
                   one_row(header_.columns, v, line), 0, path_);
      return;
    }
    prev_t_ = t;
    prev_.assign(v, v + n);
    prev_line_ = line;
    if (t < t0_) return;
    const double f = col_.has_force ? v[col_.force] : 0.0;
    if (binner_.rows() == 0) {
      c0_ = v[col_.count];
      f0_ = f;
    }
    const double grains = (v[col_.count] - c0_) * col_.per_grain;
    if (!(grains <= kMaxCount) || !std::isfinite(t)) detail::not_a_count(path_, line, grains, t);
    f_sum_ += f;
    binner_.add(t, grains, f - f0_, col_.has_surface ? v[col_.surface] : 0.0, line);
  }

  Series finish() const {
    if (vector_row_ > 0 && selected_ == 0) detail::no_such_row(path_, vector_row_);
    if (binner_.rows() < 3) detail::too_few_points(path_, binner_.rows(), t0_);
    const int sign = opt_.force_sign != 0 ? (opt_.force_sign > 0 ? 1 : -1) : f_sum_ < 0 ? -1 : 1;
    return binner_.series(path_, opt_.mass_per_grain, sign, col_.has_force, col_.has_surface);
  }

 private:
  std::string path_;
  SeriesOptions opt_;
  std::size_t vector_row_;
  SeriesBinner binner_;
  Table header_; // the first block's columns, no rows
  std::size_t first_header_line_ = 0, blocks_ = 0, row_col_ = 0;
  SeriesColumns col_;
  bool skipping_ = false;
  std::vector<double> last_, prev_; // the last merged row, the last row of the series' checks
  std::size_t last_line_ = 0, prev_line_ = 0, selected_ = 0;
  double prev_t_ = -INFINITY, t0_ = 0; // time unit
  double c0_ = 0, f0_ = 0;             // count and force at t0 (units of their columns)
  double f_sum_ = 0;                   // sum of the force column since t0, for its sign
};

// Keeps the rows as read_avetime does until there are more than max_rows, then hands them and
// every further row to a BinnedSink.
class TwoPhaseSink : public AveTimeSink {
 public:
  TwoPhaseSink(const std::string &path, const SeriesOptions &opt, std::size_t vector_row,
               const BinningOptions &bin)
      : path_(path), opt_(opt), vector_row_(vector_row), bin_(bin),
        collector_(std::make_unique<AveTimeCollector>(
            path, bin.max_rows < static_cast<std::size_t>(-1) ? bin.max_rows + 1 : bin.max_rows)) {}

  void begin_block(AveTimeBlock block, std::size_t rows_hint) override {
    if (blocks_++ == 0) title_ = block.title;
    if (binned_) return binned_->begin_block(std::move(block), rows_hint);
    collector_->begin_block(std::move(block), rows_hint);
  }

  void row(const double *v, std::size_t n, std::size_t line) override {
    ++rows_;
    if (binned_) return binned_->row(v, n, line);
    collector_->row(v, n, line);
    if (collector_->rows() > bin_.max_rows) {
      binned_ = std::make_unique<BinnedSink>(path_, opt_, vector_row_, bin_.max_bins);
      for (const AveTimeBlock &b : collector_->file().blocks) {
        AveTimeBlock header;
        header.title = b.title;
        header.header_line = b.header_line;
        header.mode = b.mode;
        header.table.columns = b.table.columns;
        binned_->begin_block(std::move(header), 0);
        const std::size_t nc = b.table.columns.size();
        for (std::size_t r = 0; r < b.table.rows(); ++r)
          binned_->row(b.table.values.data() + r * nc, nc, b.table.lines[r]);
      }
      collector_.reset(); // the rows are in the bins now
    }
  }

  StreamedSeries finish() {
    StreamedSeries out;
    out.title = title_;
    out.rows = rows_;
    out.binned = binned_ != nullptr;
    if (binned_) {
      out.series = binned_->finish();
    } else {
      const AveTimeFile f = collector_->take();
      const Table t = merge_blocks(f);
      out.series =
          make_series(vector_row_ > 0 ? select_row(t, vector_row_, path_) : t, opt_, path_);
    }
    return out;
  }

 private:
  std::string path_;
  SeriesOptions opt_;
  std::size_t vector_row_;
  BinningOptions bin_;
  std::unique_ptr<AveTimeCollector> collector_;
  std::unique_ptr<BinnedSink> binned_;
  std::string title_;
  std::size_t blocks_ = 0, rows_ = 0;
};

} // namespace

StreamedSeries read_series(const std::string &path, const SeriesOptions &opt,
                           std::size_t vector_row, const BinningOptions &bin, Progress progress) {
  check_binning(bin);
  TwoPhaseSink sink(path, opt, vector_row, bin);
  scan_avetime(path, sink, std::move(progress));
  return sink.finish();
}

} // namespace csd
