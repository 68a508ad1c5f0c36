// Writes a long fix ave/time series modelled on a real one: the same title, columns and time
// span, with ROWS rows at a finer time spacing. Each column is interpolated linearly between the
// real rows; the load and the other obstacle force columns get Gaussian noise with the standard
// deviation of the real column's row-to-row scatter (rms of successive differences / sqrt(2),
// force unit), the cumulative count is floored to whole grains (so it never decreases), the
// discharged mass is count x mass per grain, and TimeStep is the row number (the title's dt and
// tout are rewritten to match: one step per output).
//
// Usage: csd_gen_series REAL_SERIES OUT ROWS [SEED]
#include "csd/avetime.h"
#include "csd/columns.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Replaces the value of "key=value" in a title (or leaves the title as it is without the key).
std::string set_field(std::string title, const std::string &key, const std::string &value) {
  const auto at = title.find(" " + key + "=");
  if (at == std::string::npos) return title;
  const auto b = at + key.size() + 2;
  const auto e = title.find(' ', b);
  return title.replace(b, e == std::string::npos ? std::string::npos : e - b, value);
}

} // namespace

int main(int argc, char **argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s REAL_SERIES OUT ROWS [SEED]\n", argv[0]);
    return 2;
  }
  try {
    const csd::AveTimeFile in = csd::read_avetime(argv[1]);
    const csd::Table t = csd::merge_blocks(in);
    const std::size_t rows = std::strtoull(argv[3], nullptr, 10);
    const unsigned long seed = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 1;
    const std::size_t nc = t.columns.size(), nr = t.rows();
    const std::size_t ct = t.find(csd::series_column("time"), argv[1]);
    const std::size_t cc = t.find(csd::series_column("count"), argv[1]);
    const std::size_t cm = t.find_name(csd::series_column("mass"));
    if (nr < 2 || rows < 2) throw std::invalid_argument("Need at least 2 rows in and out.");
    // per-row noise of every obstacle column but the contact count (force unit; 0 for the others)
    std::vector<double> sigma(nc, 0.0);
    std::vector<bool> integer(nc, false);
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string &name = t.columns[c];
      integer[c] = name == csd::series_column("contacts");
      bool obstacle = false; // a column with a stand-in without obstacle
      for (const auto &col : csd::series_schema().columns)
        obstacle = obstacle || (col.column == name && !col.none.empty());
      if (!obstacle || integer[c]) continue;
      double s2 = 0;
      for (std::size_t r = 1; r < nr; ++r)
        s2 += std::pow(t.at(r, c) - t.at(r - 1, c), 2);
      sigma[c] = std::sqrt(s2 / static_cast<double>(nr - 1) / 2);
    }
    const double t_first = t.at(0, ct), t_last = t.at(nr - 1, ct);
    const double dt = (t_last - t_first) / static_cast<double>(rows - 1); // time unit
    const double mass_per_grain =
        cm < nc && t.at(nr - 1, cc) > 0 ? t.at(nr - 1, cm) / t.at(nr - 1, cc) : 0.0;
    std::FILE *out = std::fopen(argv[2], "w");
    if (!out) throw std::runtime_error(std::string("Cannot write ") + argv[2] + ".");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", dt);
    std::string title = set_field(set_field(in.blocks.front().title, "dt", buf), "tout", buf);
    std::fprintf(out, "# %s\n#", title.c_str());
    for (const auto &c : t.columns)
      std::fprintf(out, " %s", c.c_str());
    std::fputc('\n', out);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0, 1);
    std::vector<double> v(nc);
    std::size_t r = 0; // the real row at or before the current time
    for (std::size_t j = 0; j < rows; ++j) {
      const double time = j + 1 == rows ? t_last : t_first + dt * static_cast<double>(j);
      while (r + 2 < nr && t.at(r + 1, ct) <= time)
        ++r;
      const double x = (time - t.at(r, ct)) / (t.at(r + 1, ct) - t.at(r, ct));
      for (std::size_t c = 0; c < nc; ++c)
        v[c] = t.at(r, c) + x * (t.at(r + 1, c) - t.at(r, c)) + sigma[c] * gauss(rng);
      v[0] = static_cast<double>(j);
      v[ct] = time;
      v[cc] = std::floor(v[cc]);
      if (cm < nc) v[cm] = v[cc] * mass_per_grain;
      for (std::size_t c = 0; c < nc; ++c) {
        if (integer[c]) v[c] = std::round(v[c]);
        std::fprintf(out, c == 0 ? "%.12g" : " %.12g", v[c]);
      }
      std::fputc('\n', out);
    }
    if (std::fclose(out) != 0)
      throw std::runtime_error(std::string("Writing ") + argv[2] + " failed.");
  } catch (const std::exception &e) {
    std::fprintf(stderr, "csd_gen_series: %s\n", e.what());
    return 1;
  }
  return 0;
}
