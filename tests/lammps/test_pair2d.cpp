// pair_style gran/hertz/history/2d against LAMMPS's gran/hertz/history: forces and torques on
// every atom of a dense, sheared packing with contact history, a 100-step trajectory, a restart;
// fix nve/sphere/2d, wall/gran/2d and gravity/2d against the stock fixes: trajectories; the
// errors of a 3d box, of out-of-plane motion and of what the 2d wall does not support; and
// inputs/in.silo spreading its grains over two ranks. (Free fall, resting grain, collisions, MPI
// and restart of the flowing scene are the other tests' own, run with both styles.)
#include "silo_test.h"

#include "atom.h"
#include "force.h"
#include "lammps.h"
#include "pair_gran_hertz_history_2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>

using namespace silotest;
using LAMMPS_NS::LAMMPS;

namespace {

const char *PAIR_ARGS[] = {"2e5 2.25e5 158 158 0.36 1", "2e5 2.25e5 158 158 0.36 1 limit_damping"};

std::string pair_lines(const std::string &pair, const std::string &args) {
  return "pair_style " + pair + " " + args + "\npair_coeff * *\n";
}

// The moving grains' fixes and the time step (a restart keeps neither): the integrator (nve) and
// the side walls (wall: style and ID) as the stock styles or the plugin's 2d ones.
struct Dynamics {
  std::string nve = "nve/sphere";
  std::string wall = "wall/gran", wall_id = "walls";
  std::string gravity = "gravity";
};
const Dynamics STOCK_DYNAMICS{};
const Dynamics DYNAMICS_2D{"nve/sphere/2d", "wall/gran/2d", "walls", "gravity/2d"};

std::string dynamics(const Dynamics &d = STOCK_DYNAMICS) {
  return "fix nve flow " + d.nve + "\nfix grav flow " + d.gravity + " 1.0 vector 0 -1 0\nfix " +
         d.wall_id + " flow " + d.wall +
         " hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 0 20\ntimestep 1e-4\n";
}

// What a restart does not keep, after read_restart: silo_pair()'s neighbour settings, this
// run's pair arguments (same style: the history stays), the floor (adopted) and the dynamics.
std::string after_restart(const std::string &pair, const std::string &args,
                          const Dynamics &d = STOCK_DYNAMICS) {
  return silo_pair(pair) + pair_lines(pair, args) + "fix floor floor obstacle floor 0 0 type 2\n" +
         dynamics(d);
}

// A dense packing of polydisperse grains (d = 0.95-1, from a lattice of spacing 1 settled for 3
// time units under gravity) on a frozen floor between walls, then sheared (vx from -0.5 at the
// bottom to +0.5 at the top) and spun at random; pair_args follow the style's name.
std::string sheared_packing(const std::string &pair, const std::string &pair_args,
                            const Dynamics &d = STOCK_DYNAMICS) {
  return silo_header(20.0, -2.0, 30.0, pair) + pair_lines(pair, pair_args) +
         "group floor empty\nfix floor floor obstacle floor 0 0 type 2\n"
         "lattice hex 1.1547005383792517\n"
         "region fill block 0.55 19.45 0.9 16 -0.5 0.5 units box\n"
         "create_atoms 1 region fill\n"
         "group flow subtract all silo_frozen\n"
         "variable d atom 0.95+0.05*random(0,1,4711)\n"
         "set group flow diameter v_d\n" +
         dynamics(d) +
         "run 30000\n"
         "variable w atom random(-2,2,815)\n"
         "set group flow omega 0 0 v_w\n"
         "velocity flow ramp vx -0.5 0.5 y 0 16 sum yes\n";
}

// Per-atom state by tag: x, y, vx, vy, omega_z, fx, fy, torque_z; z parts must stay 0.
struct State {
  std::vector<std::array<double, 8>> a; // index: tag
  int moving = 0;                       // atoms of type 1
  double max_abs(int k) const {
    double m = 0;
    for (const auto &s : a)
      m = std::max(m, std::fabs(s[k]));
    return m;
  }
};

State state(LAMMPS *lmp) {
  const auto *atom = lmp->atom;
  State s;
  s.a.assign(atom->natoms + 1, {});
  for (int i = 0; i < atom->nlocal; i++) {
    s.a[atom->tag[i]] = {atom->x[i][0],     atom->x[i][1], atom->v[i][0], atom->v[i][1],
                         atom->omega[i][2], atom->f[i][0], atom->f[i][1], atom->torque[i][2]};
    s.moving += atom->type[i] == 1;
    EXPECT_EQ(atom->f[i][2], 0.0);
    EXPECT_EQ(atom->torque[i][0], 0.0);
    EXPECT_EQ(atom->torque[i][1], 0.0);
  }
  return s;
}

// Largest difference of component k between two states, relative to the largest |value| of k.
double max_rel_diff(const State &a, const State &b, int k) {
  double d = 0;
  for (size_t t = 1; t < a.a.size(); ++t)
    d = std::max(d, std::fabs(a.a[t][k] - b.a[t][k]));
  return d / a.max_abs(k);
}

// LAMMPS numbers pair styles per process, and a restart file finds the history fix again by an
// ID that carries the number: each LAMMPS here numbers from 0, as a process of its own would.
void number_pairs_from_zero() {
  LAMMPS_NS::Pair::instance_total = 0;
}

LAMMPS_NS::Pair *make_2d(LAMMPS *lmp) {
  return new LAMMPS_NS::PairGranHertzHistory2d(lmp);
}

// A LAMMPS continuing from a restart file written with the stock style; with as_2d, that style's
// name makes a gran/hertz/history/2d, so both continuations start from the same history.
void continue_from(Lammps &l, const std::string &restart, const std::string &pair_args,
                   bool as_2d) {
  if (as_2d) (*l.lmp->force->pair_map)[STOCK_PAIR] = &make_2d;
  number_pairs_from_zero();
  l.cmd("read_restart " + restart);
  l.cmd(after_restart(STOCK_PAIR, pair_args));
  ASSERT_EQ(dynamic_cast<LAMMPS_NS::PairGranHertzHistory2d *>(l.lmp->force->pair) != nullptr,
            as_2d);
}

// A restart file of the sheared packing after 200 steps with the 2d pair (history on its contacts),
// from which two continuations start alike.
std::string sheared_restart(const std::string &name) {
  const std::string restart = write_temp(name, "");
  Lammps build;
  number_pairs_from_zero();
  build.cmd(sheared_packing(PAIR_2D, PAIR_ARGS[0]));
  build.cmd("run 200\nwrite_restart " + restart);
  return restart;
}

class Packing : public ::testing::TestWithParam<const char *> {};

} // namespace

