#include "csd/avetime.h"

#include "csd/errors.h"

#include <algorithm>
#include <cmath>

namespace csd {

namespace detail {

void columns_differ(const std::string &path, std::size_t header_line, std::size_t first_line) {
  throw ParseError(path, header_line,
                   "this block's columns differ from those of the first block (line " +
                       std::to_string(first_line) +
                       "); keep one kind of output per file or split the file.");
}

void no_row_column(const std::string &path) {
  throw ParseError(path, 0,
                   "--row applies to vector-mode files only; this file has no 'Row' "
                   "column: drop --row.");
}

void no_such_row(const std::string &path, std::size_t row) {
  throw ParseError(path, 0,
                   "no vector row number " + std::to_string(row) +
                       " in the file; choose an existing --row.");
}

} // namespace detail

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> tokens(std::string_view s) {
  std::vector<std::string_view> v(256);
  std::size_t n = split_blanks(s, v.data(), v.size());
  if (n > v.size()) {
    v.resize(n);
    n = split_blanks(s, v.data(), v.size());
  }
  return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)};
}

struct Comment {
  std::string text;
  std::size_t line;
};

// Turns the comment lines seen before a block's first data line into its header.
AveTimeBlock start_block(const std::vector<Comment> &comments, const std::string &path,
                         std::size_t data_line) {
  AveTimeBlock b;
  if (comments.empty())
    throw ParseError(path, data_line,
                     "data before any '# TimeStep ...' header line; this is not a fix ave/time "
                     "file, or its header was cut off: restore the header lines.");
  for (const auto &c : comments)
    if (c.text.rfind("Time-averaged data", 0) == 0) b.title = c.text;
  // Vector mode has "TimeStep Number-of-rows" followed by the row header.
  for (std::size_t i = 0; i + 1 < comments.size(); ++i) {
    const auto t = tokens(comments[i].text);
    if (t.size() == 2 && t[1] == "Number-of-rows") {
      b.mode = AveTimeMode::Vector;
      b.header_line = comments[i + 1].line;
      b.table.columns.push_back(t[0]);
      for (auto &name : tokens(comments[i + 1].text))
        b.table.columns.push_back(name);
      return b;
    }
  }
  b.header_line = comments.back().line;
  b.table.columns = tokens(comments.back().text);
  if (b.table.columns.empty())
    throw ParseError(path, b.header_line, "the header line names no columns; restore it.");
  return b;
}

[[noreturn]] void wrong_count(const std::string &path, std::size_t line, std::size_t got,
                              std::size_t want, std::size_t header_line) {
  throw ParseError(path, line,
                   "the line has " + std::to_string(got) + " numbers but the header at line " +
                       std::to_string(header_line) + " names " + std::to_string(want) +
                       " columns; the line is truncated (an interrupted run?) or corrupt: delete "
                       "it and the lines after it, or rerun.");
}

} // namespace

