#include "silo_test.h"

#include "atom.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include "siloplugin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <mpi.h>
#include <stdexcept>
#include <sys/wait.h>

using namespace LAMMPS_NS;

namespace silotest {

Lammps::Lammps() {
  // SILO_TEST_VERBOSE=1 shows LAMMPS's screen output (and its error messages)
  const bool verbose = std::getenv("SILO_TEST_VERBOSE") != nullptr;
  const char *args[] = {"silo", "-log", "none", "-echo", "none", "-nocite", "-screen", "none"};
  lmp = new LAMMPS(verbose ? 6 : 8, const_cast<char **>(args), MPI_COMM_WORLD);
  silo_register_styles(lmp);
}

Lammps::~Lammps() {
  delete lmp;
}

void Lammps::cmd(const std::string &lines) {
  size_t start = 0;
  while (start < lines.size()) {
    const size_t end = std::min(lines.find('\n', start), lines.size());
    if (end > start) lmp->input->one(lines.substr(start, end - start));
    start = end + 1;
  }
}

double Lammps::fix_vector(const std::string &fix, int i) {
  const int ifix = lmp->modify->find_fix(fix);
  if (ifix < 0) throw std::runtime_error("no fix " + fix);
  return lmp->modify->fix[ifix]->compute_vector(i);
}

double Lammps::variable(const std::string &name) {
  return lmp->input->variable->compute_equal(name);
}

std::vector<double> Lammps::fix_peratom_by_tag(const std::string &fix) {
  const int ifix = lmp->modify->find_fix(fix);
  if (ifix < 0) throw std::runtime_error("no fix " + fix);
  const double *v = lmp->modify->fix[ifix]->vector_atom;
  tagint maxtag = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    maxtag = std::max(maxtag, lmp->atom->tag[i]);
  std::vector<double> out(maxtag + 1, std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < lmp->atom->nlocal; i++)
    out[lmp->atom->tag[i]] = v[i];
  return out;
}

std::string silo_pair(const std::string &pair) {
  return "pair_style " + pair +
         " 2e5 NULL 158 NULL 0.36 1\n"
         "pair_coeff * *\n"
         "neighbor 0.2 bin\n"
         "neigh_modify delay 0 every 1 check yes\n"
         "comm_modify vel yes\n";
}

std::string style_name(const std::string &pair) {
  std::string name = pair;
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

std::string gravity_style(const std::string &pair) {
  return pair == PAIR_2D ? "gravity/2d" : "gravity";
}

std::string nve_style(const std::string &pair) {
  return pair == PAIR_2D ? "nve/sphere/2d" : "nve/sphere";
}

std::string wall_style(const std::string &pair) {
  return pair == PAIR_2D ? "wall/gran/2d" : "wall/gran";
}

std::string silo_motion(const std::string &pair) {
  return "fix nve flow " + nve_style(pair) + "\nfix grav flow " + gravity_style(pair) +
         " 1.0 vector 0 -1 0\nfix walls flow " + wall_style(pair) +
         " hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 0 34\nfix 2d all enforce2d\n";
}

std::string silo_header(double xhi, double ylo, double yhi, const std::string &pair) {
  char box[200];
  std::snprintf(box, sizeof(box), "region box block 0 %g %g %g -0.5 0.5\n", xhi, ylo, yhi);
  return std::string("units lj\n"
                     "dimension 2\n"
                     "atom_style sphere\n"
                     "atom_modify map hash\n"
                     "boundary f f p\n") +
         box + "create_box 2 box\n" + silo_pair(pair);
}

Result run(const std::string &command) {
  Result r{0, ""};
  FILE *p = popen((command + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + command);
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0)
    r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  return r;
}

std::string write_temp(const std::string &name, const std::string &text) {
  char dir[] = "/tmp/silotest.XXXXXX";
  if (!mkdtemp(dir)) throw std::runtime_error("mkdtemp failed");
  const std::string path = std::string(dir) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string mpirun(int nprocs) {
  // a clean environment: this test process is itself an MPI singleton, and mpirun refuses to
  // start inside one that passes its OMPI_/PMIX_ variables on
  return std::string("env -i PATH=\"$PATH\" HOME=\"$HOME\" ASAN_OPTIONS=\"$ASAN_OPTIONS\" "
                     "UBSAN_OPTIONS=\"$UBSAN_OPTIONS\" OMPI_ALLOW_RUN_AS_ROOT=1 "
                     "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent=/bin/false ") +
         SILO_MPIEXEC + " --oversubscribe -np " + std::to_string(nprocs) + " ";
}

Result run_lmp_silo(const std::string &script, int nprocs) {
  const std::string in = write_temp("in.test", script);
  const std::string dir = in.substr(0, in.rfind('/'));
  const std::string pre = nprocs > 0 ? mpirun(nprocs) : "";
  return run("cd " + dir + " && " + pre + SILO_LMP_SILO + " -nocite -in " + in);
}

} // namespace silotest

// MPI must be up before the first LAMMPS instance and down after the last.
int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
