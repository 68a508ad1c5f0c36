// fix outflow in-process: grains in free fall through an open exit are counted exactly once,
// at the step their centre crosses the exit plane, known analytically to the step.
#include "silo_test.h"

#include "atom.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace silotest;

namespace {

constexpr double DT = 1e-3;                                     // time step (time)
const std::vector<double> HEIGHTS = {3.0, 5.3, 7.1, 9.9, 12.4}; // start heights (length)

// Velocity Verlet is exact under constant gravity: y_n = y0 - g dt^2 n^2 / 2, so the first step
// with y_n < 0 is floor(sqrt(2 y0 / g) / dt) + 1.
long crossing_step(double y0) {
  return static_cast<long>(std::floor(std::sqrt(2.0 * y0) / DT)) + 1;
}

// A floor with a 6 d exit at y = 0 and grains at rest in a column above the exit's centre,
// 2 d apart or more: they fall with the same velocity, so they never touch.
void drop_scene(Lammps &l, const std::string &outflow_args, const std::string &pair = STOCK_PAIR) {
  l.cmd(silo_header(34.0, -40.0, 20.0, pair));
  l.cmd("group floor empty");
  l.cmd("fix floor floor obstacle floor 0 6 type 2");
  for (double y : HEIGHTS)
    l.cmd("create_atoms 1 single 17 " + std::to_string(y) + " 0");
  l.cmd("group flow subtract all silo_frozen");
  l.cmd("fix nve flow nve/sphere\nfix grav flow gravity 1.0 vector 0 -1 0\nfix 2d all enforce2d");
  l.cmd("fix out flow outflow 0 " + outflow_args);
  l.cmd("timestep " + std::to_string(DT));
}

class FreeFall : public PairStyleTest {};

} // namespace

TEST_P(FreeFall, CountsEveryGrainAtItsCrossingStep) {
  Lammps l;
  drop_scene(l, "", GetParam());
  l.cmd("run " + std::to_string(crossing_step(HEIGHTS.back()) + 10));
  EXPECT_EQ(l.fix_vector("out", 0), 5.0);
  EXPECT_DOUBLE_EQ(l.fix_vector("out", 1), 5.0 * GRAIN_MASS);
  EXPECT_EQ(l.fix_vector("out", 2), 0.0);
  const auto step = l.fix_peratom_by_tag("out");
  for (size_t k = 0; k < HEIGHTS.size(); ++k) // tags 1..28 are the floor's grains
    EXPECT_EQ(step[29 + k], static_cast<double>(crossing_step(HEIGHTS[k]))) << "grain " << k;
  for (int tag = 1; tag <= 28; ++tag)
    EXPECT_EQ(step[tag], -1.0); // floor: not in the group
}

SILO_FOR_EACH_PAIR(FreeFall);

TEST(FixOutflow, DeleteRemovesGrainsButKeepsTheCount) {
  Lammps l;
  drop_scene(l, "delete 1.0");
  // step by step around each crossing: the count goes up by one exactly at the crossing step
  std::vector<long> steps;
  for (double y : HEIGHTS)
    steps.push_back(crossing_step(y));
  for (size_t k = 0; k < steps.size(); ++k) {
    l.cmd("run " + std::to_string(steps[k] - 1) + " upto");
    EXPECT_EQ(l.fix_vector("out", 0), static_cast<double>(k)) << "before grain " << k;
    l.cmd("run " + std::to_string(steps[k]) + " upto");
    EXPECT_EQ(l.fix_vector("out", 0), static_cast<double>(k + 1)) << "at grain " << k;
  }
  // the last grain reaches y = -1 at sqrt(2 * 13.4) / dt steps; deletion needs a reneighbouring
  l.cmd("run " + std::to_string(static_cast<long>(std::sqrt(2.0 * 14.4) / DT)) + " upto");
  EXPECT_EQ(l.fix_vector("out", 0), 5.0);
  EXPECT_DOUBLE_EQ(l.fix_vector("out", 1), 5.0 * GRAIN_MASS);
  EXPECT_EQ(l.fix_vector("out", 2), 5.0);
  EXPECT_EQ(l.lmp->atom->natoms, 28);
}

TEST(FixOutflow, XrangeCountsOnlyCrossingsInsideIt) {
  Lammps l;
  drop_scene(l, "xrange 10 12");
  l.cmd("run " + std::to_string(crossing_step(HEIGHTS.back()) + 10));
  EXPECT_EQ(l.fix_vector("out", 0), 0.0);
}

TEST(FixOutflow, CountedNotDeletedAreTheCountedGrainsStillInTheBox) {
  Lammps l;
  drop_scene(l, "delete 1.0");
  // grains fall straight down, so the counted ones still in the box are those below y = 0
  l.cmd("region below block INF INF INF 0 INF INF");
  l.cmd("neigh_modify every 1 delay 0 check no"); // delete as soon as below the depth
  int seen = 0; // checks with counted grains between the exit plane and the deletion depth
  for (long step = 100; step <= crossing_step(HEIGHTS.back()) + 500; step += 100) {
    l.cmd("run " + std::to_string(step) + " upto");
    const double below = l.variable("count(flow,below)");
    EXPECT_EQ(l.fix_vector("out", 3), below) << "step " << step;
    EXPECT_EQ(l.fix_vector("out", 3), l.fix_vector("out", 0) - l.fix_vector("out", 2));
    seen += below > 0.0;
  }
  EXPECT_GT(seen, 3) << "never a counted grain in the box: the test would not test element 4";
  EXPECT_EQ(l.fix_vector("out", 3), 0.0); // all deleted by the end
}
