// Summary of the silo benchmark: reads the LAMMPS logs of the alternating runs - plugin scene with
// LAMMPS's pair style (A), plugin scene with the 2d pair style (C, "the plugin scene"), stock
// scene (B) - and of the parallel runs, and writes docs/results/performance.json. All speeds come
// from the logs' own "Loop time" lines and timing breakdowns, in one benchmark session.
//   bench_summary OUT.json DT PLUGIN_FIX_SHARE A1.log C1.log B1.log [A2.log C2.log B2.log ...]
//                 --np1 LOG --np2 LOG --np2-default LOG (2 ranks, Open MPI defaults)
//                 --partitions LOG0 LOG1 --series C.series B.series A.series
//                 --instructions IR_PLUGIN IR_STOCK IR_PLUGIN_FIXES STEPS
//                 --pair-instructions IR_STOCK_PAIR IR_2D_PAIR --load "L1 L5 L15" "L1 L5 L15" CORES
//                 --message US_8B US_4KB   (pingpong: one-way MPI message time, microseconds)
//                 --profile PERF.txt       (perf report of scene C: the largest shares)
// The instruction counts (callgrind, time-step loop only) give ratios that do not depend on the
// machine's load; the wall times are what a user sees, with the load average before and after.
// The series (fix ave/time: time, outflow, Fy) give each scene's discharge and mean load.
#include "csd/avetime.h"
#include "csd/log.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Speed {
  double seconds = 0;                    // loop wall time (s)
  long steps = 0, atoms = 0;             // steps run, atoms at the end
  double time_units = 0;                 // simulated time (sqrt(d/g))
  std::map<std::string, double> percent; // timing breakdown, % of the loop
  std::map<std::string, double> min;     // timing breakdown, least over the ranks (s)
};

