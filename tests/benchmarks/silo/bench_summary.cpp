// Summary of the silo benchmark: reads the LAMMPS logs of the alternating plugin (A) and stock (B)
// runs and of the parallel runs, and writes docs/results/performance.json. All speeds come from
// the logs' own "Loop time" lines and timing breakdowns, in one benchmark session.
//   bench_summary OUT.json DT PLUGIN_FIX_SHARE A1.log B1.log [A2.log B2.log ...]
//                 --np1 LOG --np2 LOG --partitions LOG0 LOG1 --series A.series B.series
//                 --instructions IR_PLUGIN IR_STOCK IR_PLUGIN_FIXES STEPS
// The instruction counts (callgrind, time-step loop only) give ratios that do not depend on the
// machine's load; the wall times are what a user sees.
// The series (fix ave/time: time, outflow, Fy) give each scene's discharge and mean load.
#include "csd/avetime.h"
#include "csd/log.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

struct Speed {
  double seconds = 0;                    // loop wall time (s)
  long steps = 0, atoms = 0;             // steps run, atoms at the end
  double time_units = 0;                 // simulated time (sqrt(d/g))
  std::map<std::string, double> percent; // timing breakdown, % of the loop
};

// The benchmark run of a log: its last run (the discharge; read_restart logs have one).
Speed speed_of(const std::string &log, double dt) {
  const csd::LogFile f = csd::read_log(log);
  const csd::LogRun &r = f.runs.back();
  Speed s{r.loop_seconds, r.steps, r.atoms, r.steps * dt, {}};
  for (const auto &row : r.timing)
    s.percent[row.section] = row.percent;
  return s;
}

// Grains discharged over the run and the mean obstacle load Fy (columns 2 and 3 after TimeStep).
std::pair<double, double> discharge_and_load(const std::string &series) {
  const csd::Table t = csd::merge_blocks(csd::read_avetime(series));
  double fy = 0.0;
  for (size_t r = 0; r < t.rows(); ++r)
    fy += t.at(r, 3);
  return {t.at(t.rows() - 1, 2) - t.at(0, 2), fy / static_cast<double>(t.rows())};
}

double ns_per_atom_step(const Speed &s) {
  return 1e9 * s.seconds / (double(s.steps) * s.atoms);
}

} // namespace

int main(int argc, char **argv) {
  std::vector<std::string> a;
  for (int i = 1; i < argc; ++i)
    a.emplace_back(argv[i]);
  auto value_after = [&](const std::string &flag, int k) {
    for (size_t i = 0; i + k < a.size(); ++i)
      if (a[i] == flag) return a[i + k];
    std::cerr << "bench_summary: missing " << flag << "\n";
    std::exit(2);
  };
  if (a.size() < 6) {
    std::cerr
        << "usage: bench_summary OUT.json DT PLUGIN_FIX_SHARE A.log B.log ... --np1 LOG "
           "--np2 LOG --partitions LOG0 LOG1 --series A.series B.series --instructions IR_A IR_B "
           "IR_FIXES STEPS\n";
    return 2;
  }
  const std::string out = a[0];
  const double dt = std::stod(a[1]), fix_share = std::stod(a[2]);
  std::vector<Speed> A, B;
  for (size_t i = 3; i + 1 < a.size() && a[i].rfind("--", 0) != 0; i += 2) {
    A.push_back(speed_of(a[i], dt));
    B.push_back(speed_of(a[i + 1], dt));
  }
  double ta = 0, tb = 0, na = 0, nb = 0;
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t k = 0; k < A.size(); ++k) {
    ta += A[k].seconds / A[k].time_units;
    tb += B[k].seconds / B[k].time_units;
    na += ns_per_atom_step(A[k]);
    nb += ns_per_atom_step(B[k]);
    pairs.push_back({{"plugin_wall_per_time_unit", A[k].seconds / A[k].time_units},
                     {"stock_wall_per_time_unit", B[k].seconds / B[k].time_units},
                     {"plugin_breakdown", A[k].percent},
                     {"stock_breakdown", B[k].percent}});
  }
  const double n = static_cast<double>(A.size());
  const Speed np1 = speed_of(value_after("--np1", 1), dt);
  const Speed np2 = speed_of(value_after("--np2", 1), dt);
  const Speed p0 = speed_of(value_after("--partitions", 1), dt);
  const Speed p1 = speed_of(value_after("--partitions", 2), dt);
  const double single = np1.time_units / np1.seconds; // simulated time per wall second
  const auto [out_a, fy_a] = discharge_and_load(value_after("--series", 1));
  const auto [out_b, fy_b] = discharge_and_load(value_after("--series", 2));
  const double ir_a = std::stod(value_after("--instructions", 1));
  const double ir_b = std::stod(value_after("--instructions", 2));
  const double ir_fix = std::stod(value_after("--instructions", 3));
  const double ir_steps = std::stod(value_after("--instructions", 4));
  nlohmann::json j = {{"speedup_vs_stock", tb / ta},
                      {"plugin_fix_share", fix_share},
                      {"ns_per_atom_step", na / n},
                      {"stock_ns_per_atom_step", nb / n},
                      {"plugin_wall_per_time_unit", ta / n},
                      {"stock_wall_per_time_unit", tb / n},
                      {"steps_per_run", A.front().steps},
                      {"atoms", A.front().atoms},
                      {"dt", dt},
                      {"alternating_pairs", pairs},
                      {"speedup_vs_stock_instructions", ir_b / ir_a},
                      {"plugin_fix_share_instructions", ir_fix / ir_a},
                      {"plugin_instructions_per_atom_step", ir_a / (ir_steps * A.front().atoms)},
                      {"stock_instructions_per_atom_step", ir_b / (ir_steps * B.front().atoms)},
                      {"plugin_discharged", out_a},
                      {"stock_discharged", out_b},
                      {"plugin_mean_fy", fy_a},
                      {"stock_mean_fy", fy_b},
                      {"mpi_np2_speedup", (np2.time_units / np2.seconds) / single},
                      {"two_partitions_throughput_vs_one_rank",
                       (p0.time_units / p0.seconds + p1.time_units / p1.seconds) / single},
                      {"np2_breakdown", np2.percent}};
  std::ofstream(out) << j.dump(2) << "\n";
  std::cout << j.dump(2) << "\n";
  return 0;
}
