// Avalanche files and the statistics of their sizes.
#include "csd/avalanche.h"

#include "csd/errors.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace csd {

namespace {

// The value of "key=" in a header line, or "" if absent.
std::string field(const std::string &line, const std::string &key) {
  const auto p = line.find(" " + key + "=");
  if (p == std::string::npos) return "";
  const auto b = p + key.size() + 2;
  return line.substr(b, line.find(' ', b) - b);
}

double number(const std::string &path, std::size_t lineno, const std::string &key,
              const std::string &text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception &) {
  }
  throw ParseError(path, lineno, "the header's " + key + "='" + text + "' is not a number.");
}

} // namespace

/* ---------------------------------------------------------------------- */

AvalancheFile read_avalanches(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open the avalanches file.");
  AvalancheFile f;
  f.path = path;
  std::string line;
  std::size_t lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    lineno++;
    if (line.find('\0') != std::string::npos)
      throw ParseError(path, lineno, "the line holds a NUL byte; the file is not text.");
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.find("SiloCSD avalanches") == std::string::npos) continue;
      header = true;
      f.shape = field(line, "shape");
      if (f.shape.empty())
        throw ParseError(path, lineno, "the header names no shape= (written by in.silo).");
      for (const char *key : {"W", "L", "seed"}) {
        const std::string v = field(line, key);
        if (v.empty())
          throw ParseError(path, lineno, std::string("the header has no ") + key + "=.");
        const double x = number(path, lineno, key, v);
        if (*key == 'W') f.W = x;
        if (*key == 'L') f.L = x;
        if (*key == 's') {
          // a seed is a whole number LAMMPS accepts (a positive int): no conversion beyond it
          if (!(x >= 0 && x <= 2147483647.0 && x == std::floor(x)))
            throw ParseError(path, lineno, "the header's seed=" + v + " is not a seed of LAMMPS.");
          f.seed = static_cast<long>(x);
        }
      }
      continue;
    }
    if (!header)
      throw ParseError(path, lineno,
                       "data before the '# SiloCSD avalanches' header; is this an avalanches file "
                       "of in.silo -var protocol avalanche?");
    if (!f.avalanches.empty() && f.avalanches.back().cut)
      throw ParseError(path, lineno,
                       "a line after the cut avalanche " +
                           std::to_string(f.avalanches.back().index) +
                           ": a cut avalanche (the run's end) is the file's last.");
    std::istringstream ls(line);
    Avalanche a;
    std::string end, extra;
    if (!(ls >> a.index >> a.t_start >> a.t_end >> a.size >> a.pile_height) ||
        (ls >> end && end != "clog" && end != "cut") || (ls >> extra))
      throw ParseError(path, lineno,
                       "expected five or six columns (index t_start t_end size pile_height "
                       "[clog|cut]), got '" +
                           line + "'.");
    a.cut = end == "cut";
    const long expected = f.avalanches.empty() ? a.index : f.avalanches.back().index + 1;
    if (a.index != expected || a.index < 0)
      throw ParseError(path, lineno,
                       "avalanche index " + std::to_string(a.index) + " out of order (expected " +
                           std::to_string(expected) + "); a resumed run cuts repeated lines.");
    if (a.size < 0) throw ParseError(path, lineno, "a negative avalanche size.");
    if (!std::isfinite(a.t_start) || !std::isfinite(a.t_end) || a.t_end < a.t_start)
      throw ParseError(path, lineno, "t_end must be a finite time not before t_start.");
    f.avalanches.push_back(a);
  }
  if (!header)
    throw ParseError(path, 0, "no '# SiloCSD avalanches' header: not an avalanches file.");
  return f;
}

/* ---------------------------------------------------------------------- */

std::vector<long> avalanche_sizes(const AvalancheFile &f, bool keep_first) {
  std::vector<long> s;
  for (const auto &a : f.avalanches)
    if ((keep_first || a.index > 0) && !a.cut) s.push_back(a.size);
  return s;
}

/* ---------------------------------------------------------------------- */

ClogRate clog_rate(std::size_t clogs, std::size_t cut, double grains) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  ClogRate r;
  r.clogs = clogs;
  r.cut = cut;
  r.grains = grains;
  if (clogs == 0) {
    r.J = r.J_err = r.mean = r.mean_err = nan;
    r.J_upper = grains > 0 ? -std::expm1(std::log(0.05) / grains) : 1.0;
    r.mean_lower = (1.0 - r.J_upper) / r.J_upper;
    return r;
  }
  const double n = static_cast<double>(clogs);
  r.J = n / (n + grains);
  r.J_err = r.J * std::sqrt((1.0 - r.J) / n);
  r.mean = grains / n;
  r.mean_err = r.J_err / (r.J * r.J); // <s> = (1 - J) / J
  r.J_upper = r.mean_lower = nan;
  return r;
}