// The benchmark run of a log: its last run (the discharge; read_restart logs have one).
Speed speed_of(const std::string &log, double dt) {
  const csd::LogFile f = csd::read_log(log);
  const csd::LogRun &r = f.runs.back();
  Speed s{r.loop_seconds, r.steps, r.atoms, r.steps * dt, {}, {}};
  for (const auto &row : r.timing) {
    s.percent[row.section] = row.percent;
    s.min[row.section] = row.min;
  }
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

// Wall seconds per step of one timing section (Pair, Modify, ...).
double section_per_step(const Speed &s, const std::string &section) {
  return s.seconds * s.percent.at(section) / 100.0 / double(s.steps);
}

// "1.5 1.2 0.9" (uptime's three load averages) as numbers.
std::vector<double> numbers(const std::string &text) {
  std::istringstream in(text);
  std::vector<double> v;
  double x;
  while (in >> x)
    v.push_back(x);
  return v;
}

// The largest shares of a perf profile (perf report --stdio --sort symbol: "  70.67%  [.] name
// -  -"), user-space symbols of at least 0.5 %, largest first, at most 10.
nlohmann::json profile_of(const std::string &path) {
  std::ifstream in(path);
  nlohmann::json out = nlohmann::json::array();
  std::string line;
  while (std::getline(in, line) && out.size() < 10) {
    const size_t pct = line.find('%'), tag = line.find("[.] ");
    if (pct == std::string::npos || tag == std::string::npos) continue;
    const double share = std::stod(line.substr(0, pct));
    std::string symbol = line.substr(tag + 4);
    symbol = symbol.substr(0, symbol.find("  ")); // perf pads with spaces before "-  -"
    if (share >= 0.5) out.push_back({{"symbol", symbol}, {"percent", share}});
  }
  return out;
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
  if (a.size() < 7) {
    std::cerr << "usage: bench_summary OUT.json DT PLUGIN_FIX_SHARE A.log C.log B.log ... --np1 "
                 "LOG --np2 LOG --np2-default LOG --partitions LOG0 LOG1 --series C.series "
                 "B.series A.series "
                 "--instructions IR_C IR_B IR_FIXES STEPS --pair-instructions IR_STOCK IR_2D "
                 "--load START END CORES --message US_8B US_4KB --profile PERF.txt\n";
    return 2;
  }
  const std::string out = a[0];
  const double dt = std::stod(a[1]), fix_share = std::stod(a[2]);
  // A: plugin scene, stock pair; C: plugin scene, 2d pair (the plugin scene); B: stock scene
  std::vector<Speed> A, B, C;
  for (size_t i = 3; i + 2 < a.size() && a[i].rfind("--", 0) != 0; i += 3) {
    A.push_back(speed_of(a[i], dt));
    C.push_back(speed_of(a[i + 1], dt));
    B.push_back(speed_of(a[i + 2], dt));
  }
  double ta = 0, tb = 0, tc = 0, na = 0, nb = 0, pa = 0, pc = 0;
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t k = 0; k < A.size(); ++k) {
    ta += A[k].seconds / A[k].time_units;
    tb += B[k].seconds / B[k].time_units;
    tc += C[k].seconds / C[k].time_units;
    na += ns_per_atom_step(C[k]);
    nb += ns_per_atom_step(B[k]);
    pa += section_per_step(A[k], "Pair");
    pc += section_per_step(C[k], "Pair");
    pairs.push_back(
        {{"plugin_wall_per_time_unit", C[k].seconds / C[k].time_units},
         {"plugin_stock_pair_wall_per_time_unit", A[k].seconds / A[k].time_units},
         {"stock_wall_per_time_unit", B[k].seconds / B[k].time_units},
         {"pair_speedup", section_per_step(A[k], "Pair") / section_per_step(C[k], "Pair")},
         {"plugin_breakdown", C[k].percent},
         {"plugin_stock_pair_breakdown", A[k].percent},
         {"stock_breakdown", B[k].percent}});
  }
  const double n = static_cast<double>(A.size());
  const Speed np1 = speed_of(value_after("--np1", 1), dt);
  const Speed np2 = speed_of(value_after("--np2", 1), dt);
  const Speed np2_default = speed_of(value_after("--np2-default", 1), dt);
  const Speed p0 = speed_of(value_after("--partitions", 1), dt);
  const Speed p1 = speed_of(value_after("--partitions", 2), dt);
  const double single = np1.time_units / np1.seconds; // simulated time per wall second
  const auto [out_c, fy_c] = discharge_and_load(value_after("--series", 1));
  const auto [out_b, fy_b] = discharge_and_load(value_after("--series", 2));
  const auto [out_a, fy_a] = discharge_and_load(value_after("--series", 3));
  const double ir_a = std::stod(value_after("--instructions", 1));
  const double ir_b = std::stod(value_after("--instructions", 2));
  const double ir_fix = std::stod(value_after("--instructions", 3));
  const double ir_steps = std::stod(value_after("--instructions", 4));
  const double ir_pair_stock = std::stod(value_after("--pair-instructions", 1));
  const double ir_pair_2d = std::stod(value_after("--pair-instructions", 2));
  const std::vector<double> load_start = numbers(value_after("--load", 1));
  const std::vector<double> load_end = numbers(value_after("--load", 2));
  nlohmann::json j = {
      {"speedup_vs_stock", tb / tc},
      {"speedup_vs_stock_pair", ta / tc},
      {"pair_speedup", pa / pc},
      {"pair_speedup_instructions", ir_pair_stock / ir_pair_2d},
      {"load_average",
       {{"start_1_5_15_min", load_start},
        {"end_1_5_15_min", load_end},
        {"cores", std::stoi(value_after("--load", 3))}}},
      {"plugin_fix_share", fix_share},
      {"ns_per_atom_step", na / n},
      {"stock_ns_per_atom_step", nb / n},
      {"plugin_wall_per_time_unit", tc / n},
      {"plugin_stock_pair_wall_per_time_unit", ta / n},
      {"stock_wall_per_time_unit", tb / n},
      {"plugin_pair_seconds_per_step", pc / n},
      {"plugin_stock_pair_pair_seconds_per_step", pa / n},
      {"steps_per_run", C.front().steps},
      {"atoms", C.front().atoms},
      {"dt", dt},
      {"alternating_pairs", pairs},
      {"speedup_vs_stock_instructions", ir_b / ir_a},
      {"plugin_fix_share_instructions", ir_fix / ir_a},
      {"plugin_instructions_per_atom_step", ir_a / (ir_steps * C.front().atoms)},
      {"stock_instructions_per_atom_step", ir_b / (ir_steps * B.front().atoms)},
      {"plugin_discharged", out_c},
      {"stock_discharged", out_b},
      {"plugin_stock_pair_discharged", out_a},
      {"plugin_mean_fy", fy_c},
      {"stock_mean_fy", fy_b},
      {"plugin_stock_pair_mean_fy", fy_a},
      {"mpi_np2_speedup", (np2.time_units / np2.seconds) / single},
      // the same without inputs/openmpi-shm.env (Open MPI's defaults)
      {"mpi_np2_speedup_default_mca", (np2_default.time_units / np2_default.seconds) / single},
      {"np2_default_us_per_step", 1e6 * np2_default.seconds / double(np2_default.steps)},
      {"np2_default_comm_min_us_per_step",
       1e6 * np2_default.min.at("Comm") / double(np2_default.steps)},
      {"two_partitions_throughput_vs_one_rank",
       (p0.time_units / p0.seconds + p1.time_units / p1.seconds) / single},
      {"np1_breakdown", np1.percent},
      {"np2_breakdown", np2.percent},
      {"np1_us_per_step", 1e6 * np1.seconds / double(np1.steps)},
      {"np2_us_per_step", 1e6 * np2.seconds / double(np2.steps)},
      // the rank that waited least: the halo exchanges themselves
      {"np2_comm_min_us_per_step", 1e6 * np2.min.at("Comm") / double(np2.steps)},
      {"plugin_profile", profile_of(value_after("--profile", 1))},
      {"mpi_message_us",
       {{"8_bytes", std::stod(value_after("--message", 1))},
        {"4096_bytes", std::stod(value_after("--message", 2))}}}};
  std::ofstream(out) << j.dump(2) << "\n";
  std::cout << j.dump(2) << "\n";
  return 0;
}
