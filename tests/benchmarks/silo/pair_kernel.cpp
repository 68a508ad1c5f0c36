// The contact kernels alone, on a busy machine: each pair style's compute() called many times on
// the benchmark scene (in.plugin after a short run), the forces cleared and the contact history
// restored before every call, so that every call does the same work. The fastest calls are the
// ones no other process interrupted: their minimum (and 10th percentile) compares kernels where
// the load makes whole-run timings scatter by tens of per cent. Styles are timed in turns of
// CALLS calls each, ROUNDS times, so that a change in the load falls on all of them.
//   cd tests/benchmarks/silo && pair_kernel RESTART DT NOUT ROUNDS CALLS PAIR_STYLE...
#include "atom.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"

#include "siloplugin.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// One scene with one pair style, and the history its calls start from.
struct Scene {
  std::string pair;
  LAMMPS *lmp = nullptr;
  FixNeighHistory *history = nullptr;
  std::vector<int> touch;
  std::vector<double> shear;
  std::vector<double> us; // the calls' times

  // copy the history out (save) or back in, neighbour by neighbour of the perpetual list
  void history_copy(bool save) {
    const NeighList *l = lmp->neighbor->lists[0];
    const int dnum = 3; // values per contact of the Hertz styles (the fix keeps its own count)
    std::size_t n = 0;
    for (int ii = 0; ii < l->inum; ii++) {
      const int i = l->ilist[ii];
      for (int jj = 0; jj < l->numneigh[i]; jj++, n++) {
        if (save) {
          touch.push_back(history->firstflag[i][jj]);
          shear.insert(shear.end(), &history->firstvalue[i][dnum * jj],
                       &history->firstvalue[i][dnum * (jj + 1)]);
        } else {
          history->firstflag[i][jj] = touch[n];
          std::copy(&shear[dnum * n], &shear[dnum * (n + 1)], &history->firstvalue[i][dnum * jj]);
        }
      }
    }
  }

  void call() {
    const Atom *atom = lmp->atom;
    const std::size_t n = 3 * static_cast<std::size_t>(atom->nlocal + atom->nghost);
    std::fill(atom->f[0], atom->f[0] + n, 0.0);
    std::fill(atom->torque[0], atom->torque[0] + n, 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    lmp->force->pair->compute(0, 0);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    history_copy(false);
  }
};

} // namespace

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  if (argc < 7) {
    std::fprintf(stderr, "usage: pair_kernel RESTART DT NOUT ROUNDS CALLS PAIR_STYLE...\n");
    return 2;
  }
  const int rounds = std::atoi(argv[4]), calls = std::atoi(argv[5]);
  std::vector<Scene> scenes(argc - 6);
  for (std::size_t k = 0; k < scenes.size(); k++) {
    Scene &s = scenes[k];
    s.pair = argv[6 + k];
    // 300 steps: a contact history built up by the style itself
    std::vector<std::string> args = {
        "pair_kernel", "-screen", "none",
        "-log",        "none",    "-nocite",
        "-var",        "restart", argv[1],
        "-var",        "kn",      "2e8",
        "-var",        "dt",      argv[2],
        "-var",        "nout",    argv[3],
        "-var",        "steps",   "300",
        "-var",        "pair",    s.pair,
        "-var",        "out",     "/tmp/pair_kernel." + std::to_string(k)};
    std::vector<char *> av;
    for (auto &a : args)
      av.push_back(&a[0]);
    s.lmp = new LAMMPS(static_cast<int>(av.size()), av.data(), MPI_COMM_WORLD);
    silo_register_styles(s.lmp);
    s.lmp->input->file("in.plugin");
    for (int f = 0; f < s.lmp->modify->nfix; f++)
      if (std::strcmp(s.lmp->modify->fix[f]->style, "NEIGH_HISTORY") == 0)
        s.history = dynamic_cast<FixNeighHistory *>(s.lmp->modify->fix[f]);
    if (!s.history) {
      std::fprintf(stderr, "pair_kernel: %s keeps no contact history\n", s.pair.c_str());
      return 1;
    }
    s.history_copy(true);
  }
  for (int r = 0; r < rounds; r++)
    for (Scene &s : scenes)
      for (int c = 0; c < calls; c++)
        s.call();
  for (Scene &s : scenes) {
    std::sort(s.us.begin(), s.us.end());
    const auto at = [&](double q) { return s.us[static_cast<std::size_t>(q * (s.us.size() - 1))]; };
    std::printf("%-24s min %.2f p10 %.2f p50 %.2f us per call (%zu calls)\n", s.pair.c_str(),
                s.us.front(), at(0.1), at(0.5), s.us.size());
  }
  std::printf("ratio of the minima (first / others):");
  for (std::size_t k = 1; k < scenes.size(); k++)
    std::printf(" %.4f", scenes[0].us.front() / scenes[k].us.front());
  std::printf("\n");
  for (Scene &s : scenes)
    delete s.lmp;
  MPI_Finalize();
  return 0;
}
