// fix obstacle in-process: the load of grains at rest (force, torque, contacts, static overlap),
// independent forces for several obstacles, and the grains' placement.
#include "silo_test.h"

#include "atom.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace silotest;

namespace {

// One bar (11 grains, y = [5, 6], centres at y = 5.5) and grains set on top of it at rest.
void bar_scene(Lammps &l, const std::string &grains, const std::string &pair = STOCK_PAIR) {
  l.cmd(silo_header(34.0, -20.0, 40.0, pair));
  l.cmd("group bar empty");
  l.cmd("fix bar bar obstacle bar 17 5 6 type 2");
  l.cmd(grains);
  l.cmd("group flow subtract all silo_frozen");
  l.cmd("fix nve flow nve/sphere");
  l.cmd("fix grav flow gravity 1.0 vector 0 -1 0");
  l.cmd("fix 2d all enforce2d");
  l.cmd("timestep 1e-4");
}

// Static Hertz overlap of two unit grains under load F: F = kn sqrt(R_eff) delta^(3/2),
// R_eff = 1/4 (LAMMPS gran/hertz/history), kn = 2e5 as in silo_header().
double hertz_overlap(double F) {
  return std::pow(F / (2e5 * std::sqrt(0.25)), 2.0 / 3.0);
}

class RestingGrain : public PairStyleTest {};

} // namespace

TEST_P(RestingGrain, OnBarCarriesItsWeight) {
  Lammps l;
  bar_scene(l, "create_atoms 1 single 17 6.5 0", GetParam());
  l.cmd("run 200000"); // 20 time units: the bounce decays to ~1e-8 of the weight
  const double W = GRAIN_MASS * 1.0;
  EXPECT_NEAR(l.fix_vector("bar", 1), -W, 1e-6 * W);
  EXPECT_NEAR(l.fix_vector("bar", 0), 0.0, 1e-12);
  EXPECT_NEAR(l.fix_vector("bar", 2), 0.0, 1e-12); // on the centre line: no torque
  EXPECT_EQ(l.fix_vector("bar", 3), 1.0);
  EXPECT_EQ(l.fix_vector("bar", 4), 11.0);
  // the grain's height gives the static Hertz overlap with the bar grain under it
  const auto *x = l.lmp->atom->x;
  double y = 0.0;
  for (int i = 0; i < l.lmp->atom->nlocal; i++)
    if (l.lmp->atom->type[i] == 1) y = x[i][1];
  EXPECT_NEAR((6.5 - y) / hertz_overlap(W), 1.0, 1e-4);
}

SILO_FOR_EACH_PAIR(RestingGrain);

TEST(FixObstacle, OffCentreGrainGivesTorqueOfWeightTimesArm) {
  Lammps l;
  bar_scene(l, "create_atoms 1 single 18.5 6.5 0");
  l.cmd("run 200000");
  const double W = GRAIN_MASS;
  // reference point = bar centre (17, 5.5); arm +1.5 along x, force -W along y: torque -1.5 W
  EXPECT_NEAR(l.fix_vector("bar", 2), -1.5 * W, 1.5e-6 * W); // 1e-6 relative
  EXPECT_NEAR(l.fix_vector("bar", 1), -W, 1e-6 * W);
}

TEST(FixObstacle, TorqueKeywordMovesTheReferencePoint) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group bar empty");
  l.cmd("fix bar bar obstacle bar 17 5 6 type 2 torque 20 5.5");
  l.cmd("create_atoms 1 single 18.5 6.5 0");
  l.cmd("group flow subtract all silo_frozen");
  l.cmd("fix nve flow nve/sphere\nfix grav flow gravity 1.0 vector 0 -1 0\nfix 2d all enforce2d");
  l.cmd("timestep 1e-4\nrun 200000");
  EXPECT_NEAR(l.fix_vector("bar", 2), 1.5 * GRAIN_MASS, 1.5e-6 * GRAIN_MASS); // arm -1.5
}

TEST(FixObstacle, SeveralObstaclesReportTheirOwnLoads) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group left empty\ngroup right empty");
  l.cmd("fix left left obstacle bar 8 5 6 type 2");
  l.cmd("fix right right obstacle bar 26 5 6 type 2");
  l.cmd("create_atoms 1 single 8 6.5 0\ncreate_atoms 1 single 26 6.5 0");
  l.cmd("group flow subtract all silo_frozen");
  l.cmd("set atom 24 density 3.0"); // the right grain (tags: 11 + 11 bar grains, then 23, 24)
  l.cmd("fix nve flow nve/sphere\nfix grav flow gravity 1.0 vector 0 -1 0\nfix 2d all enforce2d");
  l.cmd("timestep 1e-4\nrun 200000");
  EXPECT_NEAR(l.fix_vector("left", 1), -GRAIN_MASS, 1e-6 * GRAIN_MASS);
  EXPECT_NEAR(l.fix_vector("right", 1), -3.0 * GRAIN_MASS, 3e-6 * GRAIN_MASS);
}

TEST(FixObstacle, GrainsArePlacedAndFrozenWhereTheShapeSays) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group obs empty");
  l.cmd("fix obs obs obstacle circle 17 6 8 type 2 density 2.0");
  const auto *atom = l.lmp->atom;
  ASSERT_EQ(atom->natoms, 44); // quarter arc of 5.5 d at spacing 0.5: 11 grains a quadrant
  double ylo = 1e9, xlo = 1e9, xhi = -1e9;
  for (int i = 0; i < atom->nlocal; i++) {
    ylo = std::min(ylo, atom->x[i][1] - atom->radius[i]);
    xlo = std::min(xlo, atom->x[i][0] - atom->radius[i]);
    xhi = std::max(xhi, atom->x[i][0] + atom->radius[i]);
    EXPECT_DOUBLE_EQ(atom->rmass[i], 2.0 * GRAIN_MASS);
    EXPECT_EQ(atom->type[i], 2);
  }
  EXPECT_NEAR(ylo, 6.0, 1e-9);
  EXPECT_NEAR(xhi - xlo, 8.0, 1e-9);
  // the grains do not move under gravity even when every atom feels it
  l.cmd("fix grav all gravity 1.0 vector 0 -1 0\nfix 2d all enforce2d\ntimestep 1e-3\nrun 100");
  double ylo_after = 1e9;
  for (int i = 0; i < atom->nlocal; i++)
    ylo_after = std::min(ylo_after, atom->x[i][1] - atom->radius[i]);
  EXPECT_EQ(ylo_after, ylo);
}

// Grains created by fix obstacle get the per-atom values of fixes defined before it, as grains
// created by create_atoms do: fix outflow marks them "never counted" (-1).
TEST(FixObstacle, CreatedGrainsGetThePerAtomValuesOfEarlierFixes) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("fix out all outflow 0\ngroup obs empty\nfix obs obs obstacle circle 17 5 8 type 2");
  const std::vector<double> counted = l.fix_peratom_by_tag("out");
  int nobstacle = 0;
  for (size_t tag = 1; tag < counted.size(); tag++)
    if (!std::isnan(counted[tag])) {
      EXPECT_EQ(counted[tag], -1.0) << "grain " << tag;
      nobstacle++;
    }
  EXPECT_EQ(nobstacle, 44);
}
