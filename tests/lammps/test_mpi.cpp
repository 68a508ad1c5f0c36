// One flowing silo on 1, 2, 3 and 4 MPI ranks with the processor grid cut both ways (columns,
// rows, 2 x 2), with LAMMPS's pair, integrator and walls and with the plugin's 2d ones: fix
// outflow's count (exact), fix obstacle's force and contacts, and compute obstacle/profile's and
// compute silo/exit's bins agree with the one-rank run. lmp_silo runs as mpirun child processes
// (--oversubscribe: more ranks than cores).
#include "silo_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace silotest;

namespace {

// A circle over a 6 d exit, grains thrown down at 4 d per time unit: those below it drain and
// are deleted 1 d under the exit, those above load it, all within 1500 steps. Three fix ave/time
// files in dir: series (step, count, mass, deleted, counted not deleted, Fx, Fy, torque,
// contacts, obstacle grains), the obstacle's load profile and the exit's profile.
std::string scene(const std::string &grid, const std::string &dir, const std::string &pair) {
  return "processors " + grid + "\n" + silo_header(34.0, -20.0, 40.0, pair) +
         "group floor empty\ngroup obs empty\n"
         "fix floor floor obstacle floor 0 6 type 2\n"
         "fix obs obs obstacle circle 17 6 8 type 2\n"
         "lattice sq 0.8\n"
         "region below block 1 33 1 5.5 -0.5 0.5 units box\n"
         "region above block 1 33 14.6 26 -0.5 0.5 units box\n"
         "create_atoms 1 region below\ncreate_atoms 1 region above\n"
         "group flow subtract all silo_frozen\n"
         "velocity flow set 0 -4 0\n" +
         silo_motion(pair) +
         "fix out flow outflow 0 delete 1\n"
         "timestep 2e-4\n"
         "compute prof all obstacle/profile obs 8\n"
         "compute ex flow silo/exit 17 0 6 bins 6 band 1 loading obs 8\n"
         "fix s all ave/time 500 1 500 f_out[*] f_obs[*] format \" %.15g\" file " +
         dir + "/series.txt\n" +
         "fix p all ave/time 1000 1 1000 c_prof[*] mode vector format \" %.15g\" file " + dir +
         "/prof.txt\n" +
         "fix e all ave/time 1000 1 1000 c_ex[*] mode vector format \" %.15g\" file " + dir +
         "/exit.txt\n" + "run 4000\n";
}

// The rows of a fix ave/time file, comment lines and block headers (fewer columns) left out.
std::vector<std::vector<double>> rows(const std::string &path, size_t ncols) {
  std::ifstream in(path);
  std::vector<std::vector<double>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> row;
    double x;
    while (ls >> x)
      row.push_back(x);
    if (row.size() == ncols) out.push_back(row);
  }
  return out;
}

struct Output {
  const char *file;
  size_t ncols;                // with the leading step or bin index
  std::vector<size_t> counted; // columns that count grains or contacts: equal on any grid
};

// series: step, f_out[1..4], f_obs[1..5]; profile: bin, s x y fn ft fx fy nc ng; exit: bin,
// x phi vy n
const Output OUTPUTS[] = {
    {"series.txt", 10, {1, 3, 4, 8, 9}}, {"prof.txt", 10, {8, 9}}, {"exit.txt", 5, {4}}};

std::string run_on(int nprocs, const std::string &grid, const std::string &pair) {
  const std::string keep = write_temp("keep", "");
  const std::string dir = keep.substr(0, keep.rfind('/'));
  const Result r = run_lmp_silo(scene(grid, dir, pair), nprocs);
  EXPECT_EQ(r.status, 0) << grid << ":\n" << r.output;
  std::istringstream g(grid);
  int px, py, pz;
  g >> px >> py >> pz;
  const std::string layout = std::to_string(px) + " by " + std::to_string(py) + " by " +
                             std::to_string(pz) + " MPI processor grid";
  EXPECT_EQ(px * py * pz, nprocs) << grid;
  EXPECT_NE(r.output.find(layout), std::string::npos) << r.output;
  return dir;
}

class Mpi : public PairStyleTest {};

} // namespace

TEST_P(Mpi, OneToFourRanksInBothDirectionsGiveTheOneRankResults) {
  const std::string ref = run_on(1, "1 1 1", GetParam());
  for (const Output &o : OUTPUTS) {
    const auto a = rows(ref + "/" + o.file, o.ncols);
    ASSERT_GE(a.size(), 4u) << o.file;
    double largest = 0.0, countmax = 0.0;
    for (const auto &row : a)
      for (size_t c = 1; c < o.ncols; c++) {
        largest = std::max(largest, std::fabs(row[c]));
        for (size_t k : o.counted)
          if (k == c) countmax = std::max(countmax, row[c]);
      }
    EXPECT_GT(largest, 1.0) << o.file << ": all values small, the test would not test them";
    EXPECT_GT(countmax, 0.0) << o.file << ": nothing counted, the test would not test counts";
  }
  const std::pair<int, const char *> GRIDS[] = {{2, "2 1 1"}, {2, "1 2 1"}, {3, "3 1 1"},
                                                {3, "1 3 1"}, {4, "4 1 1"}, {4, "1 4 1"},
                                                {4, "2 2 1"}};
  for (const auto &[n, grid] : GRIDS) {
    const std::string dir = run_on(n, grid, GetParam());
    for (const Output &o : OUTPUTS) {
      const auto a = rows(ref + "/" + o.file, o.ncols), b = rows(dir + "/" + o.file, o.ncols);
      ASSERT_EQ(a.size(), b.size()) << grid << " " << o.file;
      for (size_t r = 0; r < a.size(); r++)
        for (size_t c = 0; c < o.ncols; c++) {
          bool counted = c == 0;
          for (size_t k : o.counted)
            counted = counted || k == c;
          // forces may be summed in another order on each grid: round-off, which the flow
          // amplifies (measured: at most 9e-16 relative here; a lost contact would be O(1))
          if (counted)
            EXPECT_EQ(a[r][c], b[r][c]) << grid << " " << o.file << " row " << r << " col " << c;
          else
            EXPECT_NEAR(a[r][c], b[r][c], 1e-9 * (1.0 + std::fabs(a[r][c])))
                << grid << " " << o.file << " row " << r << " col " << c;
        }
    }
  }
}

SILO_FOR_EACH_PAIR(Mpi);