TEST_P(Packing, ForcesTorquesAndA100StepTrajectoryEqualTheStockStyles) {
  const std::string restart = write_temp("packing.restart", "");
  {
    Lammps build;
    number_pairs_from_zero();
    build.cmd(sheared_packing(STOCK_PAIR, GetParam()));
    build.cmd("run 2000\nwrite_restart " + restart); // 0.2 time units: history on every contact
  }
  Lammps stock, two_d;
  continue_from(stock, restart, GetParam(), false);
  continue_from(two_d, restart, GetParam(), true);
  // the same state, history included: forces and torques from setup (history read only), then
  // from one step (history updated)
  for (const char *run : {"run 0", "run 1"}) {
    stock.cmd(run);
    two_d.cmd(run);
    const State a = state(stock.lmp), b = state(two_d.lmp);
    // grains with a friction torque (three quarters; not the rattlers and the loose top): the
    // tangential history is in play
    int spinning = 0;
    for (const auto &s : a.a)
      spinning += std::fabs(s[7]) > 1e-3 * a.max_abs(7);
    EXPECT_GT(spinning, 0.6 * a.moving) << run;
    std::printf("%s: largest difference of fx, fy, torque / largest value: %.2g %.2g %.2g\n", run,
                max_rel_diff(a, b, 5), max_rel_diff(a, b, 6), max_rel_diff(a, b, 7));
    for (int k = 5; k <= 7; ++k)
      EXPECT_LE(max_rel_diff(a, b, k), 1e-12) << run << ", component " << k;
  }
  // a trajectory of 100 steps more
  stock.cmd("run 99");
  two_d.cmd("run 99");
  const State a = state(stock.lmp), b = state(two_d.lmp);
  for (int k = 0; k <= 1; ++k) {
    double d = 0;
    for (size_t t = 1; t < a.a.size(); ++t)
      d = std::max(d, std::fabs(a.a[t][k] - b.a[t][k]));
    std::printf("after 100 steps: largest difference of %s: %.2g d\n", k ? "y" : "x", d);
    EXPECT_LE(d, 1e-9) << "position component " << k << " (length d)";
  }
  for (int k = 2; k <= 7; ++k)
    EXPECT_LE(max_rel_diff(a, b, k), 1e-9) << "component " << k;
  EXPECT_GT(a.max_abs(2), 0.3) << "the packing is not sheared: the test would not test friction";
}

