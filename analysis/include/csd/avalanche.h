// Avalanches of a silo that clogs and is unclogged again (inputs/in.silo -var protocol
// avalanche): the sizes read from <out>.avalanches.txt, their distribution and the clogging
// probability per grain. Sizes are counts of grains (dimensionless), times in sqrt(d/g).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace csd {

// One avalanche: from an unclog (or the opening, index 0) to the clog that ended it, or to the
// end of the run while it still flowed (cut: the file's last line, end column "cut").
struct Avalanche {
  long index = 0;
  double t_start = 0, t_end = 0; // time of the unclog and of the last grain out (or of the run's
                                 // end, if cut), sqrt(d/g)
  long size = 0;                 // grains out, dimensionless
  double pile_height = 0;        // free surface above the exit plane at the clog, d
  bool cut = false;              // the run stopped before it clogged: its size is a lower bound
};

// The avalanches of one scene and the scene its header names (shape=, W=, L=, seed=).
struct AvalancheFile {
  std::string path;
  std::string shape = "none";
  double W = 0, L = 0; // exit width and obstacle height, d
  long seed = 0;
  std::vector<Avalanche> avalanches;
};

// Reads an avalanches file (five columns, or six with the end: clog or cut); throws ParseError
// (file and line) for a malformed line, an index out of order, a negative size, a line after a
// cut avalanche, and for a file without the SiloCSD header.
AvalancheFile read_avalanches(const std::string &path);

// Statistics of avalanche sizes s. If each grain leaving closes the exit with probability J,
// independently, s is geometric: P(s) = J (1-J)^s, <s> = (1-J)/J, and J = 1/(<s>+1) is its
// maximum-likelihood estimate.
struct AvalancheStats {
  std::size_t n = 0;                 // avalanches used
  std::size_t n_zero = 0;            // of them of size 0: no grain left after the unclog
  double mean = 0, mean_err = 0;     // <s> and its error sd/sqrt(n), grains
  double sd = 0;                     // sample standard deviation of s, grains
  double rho1 = 0;                   // lag-1 autocorrelation of consecutive sizes (diagnostic)
  double J = 0, J_err = 0;           // clogging probability per grain, 1/(<s>+1), delta method
  long smin = 0;                     // the tail: sizes >= smin
  std::size_t n_tail = 0;            // avalanches in the tail
  double J_tail = 0, J_tail_err = 0; // geometric fit of the tail, P(s) ~ (1-J_tail)^(s-smin)
  double ks = 0;                     // largest |empirical - fitted| CDF distance in the tail
  std::vector<std::pair<long, double>> survival; // (s, fraction of avalanches of size >= s)
};

// Statistics of the sizes; smin < 0 takes the median as the tail's start. Throws
// AnalysisError for fewer than two sizes.
AvalancheStats avalanche_stats(const std::vector<long> &sizes, long smin = -1);

// The sizes of a file's avalanches that ended in a clog, without avalanche 0 (it starts from the
// filled silo, not from an unclog) unless keep_first.
std::vector<long> avalanche_sizes(const AvalancheFile &f, bool keep_first = false);

// The clogging rate over every grain that passed, the avalanches cut by the run's end included
// (a run with a budget of time at a wide exit may see few clogs or none). If each grain leaving
// closes the exit with probability J, `clogs` clogs in `grains` grains give the censored
// maximum-likelihood J = clogs / (clogs + grains), with the error J sqrt((1 - J) / clogs) (the
// Fisher information of the geometric law), and <s> = grains / clogs with its error. Without a
// clog, J_upper = 1 - 0.05^(1/grains) is the 95 % upper bound on J (no clog in `grains` trials)
// and mean_lower the matching lower bound on <s>; J, J_err, mean and mean_err are then NaN.
struct ClogRate {
  std::size_t clogs = 0, cut = 0; // avalanches ended by a clog, and cut by the run's end
  double grains = 0;              // grains passed in all of them
  double J = 0, J_err = 0;        // clogging probability per grain
  double J_upper = 0;             // 95 % upper bound on J without a clog, else NaN
  double mean = 0, mean_err = 0;  // <s>, grains
  double mean_lower = 0;          // 95 % lower bound on <s> without a clog, else NaN
};
ClogRate clog_rate(std::size_t clogs, std::size_t cut, double grains);

// The clogging rate of files pooled (one scene's seeds), avalanche 0 left out unless keep_first
// as in avalanche_sizes. An avalanche of size 0 is no clog of its own: the unclog's kick left the
// arch standing (at J ~ 1e-3 per grain the geometric law gives size 0 once in a thousand), so
// the clogs counted are those that ended a flow.
ClogRate clog_rate(const std::vector<AvalancheFile> &files, bool keep_first = false);

// The avalanches of every seed of one scene (shape, W, L), pooled.
struct AvalancheScene {
  std::string shape;
  double W = 0, L = 0; // d
  std::size_t files = 0;
  AvalancheStats stats;   // of the clogged avalanches; only if has_stats (n always)
  bool has_stats = false; // at least two avalanches ended in a clog
  ClogRate rate;          // over every grain that passed, cut avalanches included
};

// Pools the files by scene (in the order each scene first appears); smin and keep_first as in
// avalanche_stats and avalanche_sizes. A scene with fewer than two clogged avalanches has only
// its rate.
std::vector<AvalancheScene> avalanche_scenes(const std::vector<AvalancheFile> &files,
                                             bool keep_first = false, long smin = -1);

} // namespace csd
