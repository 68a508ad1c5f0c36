// compute obstacle/profile and compute silo/exit: grains at rest on a known bin of a bar, of a
// circle's top and side and of an inclined edge, grains at known positions across the exit, the
// bins' sum against the obstacle fix's force in a flowing scene, and bad arguments (1 to 4 MPI
// ranks: test_mpi.cpp).
#include "silo_test.h"

#include "compute.h"
#include "lammps.h"
#include "modify.h"

#include "atom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace silotest;

namespace {

// Columns of compute obstacle/profile and of compute silo/exit's array.
enum { S, X, Y, FN, FT, FX, FY, NC, NG };
enum { EX_X, EX_PHI, EX_VY, EX_N };

// The global array of a compute, evaluated now.
std::vector<std::vector<double>> compute_array(Lammps &l, const std::string &id) {
  LAMMPS_NS::Compute *c = l.lmp->modify->compute[l.lmp->modify->find_compute(id)];
  c->compute_array();
  std::vector<std::vector<double>> rows(c->size_array_rows);
  for (int i = 0; i < c->size_array_rows; i++)
    rows[i].assign(c->array[i], c->array[i] + c->size_array_cols);
  return rows;
}

std::vector<double> compute_vector(Lammps &l, const std::string &id) {
  LAMMPS_NS::Compute *c = l.lmp->modify->compute[l.lmp->modify->find_compute(id)];
  c->compute_vector();
  return std::vector<double>(c->vector, c->vector + c->size_vector);
}

// Moving grains under gravity with the obstacles already defined.
void motion(Lammps &l, double dt) {
  l.cmd("group flow subtract all silo_frozen");
  l.cmd("fix nve flow nve/sphere\nfix grav flow gravity 1.0 vector 0 -1 0\nfix 2d all enforce2d");
  l.cmd("timestep " + std::to_string(dt));
}

// Expect one bin to carry the given normal and tangential force and one contact, the others none.
void expect_only_bin(const std::vector<std::vector<double>> &p, size_t bin, double fn, double ft,
                     double tol = 1e-6 * GRAIN_MASS) {
  for (size_t b = 0; b < p.size(); b++) {
    EXPECT_NEAR(p[b][FN], b == bin ? fn : 0.0, tol) << "bin " << b;
    EXPECT_NEAR(p[b][FT], b == bin ? ft : 0.0, tol) << "bin " << b;
    EXPECT_EQ(p[b][NC], b == bin ? 1.0 : 0.0) << "bin " << b;
  }
}

// Put a grain at rest in the groove over obstacle grains a and b (local indices), touching both;
// the groove lies on the side to the left of the direction a -> b.
void grain_in_groove(Lammps &l, int a, int b) {
  const auto *atom = l.lmp->atom;
  const double ex = atom->x[b][0] - atom->x[a][0], ey = atom->x[b][1] - atom->x[a][1];
  const double gap = std::hypot(ex, ey), up = std::sqrt(1.0 - 0.25 * gap * gap);
  const double gx = 0.5 * (atom->x[a][0] + atom->x[b][0]) - up * ey / gap;
  const double gy = 0.5 * (atom->x[a][1] + atom->x[b][1]) + up * ex / gap;
  char line[100];
  std::snprintf(line, sizeof(line), "create_atoms 1 single %.17g %.17g 0", gx, gy);
  l.cmd(line);
}

} // namespace

TEST(ObstacleProfile, GrainAtRestOnABarLoadsItsBin) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group bar empty\nfix bar bar obstacle bar 17 5 6 type 2"); // centres 14.5 ... 19.5
  l.cmd("create_atoms 1 single 18.5 6.5 0");                        // on the grain at s = 4
  motion(l, 1e-4);
  l.cmd("compute prof all obstacle/profile bar 4\nrun 200000"); // bins of 1.25 along the bar
  const auto p = compute_array(l, "prof");
  ASSERT_EQ(p.size(), 4u);
  // open outline from the left end: bin 3 is s in [3.75, 5), centred at 4.375, facing up
  EXPECT_NEAR(p[3][S], 4.375, 1e-12);
  EXPECT_NEAR(p[3][X], 14.5 + 4.375, 1e-12);
  EXPECT_NEAR(p[3][Y], 5.5, 1e-12);
  expect_only_bin(p, 3, -GRAIN_MASS, 0.0); // theta = 0: f.n = -m g
  EXPECT_NEAR(p[3][FY], -GRAIN_MASS, 1e-6 * GRAIN_MASS);
  // 11 grains at s = 0, 0.5, ..., 5 in bins of 1.25: 3 or 2 (an edge at s = 2.5) per bin
  double grains = 0.0;
  for (const auto &row : p) {
    EXPECT_TRUE(row[NG] == 2.0 || row[NG] == 3.0) << row[NG];
    grains += row[NG];
  }
  EXPECT_EQ(grains, 11.0);
  EXPECT_EQ(grains, l.fix_vector("bar", 4));
}

