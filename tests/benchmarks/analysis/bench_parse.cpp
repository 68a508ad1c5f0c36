// Parsing throughput of read_avetime and read_dump on large generated text files.
// The files are written once into $CSD_BENCH_DIR (default /tmp) with $CSD_BENCH_MB megabytes
// (default 1024) each, formatted as LAMMPS writes them; run.sh times numpy.loadtxt on the same
// files for comparison.
#include "csd/avetime.h"
#include "csd/dump.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <sys/stat.h>

namespace {

std::string bench_dir() {
  const char *d = std::getenv("CSD_BENCH_DIR");
  return d ? d : "/tmp";
}

std::uint64_t target_bytes() {
  const char *m = std::getenv("CSD_BENCH_MB");
  return (m ? std::strtoull(m, nullptr, 10) : 1024ULL) << 20;
}

std::uint64_t file_size(const std::string &p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

// Writes the file unless one of about the right size exists; returns its size.
template <class Writer> std::uint64_t ensure(const std::string &path, Writer write) {
  const std::uint64_t want = target_bytes();
  if (file_size(path) >= want && file_size(path) < want + (std::uint64_t{1} << 20))
    return file_size(path);
  std::FILE *f = std::fopen(path.c_str(), "w");
  if (!f) return 0;
  write(f, want);
  std::fclose(f);
  return file_size(path);
}

// Scalar-mode fix ave/time series as the plugin writes it (%g values, as LAMMPS formats them).
std::string avetime_file() {
  const std::string path = bench_dir() + "/csd_bench_avetime.txt";
  ensure(path, [](std::FILE *f, std::uint64_t want) {
    std::fprintf(f, "# Time-averaged data for fix series\n"
                    "# TimeStep v_time f_out[1] f_out[2] f_obs[1] f_obs[2]\n");
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n(0, 1);
    std::uint64_t written = 0;
    for (long step = 0; written < want; step += 1000) {
      const double t = step * 1e-4;
      written += static_cast<std::uint64_t>(std::fprintf(f, "%ld %.8g %.8g %.8g %.8g %.8g\n", step,
                                                         t, 3.1 * t, 3.1 * t * 0.5235987755982988,
                                                         n(rng), -500 + 2 * t + 40 * n(rng)));
    }
  });
  return path;
}

// dump custom id type x y vx vy fx fy, 2000 atoms per frame.
std::string dump_file() {
  const std::string path = bench_dir() + "/csd_bench_dump.txt";
  ensure(path, [](std::FILE *f, std::uint64_t want) {
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0, 1);
    std::uint64_t written = 0;
    for (long step = 0; written < want; step += 1000) {
      written += static_cast<std::uint64_t>(std::fprintf(
          f,
          "ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n2000\nITEM: BOX BOUNDS pp ff pp\n"
          "0 34\n-10 48\n-0.5 0.5\nITEM: ATOMS id type x y vx vy fx fy\n",
          step));
      for (int a = 1; a <= 2000; ++a)
        written += static_cast<std::uint64_t>(
            std::fprintf(f, "%d %d %g %g %g %g %g %g\n", a, a < 30 ? 2 : 1, 34 * u(rng),
                         48 * u(rng), u(rng) - 0.5, u(rng) - 0.5, 10 * u(rng), -5 * u(rng)));
    }
  });
  return path;
}

void BM_avetime(benchmark::State &state) {
  const std::string path = avetime_file();
  const auto bytes = static_cast<std::int64_t>(file_size(path));
  for (auto _ : state) {
    const auto f = csd::read_avetime(path);
    benchmark::DoNotOptimize(f.blocks.front().table.values.data());
  }
  state.SetBytesProcessed(state.iterations() * bytes);
}

void BM_dump(benchmark::State &state) {
  const std::string path = dump_file();
  const auto bytes = static_cast<std::int64_t>(file_size(path));
  for (auto _ : state) {
    double sum = 0;
    csd::read_dump(path, [&](const csd::DumpFrame &fr) { sum += fr.values.back(); });
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * bytes);
}

} // namespace

BENCHMARK(BM_avetime)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_dump)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_MAIN();