void scan_avetime(const std::string &path, AveTimeSink &sink, Progress progress) {
  LineReader in(path, std::move(progress));
  std::string_view line;
  std::vector<Comment> comments;
  std::vector<double> nums, row;
  bool in_block = false, any_block = false;
  AveTimeMode mode = AveTimeMode::Scalar;
  std::size_t nc = 0, header_line = 0;
  std::size_t rows_left = 0; // vector mode: rows still expected for the current step
  double step = 0;
  while (in.next(line)) {
    in.require_terminated();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;
    if (line[first] == '#') {
      if (rows_left > 0)
        throw ParseError(path, in.line_number(),
                         "a header line where " + std::to_string(rows_left) +
                             " more vector rows were expected; the previous block is "
                             "truncated: delete its last step or rerun.");
      if (in_block) { // a header after data: a new block begins
        in_block = false;
        comments.clear();
      }
      comments.push_back({trim(line.substr(first + 1)), in.line_number()});
      continue;
    }
    if (!in_block) {
      AveTimeBlock b = start_block(comments, path, in.line_number());
      mode = b.mode;
      nc = b.table.columns.size();
      header_line = b.header_line;
      // Rows ~ file size / this line's length (+10 %), for the first block only.
      const std::size_t hint =
          !any_block && in.plain_size() > 0
              ? static_cast<std::size_t>(1.1 * static_cast<double>(in.plain_size()) /
                                         static_cast<double>(line.size() + 1))
              : 0;
      sink.begin_block(std::move(b), hint);
      in_block = any_block = true;
      comments.clear();
    }
    parse_numbers(line, nums, path, in.line_number());
    if (mode == AveTimeMode::Scalar) {
      if (nums.size() != nc) wrong_count(path, in.line_number(), nums.size(), nc, header_line);
      sink.row(nums.data(), nums.size(), in.line_number());
    } else if (rows_left == 0) {
      if (nums.size() != 2 || nums[1] < 1 || nums[1] > kMaxCount || nums[1] != std::floor(nums[1]))
        throw ParseError(path, in.line_number(),
                         "expected a vector-mode step line 'TimeStep Number-of-rows' (two "
                         "numbers, the second a positive integer); the file is corrupt here.");
      step = nums[0];
      rows_left = static_cast<std::size_t>(nums[1]);
    } else {
      if (nums.size() != nc - 1)
        wrong_count(path, in.line_number(), nums.size(), nc - 1, header_line);
      row.assign(1, step);
      row.insert(row.end(), nums.begin(), nums.end());
      sink.row(row.data(), row.size(), in.line_number());
      --rows_left;
    }
  }
  if (rows_left > 0)
    throw ParseError(path, in.line_number(),
                     "the file ends " + std::to_string(rows_left) +
                         " rows short of the last vector-mode step; the run was interrupted: "
                         "delete that step or rerun.");
  if (!any_block)
    throw ParseError(path, 0,
                     "no data lines; the run wrote nothing yet or this is not a fix "
                     "ave/time file.");
}

void AveTimeCollector::begin_block(AveTimeBlock block, std::size_t rows_hint) {
  file_.blocks.push_back(std::move(block));
  Table &t = file_.blocks.back().table;
  const std::size_t rows = std::min(rows_hint, max_reserve_);
  if (rows == 0) return;
  // One allocation for the whole table, backed by huge pages (see advise_huge_pages).
  t.values.reserve(rows * t.columns.size());
  t.lines.reserve(rows);
  advise_huge_pages(t.values.data(), rows * t.columns.size() * sizeof(double));
  advise_huge_pages(t.lines.data(), rows * sizeof(std::size_t));
}

void AveTimeCollector::row(const double *values, std::size_t n, std::size_t line) {
  Table &t = file_.blocks.back().table;
  t.values.insert(t.values.end(), values, values + n);
  t.lines.push_back(line);
  ++rows_;
}

AveTimeFile read_avetime(const std::string &path, Progress progress) {
  AveTimeCollector c(path);
  scan_avetime(path, c, std::move(progress));
  return c.take();
}

Table merge_blocks(const AveTimeFile &file) {
  Table out = file.blocks.front().table;
  for (std::size_t b = 1; b < file.blocks.size(); ++b) {
    const Table &t = file.blocks[b].table;
    if (t.columns != out.columns)
      detail::columns_differ(file.path, file.blocks[b].header_line,
                             file.blocks.front().header_line);
    // A redefined fix writes the step the previous run ended with once more: drop the repeat.
    std::size_t skip = 0;
    const std::size_t nc = out.columns.size();
    const double last_step = out.at(out.rows() - 1, 0);
    while (skip < t.rows() && t.at(skip, 0) == last_step) {
      check_repeat(out, out.rows() - 1, t, skip, file.path);
      ++skip;
    }
    out.values.insert(out.values.end(), t.values.begin() + static_cast<std::ptrdiff_t>(skip * nc),
                      t.values.end());
    out.lines.insert(out.lines.end(), t.lines.begin() + static_cast<std::ptrdiff_t>(skip),
                     t.lines.end());
  }
  return out;
}

Table select_row(const Table &t, std::size_t row, const std::string &path) {
  const std::size_t rc = t.find_name("Row");
  if (rc == t.columns.size()) detail::no_row_column(path);
  Table out;
  out.columns = t.columns;
  const std::size_t nc = t.columns.size();
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.at(r, rc) == static_cast<double>(row)) {
      out.values.insert(out.values.end(), t.values.begin() + static_cast<std::ptrdiff_t>(r * nc),
                        t.values.begin() + static_cast<std::ptrdiff_t>((r + 1) * nc));
      out.lines.push_back(t.lines[r]);
    }
  if (out.rows() == 0) detail::no_such_row(path, row);
  return out;
}

} // namespace csd