ClogRate clog_rate(const std::vector<AvalancheFile> &files, bool keep_first) {
  std::size_t clogs = 0, cut = 0;
  double grains = 0;
  for (const auto &f : files)
    for (const auto &a : f.avalanches) {
      if (!keep_first && a.index == 0) continue;
      if (a.cut) ++cut;
      if (!a.cut && a.size > 0) ++clogs; // size 0: the kick left the arch standing, no new clog
      grains += static_cast<double>(a.size);
    }
  return clog_rate(clogs, cut, grains);
}

/* ---------------------------------------------------------------------- */

AvalancheStats avalanche_stats(const std::vector<long> &sizes, long smin) {
  if (sizes.size() < 2)
    throw AnalysisError("avalanche statistics need at least two avalanches, got " +
                        std::to_string(sizes.size()) + ".");
  AvalancheStats st;
  const double n = static_cast<double>(sizes.size());
  st.n = sizes.size();
  double sum = 0;
  for (long s : sizes) {
    sum += static_cast<double>(s);
    st.n_zero += s == 0;
  }
  st.mean = sum / n;
  double ss = 0, lag = 0;
  for (std::size_t i = 0; i < sizes.size(); i++) {
    const double d = static_cast<double>(sizes[i]) - st.mean;
    ss += d * d;
    if (i > 0) lag += d * (static_cast<double>(sizes[i - 1]) - st.mean);
  }
  st.sd = std::sqrt(ss / (n - 1));
  st.mean_err = st.sd / std::sqrt(n);
  st.rho1 = ss > 0 ? lag / ss : 0.0;
  st.J = 1.0 / (st.mean + 1.0);
  st.J_err = st.mean_err / ((st.mean + 1.0) * (st.mean + 1.0));

  std::vector<long> sorted = sizes;
  std::sort(sorted.begin(), sorted.end());
  st.smin = smin >= 0 ? smin : sorted[sorted.size() / 2];
  std::vector<long> tail;
  for (long s : sorted)
    if (s >= st.smin) tail.push_back(s);
  st.n_tail = tail.size();
  if (!tail.empty()) {
    double excess = 0;
    for (long s : tail)
      excess += static_cast<double>(s - st.smin);
    const double nt = static_cast<double>(tail.size());
    st.J_tail = 1.0 / (excess / nt + 1.0);
    // Fisher information of the geometric law: n / (J^2 (1 - J))
    st.J_tail_err = st.J_tail * std::sqrt((1.0 - st.J_tail) / nt);
    // the empirical CDF jumps at each distinct size: compare both sides of every jump
    for (std::size_t i = 0; i < tail.size();) {
      std::size_t j = i;
      while (j < tail.size() && tail[j] == tail[i])
        j++;
      const double k = static_cast<double>(tail[i] - st.smin);
      const double fitted_upto = 1.0 - std::pow(1.0 - st.J_tail, k + 1.0);
      const double fitted_below = 1.0 - std::pow(1.0 - st.J_tail, k);
      st.ks = std::max({st.ks, std::abs(static_cast<double>(j) / nt - fitted_upto),
                        std::abs(static_cast<double>(i) / nt - fitted_below)});
      i = j;
    }
  }
  for (std::size_t i = 0; i < sorted.size(); i++)
    if (i == 0 || sorted[i] != sorted[i - 1])
      st.survival.emplace_back(sorted[i], static_cast<double>(sorted.size() - i) / n);
  return st;
}

/* ---------------------------------------------------------------------- */

std::vector<AvalancheScene> avalanche_scenes(const std::vector<AvalancheFile> &files,
                                             bool keep_first, long smin) {
  std::vector<AvalancheScene> scenes;
  std::vector<std::vector<long>> sizes;
  std::vector<std::vector<AvalancheFile>> pooled;
  for (const auto &f : files) {
    std::size_t k = 0;
    while (k < scenes.size() &&
           !(scenes[k].shape == f.shape && scenes[k].W == f.W && scenes[k].L == f.L))
      k++;
    if (k == scenes.size()) {
      AvalancheScene sc;
      sc.shape = f.shape;
      sc.W = f.W;
      sc.L = f.L;
      scenes.push_back(sc);
      sizes.emplace_back();
      pooled.emplace_back();
    }
    scenes[k].files++;
    pooled[k].push_back(f);
    for (long s : avalanche_sizes(f, keep_first))
      sizes[k].push_back(s);
  }
  for (std::size_t k = 0; k < scenes.size(); k++) {
    scenes[k].has_stats = sizes[k].size() >= 2;
    if (scenes[k].has_stats) scenes[k].stats = avalanche_stats(sizes[k], smin);
    scenes[k].stats.n = sizes[k].size();
    scenes[k].rate = clog_rate(pooled[k], keep_first);
  }
  return scenes;
}

} // namespace csd
