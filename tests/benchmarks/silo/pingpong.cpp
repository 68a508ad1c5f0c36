// MPI ping-pong between two ranks: the one-way time of a message as small as a halo exchange of
// the silo scene (tests/benchmarks/silo/run.sh), which bounds what a second rank can gain on it.
//   mpirun -np 2 pingpong [BYTES] [ROUNDS]    prints the mean one-way time in microseconds
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  int me = 0, n = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  if (n != 2) {
    if (me == 0) std::fprintf(stderr, "pingpong: run it on exactly 2 ranks (mpirun -np 2)\n");
    MPI_Finalize();
    return 2;
  }
  const int bytes = argc > 1 ? std::atoi(argv[1]) : 4096;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 20000;
  std::vector<char> buf(static_cast<std::size_t>(bytes > 0 ? bytes : 1));
  const int other = 1 - me;
  double t0 = 0;
  for (int r = -1000; r < rounds; ++r) { // 1000 warm-up rounds, not timed
    if (r == 0) {
      MPI_Barrier(MPI_COMM_WORLD);
      t0 = MPI_Wtime();
    }
    if (me == 0) {
      MPI_Send(buf.data(), bytes, MPI_CHAR, other, 0, MPI_COMM_WORLD);
      MPI_Recv(buf.data(), bytes, MPI_CHAR, other, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    } else {
      MPI_Recv(buf.data(), bytes, MPI_CHAR, other, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(buf.data(), bytes, MPI_CHAR, other, 0, MPI_COMM_WORLD);
    }
  }
  const double one_way = (MPI_Wtime() - t0) / (2.0 * rounds);
  if (me == 0) std::printf("%.4f\n", one_way * 1e6);
  MPI_Finalize();
  return 0;
}