TEST(ObstacleProfile, GrainAtRestOnTopOfACircleLoadsTheTopBin) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group obs empty\nfix obs obs obstacle circle 17 6 8 type 2"); // centre (17, 10), R 3.5
  l.cmd("create_atoms 1 single 17 14.5 0"); // straight over the top grain: no sideways force
  motion(l, 1e-4);
  l.cmd("compute prof all obstacle/profile obs 8\nrun 200000");
  const auto p = compute_array(l, "prof");
  // closed outline from the bottom, counter-clockwise: bin 4 is centred on the top
  EXPECT_NEAR(p[4][S], M_PI * 3.5, 1e-5);
  EXPECT_NEAR(p[4][X], 17.0, 1e-6);
  EXPECT_NEAR(p[4][Y], 13.5, 1e-6);
  expect_only_bin(p, 4, -GRAIN_MASS, 0.0);
}

// A grain in a groove of a flat inclined edge (a polygon whose top falls at theta = atan(1/14)):
// both grains it rests on share the edge's normal, so f.n = -m g cos(theta) and the tangential
// force (along growing s: down the slope) m g sin(theta), whatever the friction.
TEST(ObstacleProfile, GrainAtRestOnAnInclinedEdgeGivesMgCosTheta) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group obs empty\nfix obs obs obstacle polygon 4 10 5 24 5 24 9 10 8 type 2");
  const double len = std::hypot(14.0, 1.0);
  // the two grains of the top edge either side of x = 19, and the groove between them, where a
  // grain put at rest stays (a drop onto the edge would set it rolling over the bumps)
  const auto *atom = l.lmp->atom;
  int a = -1, b = -1;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->x[i][1] < 7.0) continue;
    if (atom->x[i][0] <= 19.0 && (a < 0 || atom->x[i][0] > atom->x[a][0])) a = i;
    if (atom->x[i][0] > 19.0 && (b < 0 || atom->x[i][0] < atom->x[b][0])) b = i;
  }
  ASSERT_TRUE(a >= 0 && b >= 0);
  grain_in_groove(l, a, b);
  motion(l, 1e-4);
  l.cmd("compute prof all obstacle/profile obs 3\nrun 1200000");
  const auto p = compute_array(l, "prof");
  // s = 0 at the first vertex's grain; bins of a third of the outline: x = 19 on top is bin 2
  EXPECT_GT(p[2][Y], 8.0);
  // still creeping in its shallow groove at 1e-4 m g: m g cos(theta) is 2.5e-3 m g below m g
  expect_only_bin(p, 2, -GRAIN_MASS * 14.0 / len, GRAIN_MASS * 1.0 / len, 5e-4 * GRAIN_MASS);
}

