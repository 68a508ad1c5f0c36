#include "csd/dump.h"

#include "csd/errors.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_set>

namespace csd {

namespace {

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

// The next line, or a ParseError saying what was expected there.
std::string_view expect_line(LineReader &in, const char *what) {
  std::string_view line;
  if (!in.next(line))
    throw ParseError(in.path(), in.line_number(),
                     std::string("the file ends where ") + what +
                         " was expected; the dump is truncated (interrupted run?): delete the "
                         "last frame or rerun.");
  in.require_terminated();
  return line;
}

double one_number(LineReader &in, const char *what) {
  std::vector<double> v;
  const auto line = expect_line(in, what);
  parse_numbers(line, v, in.path(), in.line_number());
  if (v.empty())
    throw ParseError(in.path(), in.line_number(),
                     std::string("expected ") + what + " here; the dump is corrupt.");
  return v[0];
}

// Whether a (type) value read from the dump is one of the listed integers.
bool listed(const std::vector<int> &list, double value) {
  return std::any_of(list.begin(), list.end(),
                     [&](int v) { return static_cast<double>(v) == value; });
}

// Whether v is an integer that a long holds (the dump's ids are; a corrupt file's may not be).
bool is_long(double v) {
  return v == std::floor(v) && std::fabs(v) < 9.2e18;
}

std::string obstacle_spec(const DumpSeriesOptions &opt, std::size_t nids) {
  std::string s;
  for (int t : opt.obstacle_types)
    s += (s.empty() ? "--obstacle-type " : " ") + std::to_string(t);
  if (nids > 0) s += (s.empty() ? "" : ", or ") + std::to_string(nids) + " ids of --obstacle-ids";
  return s;
}

// The distinct atom types of a frame, for a message.
std::string types_in(const DumpFrame &f, std::size_t ctype) {
  std::set<double> types;
  for (std::size_t a = 0; a < f.natoms && types.size() <= 20; ++a)
    types.insert(f.at(a, ctype));
  if (types.empty()) return "none (the frame has no atoms)";
  std::ostringstream o;
  const char *sep = "";
  for (double t : types) {
    o << sep << t;
    sep = ", ";
  }
  return o.str();
}

} // namespace

void read_dump(const std::string &path, const std::function<void(const DumpFrame &)> &on_frame,
               Progress progress) {
  LineReader in(path, std::move(progress));
  DumpFrame f;
  std::string_view line;
  std::vector<double> nums;
  std::size_t frames = 0;
  bool have = in.next(line);
  while (have) {
    in.require_terminated();
    if (line.find_first_not_of(" \t") == std::string_view::npos) {
      have = in.next(line);
      continue;
    }
    if (!starts_with(line, "ITEM: "))
      throw ParseError(path, in.line_number(),
                       "expected an 'ITEM:' line at the start of a frame; this is not a LAMMPS "
                       "text dump (binary dumps are not supported: use `dump custom` text), or "
                       "the previous frame has more atom lines than it announced.");
    f.line = in.line_number();
    f.time.reset();
    f.natoms = 0;
    f.columns.clear();
    bool have_step = false;
    // Header items up to ITEM: ATOMS, in the order LAMMPS writes them (TIME may come first).
    for (std::string item(line);; item = std::string(expect_line(in, "an ITEM line"))) {
      if (starts_with(item, "ITEM: TIMESTEP")) {
        f.timestep = one_number(in, "the timestep");
        have_step = true;
      } else if (starts_with(item, "ITEM: TIME")) {
        f.time = one_number(in, "the time");
      } else if (starts_with(item, "ITEM: NUMBER OF ATOMS")) {
        const double n = one_number(in, "the number of atoms");
        if (n < 0 || n != std::floor(n) || n > kMaxCount)
          throw ParseError(path, in.line_number(), "the number of atoms is not a count.");
        f.natoms = static_cast<std::size_t>(n);
      } else if (starts_with(item, "ITEM: BOX BOUNDS")) {
        for (auto &axis : f.box) {
          parse_numbers(expect_line(in, "a box bound line"), nums, path, in.line_number());
          if (nums.size() < 2)
            throw ParseError(path, in.line_number(), "a box bound line needs lo and hi.");
          axis[0] = nums[0];
          axis[1] = nums[1];
        }
      } else if (starts_with(item, "ITEM: ATOMS")) {
        std::vector<std::string_view> tok(64);
        std::string_view rest = std::string_view(item).substr(11);
        std::size_t n = split_blanks(rest, tok.data(), tok.size());
        if (n > tok.size()) {
          tok.resize(n);
          split_blanks(rest, tok.data(), tok.size());
        }
        for (std::size_t i = 0; i < n; ++i)
          f.columns.emplace_back(tok[i]);
        break;
      } else {
        throw ParseError(path, in.line_number(),
                         "unexpected line " + quote_text(item) +
                             " in a frame header; the dump is corrupt.");
      }
    }
    if (!have_step)
      throw ParseError(path, f.line, "the frame has no ITEM: TIMESTEP; the dump is corrupt.");
    const std::size_t nc = f.columns.size();
    if (nc == 0)
      throw ParseError(path, in.line_number(),
                       "'ITEM: ATOMS' names no columns; use dump custom "
                       "with the columns you need (id type x y fx fy).");
    // Grown line by line, not sized from the header's count: a corrupt count must end in an
    // error at the end of the file, not in an allocation of petabytes.
    f.values.clear();
    for (std::size_t a = 0; a < f.natoms; ++a) {
      parse_numbers(expect_line(in, "an atom line"), nums, path, in.line_number());
      if (nums.size() != nc)
        throw ParseError(path, in.line_number(),
                         "the atom line has " + std::to_string(nums.size()) + " numbers but the " +
                             "ATOMS header names " + std::to_string(nc) +
                             " columns; the dump is truncated or corrupt: delete this frame.");
      f.values.insert(f.values.end(), nums.begin(), nums.end());
    }
    on_frame(f);
    ++frames;
    have = in.next(line);
  }
  if (frames == 0) throw ParseError(path, 0, "the dump holds no frames.");
}

Table dump_series(const std::vector<std::string> &paths, const DumpSeriesOptions &opt,
                  Progress progress) {
  if (opt.obstacle_types.empty() && opt.obstacle_ids.empty())
    throw InputError("Name the obstacle's atoms with --obstacle-type or --obstacle-ids.");
  Table out;
  bool have_force = false;
  long initial_above = -1;
  const std::unordered_set<long> ids(opt.obstacle_ids.begin(), opt.obstacle_ids.end());
  for (const auto &path : paths) {
    read_dump(
        path,
        [&](const DumpFrame &f) {
          auto col = [&](const char *name) {
            return static_cast<std::size_t>(std::find(f.columns.begin(), f.columns.end(), name) -
                                            f.columns.begin());
          };
          const std::size_t cid = col("id"), ctype = col("type"), cy = col("y"), cfx = col("fx"),
                            cfy = col("fy");
          const std::size_t nc = f.columns.size();
          if (ctype == nc || cy == nc || (!ids.empty() && cid == nc))
            throw ParseError(path, f.line,
                             "the dump lacks a column it needs (type, y, and id when "
                             "--obstacle-ids is used); add them to the dump custom command.");
          if (out.columns.empty()) {
            have_force = cfx != nc && cfy != nc;
            out.columns = {"time", "count"};
            if (have_force) {
              out.columns.push_back("fx");
              out.columns.push_back("fy");
            }
          }
          if (have_force && (cfx == nc || cfy == nc))
            throw ParseError(path, f.line,
                             "this frame has no fx/fy columns but earlier ones "
                             "did; use one dump command for the whole series.");
          double time = 0;
          if (f.time) {
            time = *f.time;
          } else if (opt.dt) {
            time = f.timestep * *opt.dt;
          } else {
            throw ParseError(path, f.line,
                             "the dump has no ITEM: TIME; give the time step with --dt or use "
                             "dump_modify time yes.");
          }
          long above = 0;
          std::size_t obstacle_atoms = 0;
          double fx = 0, fy = 0;
          for (std::size_t a = 0; a < f.natoms; ++a) {
            const double type = f.at(a, ctype);
            const bool obstacle = listed(opt.obstacle_types, type) ||
                                  (!ids.empty() && is_long(f.at(a, cid)) &&
                                   ids.count(static_cast<long>(f.at(a, cid))) > 0);
            if (obstacle) {
              ++obstacle_atoms;
              if (have_force) {
                fx += f.at(a, cfx);
                fy += f.at(a, cfy);
              }
              continue;
            }
            const bool grain = opt.grain_types.empty() || listed(opt.grain_types, type);
            if (grain && f.at(a, cy) >= opt.exit_y) ++above;
          }
          // Without its atoms the obstacle's force would be a flat 0 and dF/dt = 0 +- 0.
          if (obstacle_atoms == 0)
            throw ParseError(path, f.line,
                             "the frame holds no atom of the obstacle (" +
                                 obstacle_spec(opt, ids.size()) + "); the dump's atom types are " +
                                 types_in(f, ctype) + ": check --obstacle-type / --obstacle-ids.");
          if (initial_above < 0) initial_above = above;
          out.values.push_back(time);
          out.values.push_back(static_cast<double>(initial_above - above));
          if (have_force) {
            out.values.push_back(fx);
            out.values.push_back(fy);
          }
          out.lines.push_back(f.line);
        },
        progress);
  }
  return out;
}

} // namespace csd