INSTANTIATE_TEST_SUITE_P(Args, Packing, ::testing::ValuesIn(PAIR_ARGS),
                         [](const ::testing::TestParamInfo<const char *> &p) {
                           return std::string(p.index == 0 ? "plain" : "limit_damping");
                         });

TEST(Pair2d, RestartContinuesTheUninterruptedRun) {
  const std::string restart = write_temp("half.restart", "");
  Lammps whole;
  number_pairs_from_zero();
  whole.cmd(sheared_packing(PAIR_2D, PAIR_ARGS[0], DYNAMICS_2D));
  whole.cmd("run 1000\nwrite_restart " + restart + "\nrun 500");
  Lammps cont;
  number_pairs_from_zero();
  cont.cmd("read_restart " + restart);
  cont.cmd(after_restart(PAIR_2D, PAIR_ARGS[0], DYNAMICS_2D));
  ASSERT_NE(dynamic_cast<LAMMPS_NS::PairGranHertzHistory2d *>(cont.lmp->force->pair), nullptr);
  cont.cmd("run 500");
  const State a = state(whole.lmp), b = state(cont.lmp);
  for (int k = 0; k <= 7; ++k)
    EXPECT_EQ(max_rel_diff(a, b, k), 0.0) << "component " << k;
}

// fix nve/sphere/2d does the stock operations on x, y and the z spin: the same trajectory to the
// bit, for spheres and (keyword disc) discs, with the 2d pair as in inputs/in.silo.
TEST(Nve2d, TrajectoryIsTheStockIntegratorsToTheBit) {
  const std::string restart = sheared_restart("nve.restart");
  for (const std::string keyword : {"", " disc"}) {
    Lammps stock, two_d;
    for (auto *l : {&stock, &two_d}) {
      number_pairs_from_zero();
      l->cmd("read_restart " + restart);
      Dynamics d;
      d.nve = (l == &stock ? "nve/sphere" : "nve/sphere/2d") + keyword;
      l->cmd(after_restart(PAIR_2D, PAIR_ARGS[0], d));
      l->cmd("run 300");
    }
    const State a = state(stock.lmp), b = state(two_d.lmp);
    for (int k = 0; k <= 7; ++k)
      EXPECT_EQ(max_rel_diff(a, b, k), 0.0) << "component " << k << keyword;
    EXPECT_GT(a.max_abs(4), 0.1) << "the grains do not spin: the test would not test rotation";
  }
}

// fix wall/gran/2d does LAMMPS 29 Sep 2021's wall/gran operations in the plane: forces, torques and
// a trajectory to the bit, with and without limit_damping. The granular-model classes of later
// versions (8 Feb 2023 on) compute the same law in another order, and rescale a sliding contact's
// history without the contact radius's factor (the 2d wall keeps 2021's rescaling, which is the
// pair style's): there, the pair style's tolerances, and the trajectory with walls that do not
// slide (mu 1e4). Both walls start with no history (a fix of a new ID).
#if LAMMPS_VERSION_NUMBER >= 20230208
constexpr double WALL_FORCE_TOL = 1e-12, WALL_TRAJECTORY_TOL = 1e-9;
constexpr const char *WALL_TRAJECTORY_MU = "1e4";
#else
constexpr double WALL_FORCE_TOL = 0.0, WALL_TRAJECTORY_TOL = 0.0;
constexpr const char *WALL_TRAJECTORY_MU = "0.5";
#endif

TEST(Wall2d, ForcesAndTrajectoryAreTheStockWalls) {
  const std::string restart = sheared_restart("wall.restart");
  for (const std::string keyword : {"", " limit_damping"}) {
    Lammps stock, two_d;
    for (auto *l : {&stock, &two_d}) {
      number_pairs_from_zero();
      l->cmd("read_restart " + restart);
      Dynamics d;
      d.wall = (l == &stock ? "wall/gran" : "wall/gran/2d");
      d.wall_id = "walls2";
      l->cmd(after_restart(PAIR_2D, PAIR_ARGS[0], d));
    }
    // the walls' line, limit_damping after the coefficients as in the stock syntax
    const auto walls = [&](Lammps &l, const std::string &style, const std::string &mu) {
      l.cmd("unfix walls2\nfix walls2 flow " + style + " hertz/history 2e5 NULL 158 NULL " + mu +
            " 1" + keyword + " xplane 0 20");
    };
    // the grains at the walls (x within a radius of 0 or 20): 7 in this packing
    int touching = 0;
    const auto *atom = stock.lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      touching += atom->type[i] == 1 &&
                  (atom->x[i][0] < atom->radius[i] || atom->x[i][0] > 20.0 - atom->radius[i]);
    EXPECT_GE(touching, 5) << "too few grains at the walls: the test would not test them";
    for (const auto &[run, mu, tol] :
         {std::tuple{"run 0", "0.5", WALL_FORCE_TOL},
          std::tuple{"run 300", WALL_TRAJECTORY_MU, WALL_TRAJECTORY_TOL}}) {
      walls(stock, "wall/gran", mu);
      walls(two_d, "wall/gran/2d", mu);
      stock.cmd(run);
      two_d.cmd(run);
      const State a = state(stock.lmp), b = state(two_d.lmp);
      for (int k = 0; k <= 7; ++k)
        EXPECT_LE(max_rel_diff(a, b, k), tol) << run << ", component " << k << keyword;
    }
  }
}