// A frictionless grain at rest in the groove between two outline grains of a circle, about 12
// degrees right of the top: each contact pushes along the line of centres u_i with the magnitude
// F_i that the statics of the grain fix (F_1 u_1 + F_2 u_2 = m g y), and the profile projects it
// on the outward normal n_i (radial) and the tangent (counter-clockwise) at its own grain. The
// two grains lie either side of a bin edge (16 bins of 22.5 degrees, bin 0 centred on the
// bottom), so each bin holds one contact's force; together they carry m g, f.n ~ -m g cos(theta);
// the grain itself counts once, in the bin of its deeper contact.
TEST(ObstacleProfile, GrainAtRestOnACircleSideLoadsTheBinsOfItsContacts) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("pair_style gran/hertz/history 2e5 NULL 158 NULL 0.0 1\npair_coeff * *"); // mu = 0
  l.cmd("group obs empty\nfix obs obs obstacle circle 17 6 8 type 2"); // centre (17, 10), R 3.5
  auto *atom = l.lmp->atom;
  // angle right of the top (clockwise) of grain i, and the two grains either side of 12 degrees
  auto angle = [&](int i) { return std::atan2(atom->x[i][0] - 17.0, atom->x[i][1] - 10.0); };
  const double aim = 12.0 * M_PI / 180.0;
  int a = -1, b = -1;
  for (int i = 0; i < atom->nlocal; i++) {
    if (angle(i) <= aim && (a < 0 || angle(i) > angle(a))) a = i;
    if (angle(i) > aim && (b < 0 || angle(i) < angle(b))) b = i;
  }
  ASSERT_TRUE(a >= 0 && b >= 0);
  grain_in_groove(l, a, b); // a -> b runs clockwise, with the outside on its left
  const auto ta = atom->tag[a], tb = atom->tag[b], tg = atom->tag[atom->nlocal - 1];
  motion(l, 1e-4);
  // the frictionless grain rocks in its groove with next to no damping from the contacts: a drag
  // (zero at rest, so the statics keep) brings it to rest
  l.cmd("fix drag flow viscous 1.0\ncompute prof all obstacle/profile obs 16\nrun 200000");
  const auto p = compute_array(l, "prof");
  a = atom->map(ta), b = atom->map(tb); // the run may have sorted the atoms
  const int g = atom->map(tg);
  ASSERT_LT(std::hypot(atom->v[g][0], atom->v[g][1]), 1e-8) << "the grain is not at rest";

  // the statics: F_a u_a + F_b u_b = (0, m g) by Cramer's rule
  double u[2][2];
  for (int k = 0; k < 2; k++) {
    const int i = k ? b : a;
    const double dx = atom->x[g][0] - atom->x[i][0], dy = atom->x[g][1] - atom->x[i][1];
    u[k][0] = dx / std::hypot(dx, dy), u[k][1] = dy / std::hypot(dx, dy);
  }
  const double det = u[0][0] * u[1][1] - u[1][0] * u[0][1];
  const double F[2] = {-u[1][0] * GRAIN_MASS / det, u[0][0] * GRAIN_MASS / det};
  std::vector<double> fn(16, 0.0), ft(16, 0.0);
  std::vector<int> nc(16, 0), contact_bin(2);
  double fn_total = 0.0;
  for (int k = 0; k < 2; k++) {
    const double th = angle(k ? b : a);
    const double n[2] = {std::sin(th), std::cos(th)}, t[2] = {-n[1], n[0]};
    const double from_bottom = M_PI - th; // counter-clockwise from the bottom
    const int bin = static_cast<int>(std::floor(from_bottom / (M_PI / 8.0) + 0.5)) % 16;
    fn[bin] -= F[k] * (u[k][0] * n[0] + u[k][1] * n[1]);
    ft[bin] -= F[k] * (u[k][0] * t[0] + u[k][1] * t[1]);
    contact_bin[k] = bin;
    fn_total -= F[k] * (u[k][0] * n[0] + u[k][1] * n[1]);
  }
  ASSERT_EQ(std::min(contact_bin[0], contact_bin[1]), 7) << "the contacts are not in bins 7, 8";
  ASSERT_EQ(std::max(contact_bin[0], contact_bin[1]), 8) << "the contacts are not in bins 7, 8";
  nc[contact_bin[F[1] > F[0]]] = 1; // counted once, where it presses hardest (overlaps most)
  double fx = 0.0, fy = 0.0;
  for (int bin = 0; bin < 16; bin++) {
    EXPECT_NEAR(p[bin][FN], fn[bin], 1e-6 * GRAIN_MASS) << "bin " << bin;
    EXPECT_NEAR(p[bin][FT], ft[bin], 1e-6 * GRAIN_MASS) << "bin " << bin;
    EXPECT_EQ(p[bin][NC], nc[bin]) << "bin " << bin;
    fx += p[bin][FX], fy += p[bin][FY];
  }
  EXPECT_NEAR(fx, 0.0, 1e-6 * GRAIN_MASS);
  EXPECT_NEAR(fy, -GRAIN_MASS, 1e-6 * GRAIN_MASS);
  // each grain's normal is a few degrees off the groove's: f.n is m g cos(theta) to ~2 %
  const double theta = std::atan2(atom->x[g][0] - 17.0, atom->x[g][1] - 10.0);
  EXPECT_NEAR(theta, aim, 0.05);
  EXPECT_NEAR(fn_total, -GRAIN_MASS * std::cos(theta), 0.03 * GRAIN_MASS);
}

