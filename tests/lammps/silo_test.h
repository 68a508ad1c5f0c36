// Helpers for the LAMMPS-level tests: an in-process LAMMPS with the SiloCSD styles, and child
// processes for runs that LAMMPS ends itself (errors, mpirun, plugin load).
#ifndef SILO_TEST_H
#define SILO_TEST_H

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace silotest {

constexpr double PI = 3.14159265358979323846;
constexpr double GRAIN_MASS = PI / 6.0; // unit-diameter, unit-density sphere (mass)

// A LAMMPS instance on MPI_COMM_WORLD, silent, with the SiloCSD styles registered.
class Lammps {
 public:
  Lammps();
  ~Lammps();
  Lammps(const Lammps &) = delete;
  Lammps &operator=(const Lammps &) = delete;
  void cmd(const std::string &lines);               // one or more input lines
  double fix_vector(const std::string &fix, int i); // 0-based element of a global vector
  double variable(const std::string &name);         // an equal-style variable
  // per-atom vector of a fix, indexed by atom tag (NaN for tags not present)
  std::vector<double> fix_peratom_by_tag(const std::string &fix);
  LAMMPS_NS::LAMMPS *lmp;
};

// The Hertz pair styles the scene tests run with: LAMMPS's own and the plugin's 2d kernel.
constexpr const char *STOCK_PAIR = "gran/hertz/history";
constexpr const char *PAIR_2D = "gran/hertz/history/2d";
constexpr const char *PAIR_STYLES[] = {STOCK_PAIR, PAIR_2D};

// The common start of a 2d silo: box, sphere atoms, soft Hertz grains, neighbour settings.
std::string silo_header(double xhi = 34.0, double ylo = -20.0, double yhi = 40.0,
                        const std::string &pair = STOCK_PAIR);
// The pair style and neighbour settings of silo_header(), which a restart does not keep.
std::string silo_pair(const std::string &pair = STOCK_PAIR);
// A test name part for a pair style ("gran_hertz_history_2d").
std::string style_name(const std::string &pair);
// The moving grains' gravity, integrator and Hertz side walls that go with a pair style, as
// inputs/in.silo runs them: the plugin's 2d styles with the 2d pair, LAMMPS's own with the stock
// pair.
std::string gravity_style(const std::string &pair);
std::string nve_style(const std::string &pair);
std::string wall_style(const std::string &pair);
// The moving grains' fixes of a 34 d silo (group flow) with those styles: integrator, gravity,
// side walls, enforce2d.
std::string silo_motion(const std::string &pair);
// A test suite run once per pair style of PAIR_STYLES (GetParam() is the style); instantiate
// with SILO_FOR_EACH_PAIR(Suite).
class PairStyleTest : public ::testing::TestWithParam<const char *> {};
#define SILO_FOR_EACH_PAIR(suite)                                                                  \
  INSTANTIATE_TEST_SUITE_P(Pair, suite, ::testing::ValuesIn(silotest::PAIR_STYLES),                \
                           [](const ::testing::TestParamInfo<const char *> &p) {                   \
                             return silotest::style_name(p.param);                                 \
                           })

struct Result {
  int status;
  std::string output;
};
// Run a shell command, stdout and stderr together.
Result run(const std::string &command);
// Write text to a new file in a fresh temporary directory; return its path.
std::string write_temp(const std::string &name, const std::string &text);
// Run lmp_silo on an input script given as text.
Result run_lmp_silo(const std::string &script, int nprocs = 0);
// mpirun with the options a root user in a container needs.
std::string mpirun(int nprocs);

} // namespace silotest

#endif