// fix gravity/2d adds the stock forces, and its potential energy (summed when read) is the stock
// one: the trajectory and the energy at every output to the bit.
TEST(Gravity2d, TrajectoryAndEnergyAreTheStockFixesToTheBit) {
  const std::string restart = sheared_restart("gravity.restart");
  Lammps stock, two_d;
  std::vector<double> energy[2];
  for (auto *l : {&stock, &two_d}) {
    number_pairs_from_zero();
    l->cmd("read_restart " + restart);
    Dynamics d = DYNAMICS_2D;
    d.gravity = l == &stock ? "gravity" : "gravity/2d";
    l->cmd(after_restart(PAIR_2D, PAIR_ARGS[0], d));
    for (int k = 0; k < 3; ++k) {
      l->cmd("run 100");
      energy[l == &two_d].push_back(l->variable("f_grav"));
    }
  }
  const State a = state(stock.lmp), b = state(two_d.lmp);
  for (int k = 0; k <= 7; ++k)
    EXPECT_EQ(max_rel_diff(a, b, k), 0.0) << "component " << k;
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(energy[0][k], energy[1][k]) << "output " << k;
  EXPECT_GT(std::fabs(energy[0][0]), 100.0) << "no potential energy: the test would not test it";
}

TEST(Pair2d, ThreeDimensionalBoxAndOutOfPlaneMotionAreRefused) {
  const std::pair<std::string, std::string> bad[] = {
      {"units lj\natom_style sphere\nboundary f f f\nregion box block 0 10 0 10 0 10\n"
       "create_box 1 box\ncreate_atoms 1 single 5 5 5\ncomm_modify vel yes\n" +
           pair_lines(PAIR_2D, PAIR_ARGS[0]) + "run 0\n",
       "ERROR: Pair style gran/hertz/history/2d needs a 2d box (dimension 2, this box is 3d); use "
       "pair_style gran/hertz/history in 3d"},
      {silo_header(34.0, -20.0, 40.0, PAIR_2D) +
           "create_atoms 1 single 5 5 0\nset atom 1 omega 0.1 0 0\nrun 0\n",
       "ERROR: Pair style gran/hertz/history/2d: an atom has a non-zero z, vz, omegax or omegay"},
      {"units lj\natom_style sphere\nboundary f f f\nregion box block 0 10 0 10 0 10\n"
       "create_box 1 box\ncreate_atoms 1 single 5 5 5\nfix nve all nve/sphere/2d\nrun 0\n",
       "ERROR: Fix nve/sphere/2d needs a 2d box (dimension 2, this box is 3d); use fix nve/sphere "
       "in 3d"},
      {silo_header(34.0, -20.0, 40.0, STOCK_PAIR) +
           "create_atoms 1 single 5 5 0\nset atom 1 vz 0.1\nfix nve all nve/sphere/2d\nrun 0\n",
       "ERROR: Fix nve/sphere/2d: an atom of its group has a non-zero z, vz, omegax or omegay"},
      {"units lj\natom_style sphere\nboundary f f f\nregion box block 0 10 0 10 0 10\n"
       "create_box 1 box\ncreate_atoms 1 single 5 5 5\n"
       "fix w all wall/gran/2d hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 0 10\nrun 0\n",
       "ERROR: fix wall/gran/2d needs a 2d box (dimension 2, this box is 3d); use fix wall/gran in "
       "3d"},
      {"units lj\natom_style sphere\nboundary f f f\nregion box block 0 10 0 10 0 10\n"
       "create_box 1 box\ncreate_atoms 1 single 5 5 5\nfix g all gravity/2d 1.0 vector 0 -1 0\n"
       "run 0\n",
       "ERROR: Fix gravity/2d needs a 2d box (dimension 2, this box is 3d); use fix gravity in 3d"},
      {silo_header() + "fix w all wall/gran/2d hooke 2e5 NULL 158 NULL 0.5 1 xplane 0 34\n",
       "ERROR: fix wall/gran/2d: contact model hooke is not supported (only hertz/history); use "
       "fix wall/gran"},
      {silo_header() + "fix w all wall/gran/2d hertz/history 2e5 NULL 158 NULL 0.5 1 zplane 0 1\n",
       "ERROR: fix wall/gran/2d: wall style zplane is not supported (xplane or yplane); use fix "
       "wall/gran"},
      {silo_header() + "fix w all wall/gran/2d hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 0 34 "
                       "wiggle x 1 1\n",
       "ERROR: fix wall/gran/2d: keyword wiggle is not supported; use fix wall/gran"},
      {silo_header() + "fix w all wall/gran/2d hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 4 4\n",
       "ERROR: fix wall/gran/2d: lo 4 is not below hi 4"},
  };
  for (const auto &[script, message] : bad) {
    const Result r = run_lmp_silo(script);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
}

namespace {

// The "Nlocal: ave max min" lines LAMMPS prints after each run, as (max, min).
std::vector<std::pair<double, double>> nlocal_lines(const std::string &log) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(log);
  std::string line, word;
  while (std::getline(in, line)) {
    if (line.rfind("Nlocal:", 0) != 0) continue;
    std::istringstream ls(line);
    double ave, max, min;
    ls >> word >> ave >> word >> max >> word >> min;
    out.emplace_back(max, min);
  }
  return out;
}

} // namespace