TEST(ObstacleProfile, BinsAddUpToTheFixForceInAFlowingScene) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group floor empty\ngroup obs empty");
  l.cmd("fix floor floor obstacle floor 0 8 type 2\nfix obs obs obstacle triangle 17 6 8 type 2");
  l.cmd(
      "lattice sq 0.8\nregion top block 1 33 15 30 -0.5 0.5 units box\ncreate_atoms 1 region top");
  motion(l, 2e-4);
  l.cmd("fix walls flow wall/gran hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 0 34");
  l.cmd("compute prof all obstacle/profile obs 12\ncompute fprof all obstacle/profile floor 7");
  l.cmd("run 10000");
  double loaded = 0.0;
  for (int chunk = 0; chunk < 5; chunk++) {
    l.cmd("run 1000");
    for (const char *id : {"obs", "floor"}) {
      const auto p = compute_array(l, id == std::string("obs") ? "prof" : "fprof");
      double fx = 0.0, fy = 0.0, nc = 0.0;
      for (const auto &row : p)
        fx += row[FX], fy += row[FY], nc += row[NC];
      const double F = std::hypot(l.fix_vector(id, 0), l.fix_vector(id, 1));
      EXPECT_NEAR(fx, l.fix_vector(id, 0), 1e-12 * (1.0 + F)) << id;
      EXPECT_NEAR(fy, l.fix_vector(id, 1), 1e-12 * (1.0 + F)) << id;
      EXPECT_EQ(nc, l.fix_vector(id, 3)) << id;
    }
    loaded = std::min(loaded, l.fix_vector("obs", 1));
  }
  EXPECT_LT(loaded, -10.0 * GRAIN_MASS) << "the obstacle carries no load: nothing was tested";
}

// Grains at known positions: wholly inside a cell, cut in half by the band's top or by a cell
// edge, so every area is an exact multiple of pi/8 (the general disc-rectangle area is tested in
// test_shapes). Cells x = [14, 16], [16, 18], [18, 20], band y = [0, 1].
TEST(SiloExit, GrainsAtKnownPositionsGiveExactPackingAndVelocity) {
  Lammps l;
  l.cmd(silo_header());
  l.cmd("group floor empty\ngroup obs empty");
  l.cmd("fix floor floor obstacle floor 0 6 type 2\nfix obs obs obstacle bar 17 10 6 type 2");
  const char *grains[][3] = {
      {"15", "0.5", "-1"}, // cell 0, whole
      {"17", "1.0", "-2"}, // cell 1, lower half in the band
      {"18", "0.5", "-3"}, // halves in cells 1 and 2
      {"17.3", "4", "0"},  // in the box, whole
      {"17.3", "13", "0"}, // above the bar (top y = 11), in its column [14, 20]: surface 13.4
      {"19.5", "12", "0"}, // the same
      {"25", "12", "0"},   // above, outside the column
      {"17", "8", "0"}};   // under the bar
  for (const auto &g : grains)
    l.cmd(std::string("create_atoms 1 single ") + g[0] + " " + g[1] + " 0");
  l.cmd("group flow subtract all silo_frozen");
  for (int k = 0; k < 3; k++)
    l.cmd("set atom " + std::to_string(l.lmp->atom->natoms - 7 + k) + " vx 0.5 vy " + grains[k][2]);
  l.cmd("compute ex all silo/exit 17 0 6 bins 3 band 1 loading obs -1\nrun 0");
  const auto a = compute_array(l, "ex");
  const auto v = compute_vector(l, "ex");
  const double q = M_PI / 8.0; // a half grain
  ASSERT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a[0][EX_X], 15.0);
  EXPECT_DOUBLE_EQ(a[2][EX_X], 19.0);
  EXPECT_NEAR(a[0][EX_PHI], 2.0 * q / 2.0, 1e-15);
  EXPECT_NEAR(a[1][EX_PHI], 2.0 * q / 2.0, 1e-15);
  EXPECT_NEAR(a[2][EX_PHI], q / 2.0, 1e-15);
  EXPECT_NEAR(a[0][EX_VY], -1.0, 1e-14);
  EXPECT_NEAR(a[1][EX_VY], -2.5, 1e-14); // equal areas of vy -2 and -3
  EXPECT_NEAR(a[2][EX_VY], -3.0, 1e-14);
  EXPECT_EQ(a[0][EX_N], 1.0);
  EXPECT_EQ(a[1][EX_N], 2.0);
  EXPECT_EQ(a[2][EX_N], 1.0);
  EXPECT_NEAR(v[0], 4.0 * 2.0 * q / 36.0, 1e-15); // four whole grains in the default 6 x 6 box
  EXPECT_NEAR(v[1], 13.0 + std::sqrt(0.16), 1e-14);
  EXPECT_EQ(v[2], 2.0);
}

