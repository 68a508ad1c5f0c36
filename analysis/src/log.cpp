#include "csd/log.h"

#include "csd/errors.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace csd {

namespace {
bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string_view> v(128);
  const std::size_t n = split_blanks(s, v.data(), v.size());
  return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size()))};
}

bool is_number_line(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return false;
  const char c = s[b];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}
} // namespace

LogFile read_log(const std::string &path) {
  LogFile log;
  log.path = path;
  LineReader in(path);
  std::string_view line;
  std::vector<double> nums;
  LogRun cur;
  std::size_t resets = 0;
  enum { Idle, HeaderNext, Thermo, Timing } state = Idle;
  while (in.next(line)) {
    if (starts_with(line, "reset_timestep")) ++resets;
    if (starts_with(line, "Per MPI rank memory allocation")) {
      cur = LogRun{};
      cur.resets = resets;
      state = HeaderNext;
      continue;
    }
    if (starts_with(line, "Loop time of")) {
      // Loop time of 0.000899991 on 1 procs for 20 steps with 108 atoms
      double secs = 0;
      int procs = 0;
      long steps = 0, atoms = 0;
      if (std::sscanf(std::string(line).c_str(),
                      "Loop time of %lf on %d procs for %ld steps with %ld", &secs, &procs, &steps,
                      &atoms) != 4)
        throw ParseError(path, in.line_number(), "the 'Loop time' line is malformed.");
      // sscanf accepts "inf", "nan" and values that overflow: none is a time LAMMPS prints
      if (!std::isfinite(secs) || secs < 0 || procs < 1 || steps < 0 || atoms < 0)
        throw ParseError(path, in.line_number(),
                         "the 'Loop time' line has a time that is not a finite non-negative "
                         "number of seconds, or a negative count; the log is corrupt.");
      cur.loop_seconds = secs;
      cur.procs = procs;
      cur.steps = steps;
      cur.atoms = atoms;
      log.runs.push_back(cur);
      state = Idle;
      continue;
    }
    if (starts_with(line, "Section |")) {
      state = Timing;
      continue;
    }
    if (starts_with(line, "Total wall time:")) {
      int h = 0, m = 0, s = 0;
      if (std::sscanf(std::string(line).c_str(), "Total wall time: %d:%d:%d", &h, &m, &s) == 3)
        log.total_wall_seconds = 3600.0 * h + 60.0 * m + s;
      continue;
    }
    switch (state) {
    case HeaderNext:
      cur.thermo.columns = words(line);
      cur.line = in.line_number();
      state = Thermo;
      break;
    case Thermo:
      // Warnings may interleave with thermo rows; anything that is not a row is skipped.
      if (is_number_line(line)) {
        parse_numbers(line, nums, path, in.line_number());
        if (nums.size() != cur.thermo.columns.size())
          throw ParseError(path, in.line_number(),
                           "the thermo row has " + std::to_string(nums.size()) +
                               " numbers but the header at line " + std::to_string(cur.line) +
                               " names " + std::to_string(cur.thermo.columns.size()) +
                               "; the log is truncated or corrupt.");
        cur.thermo.values.insert(cur.thermo.values.end(), nums.begin(), nums.end());
        cur.thermo.lines.push_back(in.line_number());
      }
      break;
    case Timing: {
      if (starts_with(line, "---")) break;
      if (line.find('|') == std::string_view::npos) {
        state = Idle;
        if (!log.runs.empty()) log.runs.back().timing = cur.timing;
        cur.timing.clear();
        break;
      }
      // Pair    | 0.00054211 | 0.00054211 | 0.00054211 |   0.0 | 60.24  (Other: blanks for min/max)
      TimingRow row;
      std::string s(line);
      std::vector<std::string> cells;
      std::size_t p = 0;
      while (true) {
        const auto q = s.find('|', p);
        cells.push_back(s.substr(p, q == std::string::npos ? std::string::npos : q - p));
        if (q == std::string::npos) break;
        p = q + 1;
      }
      if (cells.size() != 6) break;
      const auto w = words(cells[0]);
      row.section = w.empty() ? "" : w[0];
      auto num = [&](const std::string &c) {
        const auto ws = words(c);
        return ws.empty() ? 0.0 : parse_number(ws[0], path, in.line_number(), 0);
      };
      row.min = num(cells[1]);
      row.avg = num(cells[2]);
      row.max = num(cells[3]);
      row.percent = num(cells[5]);
      cur.timing.push_back(row);
      break;
    }
    case Idle:
      break;
    }
  }
  if (state == Timing && !log.runs.empty()) log.runs.back().timing = cur.timing;
  if (log.runs.empty())
    throw ParseError(path, 0,
                     "the log has no finished run (no 'Loop time' line); is it a "
                     "log.lammps of a run that completed?");
  return log;
}

} // namespace csd