// A silo taller than wide (20 d x 42 d), which LAMMPS's default grid of two ranks would cut at half
// its height, above the pile.
TEST(Scene, TwoRanksEachHoldAtLeastFortyPercentOfTheGrains) {
  const int ngrains = 200;
  const std::string dir = write_temp("keep", "");
  const std::string d = dir.substr(0, dir.rfind('/'));
  const Result r =
      run("cd " + d + " && " + mpirun(2) + SILO_LMP_SILO + " -nocite -screen none -in " +
          SILO_SOURCE_DIR +
          "/inputs/in.silo -var out scene -var shape none -var W 6 -var box_w 20 -var ngrains " +
          std::to_string(ngrains) + " -var hpour 25 -var tsettle_max 60 -var tmax 8 -var tchunk 1");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream logf(d + "/scene.log");
  std::stringstream log;
  log << logf.rdbuf();
  const auto runs = nlocal_lines(log.str());
  // the runs: settle checks (the last one ends the fill), then one per discharge chunk, each
  // listed in scene.progress.txt with the moving grains left
  std::ifstream progress(d + "/scene.progress.txt");
  std::vector<double> left;
  std::string line;
  while (std::getline(progress, line)) {
    std::istringstream ls(line);
    double step, time, counted, remaining;
    ls >> step >> time >> counted >> remaining;
    left.push_back(remaining);
  }
  ASSERT_GE(left.size(), 3u);
  ASSERT_GT(runs.size(), left.size());
  // frozen grains (the floor row, and until the opening the lid in its gap) lie symmetric about
  // x = 10, half on each rank of a 2 x 1 grid; the rest of a rank's atoms are moving grains
  const size_t fill = runs.size() - left.size() - 1;
  const double frozen_fill = runs[fill].first + runs[fill].second - ngrains;
  // frozen grains: the ranks' atoms less the grains left in the silo, less those counted but not
  // yet deleted (not in "left"; none in some chunk, so the smallest difference)
  double frozen = 1e300;
  for (size_t k = 0; k < left.size(); ++k)
    frozen = std::min(frozen, runs[fill + 1 + k].first + runs[fill + 1 + k].second - left[k]);
  EXPECT_GT(frozen_fill, frozen) << "the runs and the chunks are not aligned (no lid at the fill)";
  EXPECT_GE(runs[fill].second - frozen_fill / 2, 0.4 * ngrains) << "after the fill";
  int checked = 0;
  for (size_t k = 0; k < left.size() && left[k] >= 50; ++k) { // not the last few grains
    const auto &[max, min] = runs[fill + 1 + k];
    // the ranks also hold the grains counted but not yet deleted, which "left" leaves out
    EXPECT_GE(max + min - left[k], frozen) << "the runs and the chunks are not aligned";
    EXPECT_LE(max + min - left[k], frozen + 0.1 * ngrains) << "the runs and the chunks differ";
    EXPECT_GE(min - frozen / 2, 0.4 * left[k]) << "discharge chunk " << k;
    ++checked;
  }
  EXPECT_GE(checked, 2) << "the discharge ended before it could be checked";
}