TEST(Errors, BadComputeArgumentsNameTheProblem) {
  const std::string scene = silo_header() + "group obs empty\nfix obs obs obstacle circle 17 6 8 "
                                            "type 2\nfix out all outflow 0\n";
  const struct {
    const char *lines, *message;
  } bad[] = {
      {"compute p all obstacle/profile obs", "compute obstacle/profile: expected 'compute ID "
                                             "group-ID obstacle/profile OBSTACLE-FIX-ID nbins'"},
      {"compute p all obstacle/profile obs 0",
       "compute obstacle/profile: nbins must be >= 1, got 0"},
      {"compute p all obstacle/profile obs 45",
       "compute obstacle/profile: nbins 45 is more than the 44 grains of fix obs; use at most one "
       "bin per grain"},
      {"compute p all obstacle/profile nope 4\nrun 0",
       "compute obstacle/profile: no fix with ID 'nope'"},
      {"compute p all obstacle/profile out 4\nrun 0",
       "compute obstacle/profile: fix out is a fix outflow, not a fix obstacle"},
      {"compute e all silo/exit 17 0", "compute silo/exit: expected 'compute ID group-ID "
                                       "silo/exit xexit yexit W keyword value ...'"},
      {"compute e all silo/exit 17 0 -6", "compute silo/exit: exit width W must be positive"},
      {"compute e all silo/exit 17 0 6 bins 0", "compute silo/exit: bins must be >= 1, got 0"},
      {"compute e all silo/exit 17 0 6 band 0", "compute silo/exit: band height must be positive"},
      {"compute e all silo/exit 17 0 6 box 4", "compute silo/exit: keyword box needs 2 value(s)"},
      {"compute e all silo/exit 17 0 6 width 4", "compute silo/exit: unknown keyword 'width'"},
      {"compute e all silo/exit 17 0 6 loading out 8\nrun 0",
       "compute silo/exit: loading: fix out is a fix outflow, not a fix obstacle"},
  };
  for (const auto &b : bad) {
    const Result r = run_lmp_silo(scene + b.lines + "\n");
    EXPECT_NE(r.status, 0) << b.lines;
    EXPECT_NE(r.output.find(std::string("ERROR: ") + b.message), std::string::npos)
        << b.lines << ":\n"
        << r.output.substr(r.output.size() > 600 ? r.output.size() - 600 : 0);
  }
}

// The 44 grains of the 8 d circle and the 42 of the 8 d triangle lie on bin edges for every
// divisor with an even number of grains per bin: each bin must still hold the same count.
TEST(ObstacleProfile, BinsHoldEqualGrainCountsWhenTheCountDividesTheGrains) {
  for (const auto &c : std::vector<std::pair<std::string, std::vector<int>>>{
           {"circle 17 6 8", {11, 22, 44, 4, 2}}, {"triangle 17 6 8", {7, 21, 42, 6, 3}}}) {
    for (int nbins : c.second) {
      Lammps l;
      l.cmd(silo_header());
      l.cmd("group obs empty\nfix obs obs obstacle " + c.first + " type 2");
      const double ngrains = l.fix_vector("obs", 4);
      l.cmd("compute prof all obstacle/profile obs " + std::to_string(nbins) + "\nrun 0");
      const auto p = compute_array(l, "prof");
      for (int b = 0; b < nbins; b++)
        EXPECT_EQ(p[b][NG], ngrains / nbins) << c.first << ", " << nbins << " bins: bin " << b;
    }
  }
}

TEST(Errors, SiloExitIsRefusedInThreeDimensions) {
  const Result r = run_lmp_silo("units lj\natom_style sphere\nregion b block 0 10 0 10 0 10\n"
                                "create_box 1 b\ncompute e all silo/exit 5 1 2\n");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("ERROR: compute silo/exit: requires dimension 2"), std::string::npos)
      << r.output;
}
